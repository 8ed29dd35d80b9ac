#include "ros_gripper_control.h"

#include <cmath>
#include <limits>

namespace adaptive_bt::nodelets
{
RosGripperControl::RosGripperControl(ros::NodeHandle& nh, const std::string& action, std::string gripper_joint,
                                     std::shared_ptr<const RosJointStateSource> joint_states, double deadband_rad)
    : nh_(nh),
      action_(nh.resolveName(action)),
      joint_(std::move(gripper_joint)),
      joint_states_(std::move(joint_states)),
      deadband_rad_(deadband_rad),
      held_rad_(std::numeric_limits<double>::quiet_NaN())
{
}

bool RosGripperControl::connect()
{
  if (!client_ && ros::Time::isValid())
    client_ = std::make_unique<actionlib::SimpleActionClient<adaptive_bt::GripperCommandAction>>(nh_, action_, false);
  return client_ != nullptr;
}

std::string RosGripperControl::command(bool close, double max_effort_nm)
{
  if (!isServerConnected())
    return "the gripper action " + action_ + " is not connected (is the hardware nodelet running?); the " +
           (close ? "close" : "open") + " command was not sent";
  if (!close)
    grasping_ = false;
  adaptive_bt::GripperCommandGoal goal;
  goal.close = close;
  goal.max_effort = max_effort_nm;
  in_flight_ = true;
  command_failure_.clear();
  // A newer goal replaces this one in the client: its done callback is then never called.
  client_->sendGoal(
      goal,
      [this](const actionlib::SimpleClientGoalState& state, const adaptive_bt::GripperCommandResultConstPtr& result)
      {
        in_flight_ = false;
        if (state == actionlib::SimpleClientGoalState::SUCCEEDED)
        {
          if (result)
            grasping_ = result->grasped;
          return;
        }
        // The gripper's result has no error field: the hardware's words are the status text.
        command_failure_ = "the gripper action " + action_ + " ended " + state.toString() +
                           (state.getText().empty() ? std::string() : ": " + state.getText());
      });
  return "";
}

double RosGripperControl::position() const
{
  const JointStateReading& r = joint_states_->latest();
  if (joint_index_ >= r.names.size() || r.names[joint_index_] != joint_)
  {
    joint_index_ = 0;
    while (joint_index_ < r.names.size() && r.names[joint_index_] != joint_)
      ++joint_index_;
  }
  if (joint_index_ >= r.names.size() || joint_index_ >= r.position_rad.size())
    return held_rad_;
  const double reading = r.position_rad[joint_index_];
  if (in_flight_)
  {
    held_rad_ = reading;
    return reading;
  }
  if (std::isnan(held_rad_) || std::fabs(reading - held_rad_) > deadband_rad_)
    held_rad_ = reading;
  return held_rad_;
}

}  // namespace adaptive_bt::nodelets
