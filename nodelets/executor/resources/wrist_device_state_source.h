#pragma once

#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/sim/wrist_valve_tracker.h"

namespace adaptive_bt::nodelets
{
/// A valve's unwrapped rotation under ROS, measured through the grasped wrist as in lockstep
/// (sim::WristValveTracker, shared with lockstep::SimDeviceStateSource): forward kinematics of
/// the measured joint angles from the JointStateSource, counted while the GripperControl says
/// it holds (isGrasping(): the last finished close command's `grasped`; opening clears it at
/// once, so a wind-back with open jaws does not count). The stamp is the joint state's; before
/// the first joint state the reading has stamp −1 and rotation 0. Stroke and latch stay 0.
/// The count starts at 0 when the executor starts; estimators use differences.
///
/// Threading: latest() on the tick thread (it takes each new joint reading once).
class WristDeviceStateSource : public DeviceStateSource
{
public:
  /// `joint_names`: the arm's joints in the tracker's model order, looked up by name in each
  /// joint state (the hardware's message also carries the gripper).
  WristDeviceStateSource(std::shared_ptr<const JointStateSource> joint_states,
                         std::shared_ptr<const GripperControl> gripper, std::vector<std::string> joint_names,
                         sim::WristValveTracker tracker);

  /// Throws RuntimeError when a joint state lacks one of the arm's joints.
  DeviceReading latest() const override;

private:
  std::shared_ptr<const JointStateSource> joint_states_;
  std::shared_ptr<const GripperControl> gripper_;
  std::vector<std::string> joint_names_;
  mutable sim::WristValveTracker tracker_;
  mutable Eigen::VectorXd q_rad_;
};

}  // namespace adaptive_bt::nodelets
