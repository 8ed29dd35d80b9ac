#pragma once

#include <string>

#include "adaptive_bt/parameters.h"
#include "adaptive_bt/resource_registry.h"

namespace adaptive_bt
{
/// What every adaptive-BT plugin (strategy, condition, selector, estimator) shares: a type
/// (its lookup name, `adaptive_bt/<ClassName>`), an instance name with its own parameters
/// (one class may be loaded twice under two names), and an NVI initialization that the base
/// owns: initialize() runs the plugin's onInitialize() once, then rejects parameters that no
/// getter read. Copying is disabled; plugins are held by shared_ptr.
class PluginBase
{
public:
  PluginBase() = default;
  virtual ~PluginBase() = default;
  PluginBase(const PluginBase&) = delete;
  PluginBase& operator=(const PluginBase&) = delete;

  /// Initializes the instance. Throws RuntimeError (a missing resource: MissingResourceError)
  /// naming the instance and what was wrong; a second call is an error.
  /// Threading: called once, from the thread that builds trees, before any tick.
  void initialize(const std::string& instance_name, const std::string& type, const ParameterMap& params,
                  const ResourceRegistry& resources)
  {
    if (initialized_)
      throw LogicError(describe() + " was already initialized");
    name_ = instance_name;
    type_ = type;
    params_ = params;
    params_.setOwner(kindName() + " '" + name_ + "' (" + type_ + ")");
    onInitialize(params_, resources);
    params_.checkAllRead();
    initialized_ = true;
  }

  bool isInitialized() const { return initialized_; }
  const std::string& name() const { return name_; }
  const std::string& type() const { return type_; }
  const ParameterMap& parameters() const { return params_; }
  /// "strategy 'low_torque' (adaptive_bt/ValveTwistStrategy)": for messages.
  std::string describe() const { return kindName() + " '" + name_ + "' (" + type_ + ")"; }

protected:
  /// Reads parameters and takes resources. Must not block. Throw to refuse.
  virtual void onInitialize(const ParameterMap& params, const ResourceRegistry& resources) = 0;
  /// "strategy", "condition", "selector", "estimator".
  virtual std::string kindName() const = 0;

private:
  bool initialized_ = false;
  std::string name_;
  std::string type_;
  ParameterMap params_;
};

}  // namespace adaptive_bt
