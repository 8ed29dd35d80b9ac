#pragma once

#include <actionlib/client/simple_action_client.h>
#include <ros/node_handle.h>

#include <memory>
#include <string>

#include "adaptive_bt/GripperCommandAction.h"
#include "adaptive_bt/robot_resources.h"
#include "ros_joint_state_source.h"

namespace adaptive_bt::nodelets
{
/// GripperControl as an actionlib client of the hardware nodelet's `gripper/command`.
/// - command() sends the goal (a newer one replaces the running one, as in lockstep).
/// - position() is the gripper joint's position in the latest joint state (NaN before any),
///   held within a deadband: the reading carries sensor noise (0.1 mrad in the simulator),
///   while callers tell still jaws by an unchanged position, as they see the true angle in
///   lockstep (SimGripper). The value moves to the reading when they differ by more than
///   `deadband_rad` (1 mrad: ten standard deviations of the simulator's noise, well below any
///   jaw motion that matters), so still jaws read exactly constant and moving jaws follow.
/// - isGrasping() is what the last finished command's result said; opening clears it at once.
///   The hardware answers once the jaws have been still for 25 control periods (50 ms on the
///   Z1), so right after a close it still says false where the simulator already says true:
///   wait for the jaws to settle before asking (the robot actions and JointTwistStrategy do).
/// A command while the action is not connected is dropped with an error in the log; the jaws
/// then do not move, which a caller sees as a close that holds nothing.
/// The action client is created by connect() (see RosArmMotion).
/// Threading: tick thread; the client's callbacks are served by the same callback queue.
class RosGripperControl : public GripperControl
{
public:
  RosGripperControl(ros::NodeHandle& nh, const std::string& action, std::string gripper_joint,
                    std::shared_ptr<const RosJointStateSource> joint_states, double deadband_rad = 1e-3);

  void command(bool close, double max_effort_nm) override;
  bool isGrasping() const override { return grasping_; }
  double position() const override;

  /// Creates the action client once ROS time is valid; true when it exists.
  bool connect();
  bool isServerConnected() const { return client_ && client_->isServerConnected(); }
  const std::string& actionName() const { return action_; }

private:
  ros::NodeHandle nh_;
  std::unique_ptr<actionlib::SimpleActionClient<adaptive_bt::GripperCommandAction>> client_;
  std::string action_;
  std::string joint_;
  std::shared_ptr<const RosJointStateSource> joint_states_;
  bool grasping_ = false;
  double deadband_rad_;
  mutable size_t joint_index_ = 0;  // where the gripper joint was in the last message
  mutable double held_rad_;         // what position() reports (NaN: nothing yet)
};

}  // namespace adaptive_bt::nodelets
