#pragma once

#include <map>
#include <memory>
#include <string>
#include <typeindex>
#include <typeinfo>

#include "adaptive_bt/core/basic_types.h"
#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt
{
/// A resource a plugin needs is not provided by the host.
class MissingResourceError : public RuntimeError
{
public:
  using RuntimeError::RuntimeError;
};

/// The robot and services a host (lockstep simulation, ROS executor, test) hands to plugins,
/// by type, in ros_control's `get<T>()` idiom. A plugin asks for what it needs in its
/// initialize hook; a missing type fails there, with the type named, not on the first tick.
///
/// Threading: filled before plugins are initialized, then read-only.
class ResourceRegistry
{
public:
  template <typename T>
  void add(std::shared_ptr<T> resource)
  {
    resources_[std::type_index(typeid(T))] = { std::shared_ptr<void>(resource, resource.get()), demangle(typeid(T)) };
  }

  /// The resource of type T, or nullptr.
  template <typename T>
  T* find() const
  {
    auto it = resources_.find(std::type_index(typeid(T)));
    return it == resources_.end() ? nullptr : static_cast<T*>(it->second.ptr.get());
  }

  /// The resource of type T; throws MissingResourceError naming T, `who` and what is provided.
  template <typename T>
  T& get(const std::string& who) const
  {
    if (T* r = find<T>())
      return *r;
    std::string provided;
    for (const auto& kv : resources_)
      provided += (provided.empty() ? "" : ", ") + kv.second.type_name;
    throw MissingResourceError(who + " needs a resource of type " + demangle(typeid(T)) +
                               ", which this host does not provide" +
                               (provided.empty() ? std::string(" (it provides none)") : "; provided: " + provided));
  }

  /// The resource of type T shared, or nullptr (for a resource a plugin can do without).
  template <typename T>
  std::shared_ptr<T> findShared() const
  {
    auto it = resources_.find(std::type_index(typeid(T)));
    return it == resources_.end() ? nullptr : std::shared_ptr<T>(it->second.ptr, static_cast<T*>(it->second.ptr.get()));
  }

  template <typename T>
  std::shared_ptr<T> getShared(const std::string& who) const
  {
    T& r = get<T>(who);
    auto it = resources_.find(std::type_index(typeid(T)));
    return std::shared_ptr<T>(it->second.ptr, &r);
  }

private:
  struct Entry
  {
    std::shared_ptr<void> ptr;
    std::string type_name;
  };
  std::map<std::type_index, Entry> resources_;
};

}  // namespace adaptive_bt
