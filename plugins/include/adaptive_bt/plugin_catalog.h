#pragma once

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <typeindex>
#include <vector>

#include "adaptive_bt/core/basic_types.h"
#include "adaptive_bt/core/exceptions.h"
#include "adaptive_bt/plugin_parameter.h"

namespace adaptive_bt
{
/// Creates adaptive-BT plugins (strategies, conditions, selectors, estimators) by lookup
/// name. Classes can be added in-process (ours, and tests' stand-ins); anything else is asked
/// of a fallback, which in ROS builds is pluginlib (PluginLoader::installInto()).
class PluginCatalog
{
public:
  using Fallback = std::function<std::shared_ptr<void>(const std::string& base_class, const std::string& lookup_name)>;
  using Lister = std::function<std::vector<std::string>(const std::string& base_class)>;

  /// Adds class Derived under `lookup_name` for base Base (e.g. "adaptive_bt::Strategy").
  template <typename Base, typename Derived>
  void add(const std::string& lookup_name)
  {
    static_assert(std::is_base_of_v<Base, Derived>, "PluginCatalog::add<Base, Derived>: Derived must derive from Base");
    // Converted to Base before the type is erased: create() casts the void pointer back to
    // Base, which is only right for a pointer to the Base subobject (not so under multiple
    // inheritance if Derived's pointer were erased).
    creators_[key<Base>()][lookup_name] = []
    { return std::shared_ptr<void>(std::shared_ptr<Base>(std::make_shared<Derived>())); };
  }

  template <typename Base>
  void addFactory(const std::string& lookup_name, std::function<std::shared_ptr<Base>()> make)
  {
    creators_[key<Base>()][lookup_name] = [make] { return std::shared_ptr<void>(make()); };
  }

  void setFallback(Fallback fallback, Lister lister)
  {
    fallback_ = std::move(fallback);
    lister_ = std::move(lister);
  }

  /// Creates `lookup_name`; throws RuntimeError listing the known names of that kind.
  template <typename Base>
  std::shared_ptr<Base> create(const std::string& lookup_name, const std::string& base_class) const
  {
    auto kind = creators_.find(key<Base>());
    if (kind != creators_.end())
    {
      auto it = kind->second.find(lookup_name);
      if (it != kind->second.end())
        return std::static_pointer_cast<Base>(it->second());
    }
    std::string fallback_error;
    if (fallback_)
    {
      try
      {
        if (auto p = fallback_(base_class, lookup_name))
          return std::static_pointer_cast<Base>(p);
      }
      catch (const std::exception& ex)
      {
        fallback_error = std::string(" (pluginlib: ") + ex.what() + ")";
      }
    }
    std::string known;
    for (const auto& n : names<Base>(base_class))
      known += (known.empty() ? "" : ", ") + n;
    throw RuntimeError("no " + base_class + " plugin named '" + lookup_name + "'" + fallback_error +
                       (known.empty() ? std::string("; none are known") : "; known: " + known));
  }

  template <typename Base>
  std::vector<std::string> names(const std::string& base_class) const
  {
    std::vector<std::string> out;
    auto kind = creators_.find(key<Base>());
    if (kind != creators_.end())
      for (const auto& kv : kind->second)
        out.push_back(kv.first);
    if (lister_)
      for (const auto& n : lister_(base_class))
        if (std::find(out.begin(), out.end(), n) == out.end())
          out.push_back(n);
    return out;
  }

  /// Declares the parameters class `lookup_name` accepts (for tools: the Groot2 model of the
  /// plugin elements); replaces an earlier declaration. Creating plugins does not use it.
  void declareParameters(const std::string& lookup_name, std::vector<PluginParameter> parameters)
  {
    parameters_[lookup_name] = std::move(parameters);
  }

  /// The declared parameters of `lookup_name`, or nullptr when none were declared.
  const std::vector<PluginParameter>* declaredParameters(const std::string& lookup_name) const
  {
    auto it = parameters_.find(lookup_name);
    return it == parameters_.end() ? nullptr : &it->second;
  }

private:
  template <typename Base>
  static std::type_index key()
  {
    return std::type_index(typeid(Base));
  }
  std::map<std::type_index, std::map<std::string, std::function<std::shared_ptr<void>()>>> creators_;
  Fallback fallback_;
  Lister lister_;
  std::map<std::string, std::vector<PluginParameter>> parameters_;
};

}  // namespace adaptive_bt
