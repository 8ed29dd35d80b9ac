#pragma once

#include <ros/ros.h>

#include "adaptive_bt/resource_provider.h"

namespace adaptive_bt::nodelets
{
/// `adaptive_bt/WristDeviceStateProvider`: a valve's unwrapped rotation measured through the
/// grasped wrist (WristDeviceStateSource, as lockstep's SimDeviceStateSource measures it), from
/// the executor's own JointStateSource and GripperControl:
/// \code
///   resource_providers: [{name: device_state, type: adaptive_bt/WristDeviceStateProvider}]
///   device_state:
///     device: needle_valve        the valve
///     scene: /path/scene.yaml     its closing axis from the scene, in the arm's base frame
///                                 (or give axis: [x, y, z] in the arm's base frame)
/// \endcode
/// The arm is the Z1 (sim::ArmModel::z1()), as for the executor's ArmMotion.
class WristDeviceStateProvider : public ResourceProvider
{
protected:
  void onProvide(ros::NodeHandle& node_handle, ros::NodeHandle& private_handle, ResourceRegistry& resources) override;
};

}  // namespace adaptive_bt::nodelets
