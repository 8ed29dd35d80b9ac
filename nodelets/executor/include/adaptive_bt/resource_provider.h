#pragma once

#include <ros/node_handle.h>

#include <string>

#include "adaptive_bt/core/exceptions.h"
#include "adaptive_bt/resource_registry.h"

namespace adaptive_bt
{
/// Adds typed resources to the ROS executor's ResourceRegistry from its ROS parameters: how an
/// integrator whose strategy needs a new kind of resource (a tool changer, a force sensor, a
/// perception or planning client) brings it without recompiling adaptive_bt. A pluginlib
/// plugin of base `adaptive_bt::ResourceProvider`, named in the executor's parameters:
/// \code
///   resource_providers:
///     - {name: force_sensor, type: my_pkg/ForceSensorProvider}   # its parameters: ~force_sensor/...
///     - my_pkg/ToolChangerProvider                               # name: tool_changer_provider
/// \endcode
/// The executor creates the providers in that order after its own robot interfaces
/// (JointStateSource, ArmMotion, GripperControl, BaseMotion, EffortSnapshots) and before it
/// loads node libraries and the tree, so plugins find the resources when they initialize. A
/// provider may replace one of ours by adding the same type (the last add wins).
///
/// Lifecycle (non-virtual interface): the executor creates the plugin with its default
/// constructor and calls provide() once; the plugin, its library and what it added live as long
/// as the executor.
///
/// Threading: provide() runs on the thread that starts the executor. The resources it adds are
/// used on the tick thread, which serves the callbacks of `node_handle`: create subscribers,
/// timers and action clients on it (for actionlib, without a spin thread), so their callbacks
/// never run during a tick and need no locking. A resource's methods must then not block.
/// Do not create actionlib clients in provide(): their constructor waits for a valid ROS time,
/// and under /use_sim_time, in a nodelet manager, that blocks the manager's loading thread
/// before the hardware nodelet that publishes /clock is loaded (a deadlock). Create them later,
/// e.g. from a ros::SteadyTimer once ros::Time::isValid(), as the executor's own clients do.
class ResourceProvider
{
public:
  ResourceProvider() = default;
  virtual ~ResourceProvider() = default;
  ResourceProvider(const ResourceProvider&) = delete;
  ResourceProvider& operator=(const ResourceProvider&) = delete;

  /// Adds this provider's resources to `resources`. `node_handle` is the executor's (its
  /// namespace resolves topic and action names as the executor's own); `private_handle` is
  /// `~<name>`, where the provider's parameters are. Throws (the executor's start then fails
  /// with the provider's name and the message) when a parameter is missing or invalid; a
  /// second call is an error.
  void provide(const std::string& name, const std::string& type, ros::NodeHandle& node_handle,
               ros::NodeHandle& private_handle, ResourceRegistry& resources)
  {
    if (provided_)
      throw LogicError(describe() + " already provided its resources");
    name_ = name;
    type_ = type;
    onProvide(node_handle, private_handle, resources);
    provided_ = true;
  }

  const std::string& name() const { return name_; }
  const std::string& type() const { return type_; }
  /// "resource provider 'force_sensor' (my_pkg/ForceSensorProvider)", for messages.
  std::string describe() const { return "resource provider '" + name_ + "' (" + type_ + ")"; }

protected:
  /// Read the parameters from `private_handle`, create the resources and add them
  /// (`resources.add<MyInterface>(...)`). Must not block for long; throw to refuse.
  virtual void onProvide(ros::NodeHandle& node_handle, ros::NodeHandle& private_handle,
                         ResourceRegistry& resources) = 0;

private:
  bool provided_ = false;
  std::string name_;
  std::string type_;
};

}  // namespace adaptive_bt
