#pragma once

#include <ros/ros.h>

#include <mutex>
#include <string>
#include <vector>

#include "adaptive_bt/PerceiveDeviceAction.h"
#include "adaptive_bt/nodelets/polled_action_resource.h"
#include "adaptive_bt/perception.h"

namespace adaptive_bt::nodelets
{
/// DevicePerception under ROS: an actionlib client of the perception nodelet's
/// `perceive_device` action (adaptive_bt/PerceiveDevice), with the states and messages of the
/// lockstep implementation, so that a strategy cannot tell the two apart:
/// - request() refuses an unknown device with the lockstep's words, naming the known ones
///   (the nodelet lists them in the parameter `<action>/devices`; until that has been read the
///   nodelet itself refuses it, and the request FAILS with the same words);
/// - it also refuses while the action has no server (there is always one in lockstep);
/// - PENDING until the nodelet answers; SUCCEEDED when the device was found, FAILED with the
///   nodelet's reason (not in view, a perception dropout, no image...), CANCELED after cancel();
/// - an answer that does not come within `answer_timeout_s` of ROS time FAILS, naming the
///   action.
/// The latency is the camera's next frame plus the nodelet's real work, not the lockstep's
/// modelled 30 ms.
///
/// Threading: the tick thread; no method blocks. Answers arrive through `nh`'s callback queue,
/// so something must spin it (the executor's spinner); stop spinning before destroying this.
class RosDevicePerception : public DevicePerception, public PolledActionResource<adaptive_bt::PerceiveDeviceAction>
{
public:
  RosDevicePerception(ros::NodeHandle nh, const std::string& action = "perceive_device", double answer_timeout_s = 5.0);

  std::string request(const std::string& device) override;
  State state() const override;
  const DeviceObservation& result() const override;
  void cancel() override;

private:
  /// Takes an arrived answer into state_ and result_.
  void settle() const;
  /// Reads the nodelet's device list once it is there (a wall timer until then).
  void readDevicesCb();

  ros::NodeHandle nh_;
  ros::WallTimer devices_timer_;
  std::mutex devices_mutex_;
  std::vector<std::string> devices_;  // under devices_mutex_; empty until read
  std::string device_;
  mutable State state_ = State::IDLE;
  mutable DeviceObservation result_;
};

}  // namespace adaptive_bt::nodelets
