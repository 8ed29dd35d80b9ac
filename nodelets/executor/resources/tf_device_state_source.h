#pragma once

#include <tf2_msgs/TFMessage.h>

#include <Eigen/Geometry>
#include <string>

#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::nodelets
{
/// A valve's handle rotation as DeviceStateSource, from the frame the hardware nodelet
/// broadcasts for it (`world → <valve>_handle`: the hub, turned by the handle's angle about the
/// valve's closing axis). The angle about `axis` (closing positive, as the lockstep
/// SimDeviceStateSource reports it) is unwrapped across messages, so several turns count; it
/// starts within one turn of the simulator's own angle, which estimators do not see (they use
/// differences). The stamp is the transform's. No reading before the first transform (stamp
/// −1); stroke and latch stay 0 (an e-stop's head frame does not move). Fed by the executor's
/// /tf subscription (update(), on the tick thread); no tf buffer is kept.
class TfDeviceStateSource : public DeviceStateSource
{
public:
  TfDeviceStateSource(std::string parent_frame, std::string child_frame, const Eigen::Vector3d& axis_parent);
  void update(const tf2_msgs::TFMessage::ConstPtr& message);
  DeviceReading latest() const override { return reading_; }
  const std::string& childFrame() const { return child_; }

private:
  std::string parent_;
  std::string child_;
  Eigen::Vector3d axis_;
  bool have_angle_ = false;
  double last_wrapped_rad_ = 0.0;
  DeviceReading reading_;
};

}  // namespace adaptive_bt::nodelets
