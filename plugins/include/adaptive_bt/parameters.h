#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "adaptive_bt/core/basic_types.h"
#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt
{
/// The parameters of one plugin instance, as text (XML attributes or YAML scalars), read with
/// typed getters that fail loudly: a value that does not convert, a missing required key, or a
/// key no getter ever read (a typo) is an error naming the instance, the key and what was
/// expected. Never substitutes a default for a bad value.
class ParameterMap
{
public:
  ParameterMap() = default;
  explicit ParameterMap(std::map<std::string, std::string> values, std::string owner = {})
      : values_(std::move(values)), owner_(std::move(owner))
  {
  }

  void set(const std::string& key, std::string value) { values_[key] = std::move(value); }
  void setOwner(std::string owner) { owner_ = std::move(owner); }
  const std::string& owner() const { return owner_; }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  const std::map<std::string, std::string>& values() const { return values_; }

  /// The value of `key` converted to T, or `fallback` when the key is absent.
  template <typename T>
  T get(const std::string& key, const T& fallback) const
  {
    auto it = values_.find(key);
    read_.insert(key);
    if (it == values_.end())
      return fallback;
    return convert<T>(key, it->second);
  }

  /// The value of `key` converted to T; throws when absent.
  template <typename T>
  T require(const std::string& key) const
  {
    auto it = values_.find(key);
    read_.insert(key);
    if (it == values_.end())
      throw RuntimeError(owner_ + ": required parameter '" + key + "' is missing" + knownList());
    return convert<T>(key, it->second);
  }

  /// Throws when a key was never read by a getter (so a misspelt parameter is not ignored).
  void checkAllRead() const
  {
    for (const auto& kv : values_)
      if (!read_.count(kv.first))
        throw RuntimeError(owner_ + ": unknown parameter '" + kv.first + "'" + knownReadList());
  }

  /// "key=value;..." in key order (recorded with every attempt).
  std::string toString() const
  {
    std::string out;
    for (const auto& kv : values_)
      out += (out.empty() ? "" : ";") + kv.first + "=" + kv.second;
    return out;
  }

private:
  template <typename T>
  T convert(const std::string& key, const std::string& text) const
  {
    try
    {
      return convertFromString<T>(text);
    }
    catch (const std::exception& ex)
    {
      throw RuntimeError(owner_ + ": parameter '" + key + "' = '" + text + "': " + ex.what());
    }
  }
  std::string knownList() const
  {
    std::string out;
    for (const auto& kv : values_)
      out += (out.empty() ? "" : ", ") + kv.first;
    return out.empty() ? std::string() : "; given: " + out;
  }
  std::string knownReadList() const
  {
    std::string out;
    for (const auto& k : read_)
      out += (out.empty() ? "" : ", ") + k;
    return out.empty() ? std::string("; it takes no parameters") : "; known parameters: " + out;
  }

  std::map<std::string, std::string> values_;
  std::string owner_;
  mutable std::set<std::string> read_;
};

}  // namespace adaptive_bt
