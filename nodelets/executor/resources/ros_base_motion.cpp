#include "ros_base_motion.h"

#include <cmath>

namespace adaptive_bt::nodelets
{
RosBaseMotion::RosBaseMotion(ros::NodeHandle& nh, const std::string& action) : nh_(nh), action_(nh.resolveName(action))
{
}

bool RosBaseMotion::connect()
{
  if (!client_ && ros::Time::isValid())
    client_ = std::make_unique<actionlib::SimpleActionClient<adaptive_bt::NavigateBaseAction>>(nh_, action_, false);
  return client_ != nullptr;
}

std::string RosBaseMotion::start(double x_m, double y_m, double yaw_rad)
{
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(yaw_rad))
    return "the base goal is not a finite pose (x " + std::to_string(x_m) + ", y " + std::to_string(y_m) + ", yaw " +
           std::to_string(yaw_rad) + ")";
  if (!isServerConnected())
    return "the base action " + action_ + " is not connected (is the hardware nodelet running?)";
  adaptive_bt::NavigateBaseGoal goal;
  goal.x = x_m;
  goal.y = y_m;
  goal.yaw = yaw_rad;
  status_ = MotionStatus();
  status_.state = MotionStatus::State::RUNNING;
  client_->sendGoal(
      goal,
      [this](const actionlib::SimpleClientGoalState& state, const adaptive_bt::NavigateBaseResultConstPtr& result)
      {
        if (status_.state != MotionStatus::State::RUNNING)
          return;
        if (state == actionlib::SimpleClientGoalState::SUCCEEDED && result && result->arrived)
        {
          status_.state = MotionStatus::State::SUCCEEDED;
          status_.progress = 1.0;
          return;
        }
        // The base's result has no error field: the hardware's words are the status text.
        status_.state = MotionStatus::State::FAILED;
        status_.message = "the base action " + action_ + " ended " + state.toString() +
                          (state == actionlib::SimpleClientGoalState::SUCCEEDED ? " without arriving" : "") +
                          (state.getText().empty() ? std::string() : ": " + state.getText());
      },
      actionlib::SimpleActionClient<adaptive_bt::NavigateBaseAction>::SimpleActiveCallback(),
      [this](const adaptive_bt::NavigateBaseFeedbackConstPtr& feedback)
      {
        if (status_.state == MotionStatus::State::RUNNING)
          status_.progress = feedback->progress;
      });
  return "";
}

void RosBaseMotion::cancel()
{
  if (status_.state != MotionStatus::State::RUNNING)
    return;
  client_->cancelGoal();
  status_.state = MotionStatus::State::CANCELED;
}

}  // namespace adaptive_bt::nodelets
