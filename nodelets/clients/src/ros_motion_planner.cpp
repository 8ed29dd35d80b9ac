#include "adaptive_bt/nodelets/ros_motion_planner.h"

#include "adaptive_bt/nodelets/ros_conversions.h"
#include "adaptive_bt/planning/request_validation.h"

namespace adaptive_bt::nodelets
{
RosMotionPlanner::RosMotionPlanner(ros::NodeHandle nh, const std::string& action, double answer_timeout_s,
                                   size_t arm_dof)
    : PolledActionResource(std::move(nh), action, answer_timeout_s), arm_dof_(arm_dof)
{
}

std::string RosMotionPlanner::request(const MotionPlanRequest& request)
{
  if (auto why = planning::validateRequest(request, arm_dof_); !why.empty())
    return why;
  if (auto why = client_.send(toGoal(request)); !why.empty())
    return why;
  state_ = State::PLANNING;
  return "";
}

void RosMotionPlanner::settle() const
{
  if (state_ != State::PLANNING)
    return;
  auto answer = client_.poll();
  if (!answer)
    return;
  using GoalState = actionlib::SimpleClientGoalState;
  result_ = answer->result ? fromResult(*answer->result) : MotionPlan();
  if (answer->state == GoalState::SUCCEEDED)
  {
    state_ = State::SUCCEEDED;
    return;
  }
  // Failed (ABORTED with the reason), refused, preempted by the server or lost.
  if (result_.message.empty())
    result_.message = failureText(*answer, "the planning nodelet gave no reason");
  state_ = State::FAILED;
}

MotionPlanner::State RosMotionPlanner::state() const
{
  settle();
  return state_;
}

const MotionPlan& RosMotionPlanner::result() const
{
  settle();
  return result_;
}

void RosMotionPlanner::cancel()
{
  settle();
  if (state_ != State::PLANNING)
    return;
  client_.cancel();
  state_ = State::CANCELED;
  result_ = MotionPlan();
  result_.message = "canceled";
}

}  // namespace adaptive_bt::nodelets
