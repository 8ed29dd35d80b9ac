#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "adaptive_bt/core/any.h"
#include "adaptive_bt/core/ports.h"

namespace adaptive_bt
{
/// Key/value store shared by the nodes of a tree, with BehaviorTree.CPP 4 scoping rules:
/// - every SubTree instance gets its own blackboard whose parent is the caller's;
/// - `internal:=external` remappings (the SubTree's attributes) forward a key to the parent;
/// - with `_autoremap`, every key not starting with '_' is looked up in the parent;
/// - a key starting with '@' always refers to the root blackboard.
///
/// Threading: not synchronised. A blackboard belongs to the thread that ticks its tree; other
/// threads hand values to that thread (the executors do so before each tick). This keeps the
/// tick path free of locks.
class Blackboard
{
public:
  using Ptr = std::shared_ptr<Blackboard>;

  struct Entry
  {
    Any value;
    TypeInfo info;
    /// Incremented on every write; lets a node tell a fresh value from a stale one.
    uint64_t sequence_id = 0;
  };

  static Ptr create(Ptr parent = nullptr) { return Ptr(new Blackboard(std::move(parent))); }

  Blackboard(const Blackboard&) = delete;
  Blackboard& operator=(const Blackboard&) = delete;

  /// Resolves `key` (local, remapped, autoremapped, or '@' root) to an entry; nullptr if none.
  Entry* getEntry(StringView key);
  const Entry* getEntry(StringView key) const { return const_cast<Blackboard*>(this)->getEntry(key); }

  /// Creates the entry where `key` resolves to (following remapping) or returns the existing
  /// one. Throws LogicError when an existing strongly typed entry has another strong type.
  Entry* createEntry(StringView key, const TypeInfo& info);

  /// Writes a value, creating the entry when needed. Text written into a typed entry is
  /// parsed into that type; any other type change of a strongly typed entry is an error.
  template <typename T>
  void set(StringView key, const T& value)
  {
    setAny(key, Any(value),
           std::is_same_v<T, std::string> || std::is_convertible_v<T, StringView> ? TypeInfo() : TypeInfo::create<T>());
  }
  void setAny(StringView key, Any value, const TypeInfo& info_if_new = TypeInfo());

  /// Reads and converts a value; false when the key does not resolve or is empty.
  template <typename T>
  bool get(StringView key, T& out) const
  {
    const Entry* e = getEntry(key);
    if (!e || e->value.empty())
      return false;
    out = e->value.cast<T>();
    return true;
  }
  template <typename T>
  T get(StringView key) const
  {
    T out {};
    if (!get(key, out))
      throw RuntimeError("blackboard entry [" + std::string(key) + "] does not exist or is empty");
    return out;
  }

  void unset(StringView key);

  /// Forwards `internal` to the parent's `external` (a SubTree port remapping).
  void addSubtreeRemapping(StringView internal, StringView external);
  void enableAutoRemapping(bool enabled) { autoremapping_ = enabled; }
  bool autoRemapping() const { return autoremapping_; }

  Blackboard* parent() const { return parent_.get(); }
  Blackboard* rootBlackboard();

  /// Keys stored locally (not those reached through the parent).
  std::vector<std::string> localKeys() const;

  /// One line per local entry: "key (type): value".
  std::string debugString() const;

private:
  explicit Blackboard(Ptr parent) : parent_(std::move(parent)) {}
  static bool isPrivateKey(StringView key) { return !key.empty() && key.front() == '_'; }

  std::unordered_map<std::string, std::unique_ptr<Entry>> storage_;
  std::unordered_map<std::string, std::string> internal_to_external_;
  Ptr parent_;
  bool autoremapping_ = false;
};

}  // namespace adaptive_bt
