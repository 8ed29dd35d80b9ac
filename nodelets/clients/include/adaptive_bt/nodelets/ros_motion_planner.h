#pragma once

#include <ros/ros.h>

#include <string>

#include "adaptive_bt/PlanMotionAction.h"
#include "adaptive_bt/motion_planner.h"
#include "adaptive_bt/nodelets/polled_action_resource.h"

namespace adaptive_bt::nodelets
{
/// MotionPlanner under ROS: an actionlib client of the planning nodelet's `plan_motion` action
/// (adaptive_bt/PlanMotion), with the states and messages of the lockstep implementation, so
/// that a strategy cannot tell the two apart:
/// - request() refuses a malformed request with the lockstep's words (the same check,
///   planning::validateRequest(), for an arm of `arm_dof` joints), and refuses while the
///   action has no server;
/// - PLANNING until the nodelet answers; SUCCEEDED with the timed plan, FAILED with the reason
///   (unreachable, in collision, no path, the planner-failure fault...); cancel() makes it
///   CANCELED at once and preempts the nodelet, which stops planning within one iteration;
/// - an answer that does not come within `answer_timeout_s` of ROS time FAILS, naming the
///   action.
/// MotionPlan::planning_time_s is the ROS time the nodelet spent (lockstep charges a modelled
/// time instead).
///
/// Threading: the tick thread; no method blocks. Answers arrive through `nh`'s callback queue,
/// so something must spin it (the executor's spinner); stop spinning before destroying this.
class RosMotionPlanner : public MotionPlanner, public PolledActionResource<adaptive_bt::PlanMotionAction>
{
public:
  RosMotionPlanner(ros::NodeHandle nh, const std::string& action = "plan_motion", double answer_timeout_s = 30.0,
                   size_t arm_dof = 6);

  std::string request(const MotionPlanRequest& request) override;
  State state() const override;
  const MotionPlan& result() const override;
  void cancel() override;

private:
  void settle() const;

  size_t arm_dof_;
  mutable State state_ = State::IDLE;
  mutable MotionPlan result_;
};

}  // namespace adaptive_bt::nodelets
