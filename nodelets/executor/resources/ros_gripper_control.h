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
/// - isGrasping() is what the last finished command's result said (the hardware answers once
///   the jaws have been still for 25 control periods, 50 ms on the Z1); opening clears it at once.
/// - position() is the gripper joint's position in the latest joint state (NaN before any).
///   Callers (JointTwistStrategy, the robot actions) take jaws whose position stops changing as
///   settled and then ask isGrasping(), as in lockstep, where SimGripper reports the true,
///   noiseless angle. Here the reading carries sensor noise (0.1 mrad in the simulator), and
///   whether something is held is known only from the command's result. So while a command is
///   in flight position() is the raw reading (its noise keeps it changing: not settled yet); once
///   the result has come it is held within `deadband_rad` (1 mrad: ten standard deviations of the
///   simulator's noise, below any jaw motion that matters), so still jaws read exactly constant
///   and jaws pushed open or closed follow.
/// - command() while the action is not connected sends nothing and returns why ("the gripper
///   action NAME is not connected ..."), as RosArmMotion::start() does: the caller fails
///   instead of taking jaws that never moved for a close that holds nothing.
/// - lastCommandFailure(): a command the hardware ended otherwise than SUCCEEDED (aborted,
///   rejected, preempted by the server) is reported with the goal status and its text.
/// The action client is created by connect() (see RosArmMotion).
/// Threading: tick thread; the client's callbacks are served by the same callback queue.
class RosGripperControl : public GripperControl
{
public:
  RosGripperControl(ros::NodeHandle& nh, const std::string& action, std::string gripper_joint,
                    std::shared_ptr<const RosJointStateSource> joint_states, double deadband_rad = 1e-3);

  std::string command(bool close, double max_effort_nm) override;
  std::string lastCommandFailure() const override { return command_failure_; }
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
  bool in_flight_ = false;       // a command was sent and its result has not come
  std::string command_failure_;  // why the last command sent failed ("" none)
  double deadband_rad_;
  mutable size_t joint_index_ = 0;  // where the gripper joint was in the last message
  mutable double held_rad_;         // what position() reports (NaN: nothing yet)
};

}  // namespace adaptive_bt::nodelets
