#pragma once

#include <ros/ros.h>

#include <memory>

#include "adaptive_bt/resource_provider.h"
#include "resources/tf_device_state_source.h"

namespace adaptive_bt::nodelets
{
/// `adaptive_bt/TfDeviceStateProvider`: the DeviceStateSource the hardware nodelet can give
/// today, a valve's handle angle from its tf frame (TfDeviceStateSource). Until perception
/// reports device states, name it in the executor's ~resource_providers:
/// \code
///   resource_providers: [{name: device_state, type: adaptive_bt/TfDeviceStateProvider}]
///   device_state:
///     device: needle_valve        the frame is <device>_handle (or give frame:)
///     scene: /path/scene.yaml     the valve's closing axis from the scene (or give axis: [x, y, z])
///     parent_frame: world
/// \endcode
/// It subscribes to /tf itself (only that frame is read; no tf buffer).
class TfDeviceStateProvider : public ResourceProvider
{
protected:
  void onProvide(ros::NodeHandle& node_handle, ros::NodeHandle& private_handle, ResourceRegistry& resources) override;

private:
  std::shared_ptr<TfDeviceStateSource> source_;
  ros::Subscriber tf_sub_;
};

}  // namespace adaptive_bt::nodelets
