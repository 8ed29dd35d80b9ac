// The planning nodelet stops planning promptly when its goal is cancelled or replaced. The scene
// (planning_cancel_scene.yaml) has a goal that no path reaches, and the nodelet a budget of 10^8
// iterations (hours), so a query ends early only when it is preempted: a planner that ignored
// the preemption would keep the single planning thread busy and the next goal would wait.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "adaptive_bt/PlanMotionAction.h"
#include "adaptive_bt/nodelets/ros_conversions.h"
#include "adaptive_bt/nodelets/ros_motion_planner.h"
#include "rostest_helpers.h"

namespace
{
using abt_test::waitFor;
using adaptive_bt::MotionPlanner;
using adaptive_bt::MotionPlanRequest;
using adaptive_bt::nodelets::RosMotionPlanner;

/// The goal behind the plate: the forearm through the hole, the elbow and the wrist either side.
MotionPlanRequest unreachable()
{
  MotionPlanRequest r;
  r.kind = MotionPlanRequest::Kind::TO_JOINTS;
  r.goal_q = { -1.2, 1.0, -1.0, 0.0, 0.0, 0.0 };
  return r;
}

/// A short turn of joint 1 from where the arm starts, clear of the plate.
MotionPlanRequest reachable()
{
  MotionPlanRequest r;
  r.kind = MotionPlanRequest::Kind::TO_JOINTS;
  r.goal_q = { 0.3, 1.5, -1.0, -0.54, 0.0, 0.0 };
  return r;
}

using Client = actionlib::SimpleActionClient<adaptive_bt::PlanMotionAction>;

TEST(PlanningCancel, ACancelledGoalIsPreemptedPromptly)
{
  Client client("plan_motion", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(30.0)));
  client.sendGoal(adaptive_bt::nodelets::toGoal(unreachable()));
  // Planning is under way (and would go on for hours)...
  ros::WallDuration(1.0).sleep();
  ASSERT_FALSE(client.getState().isDone()) << client.getState().toString() << ": " << client.getState().getText();
  const ros::WallTime cancelled = ros::WallTime::now();
  client.cancelGoal();
  ASSERT_TRUE(waitFor([&] { return client.getState().isDone(); }, 10.0)) << "still " << client.getState().toString();
  const double took_s = (ros::WallTime::now() - cancelled).toSec();
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::PREEMPTED) << client.getState().getText();
  EXPECT_EQ(client.getResult()->message, "canceled");
  // Within one planner iteration (well under a millisecond) and the actionlib round trip.
  EXPECT_LT(took_s, 0.5);
  RecordProperty("cancel_to_preempted_ms", std::to_string(1000.0 * took_s));
}

TEST(PlanningCancel, TheClientCancelsAtOnceAndTheNextRequestIsPlanned)
{
  RosMotionPlanner planner { ros::NodeHandle() };
  std::string refusal;
  ASSERT_TRUE(waitFor([&] { return (refusal = planner.request(unreachable())) == ""; }, 30.0)) << refusal;
  ros::WallDuration(0.5).sleep();
  ASSERT_EQ(planner.state(), MotionPlanner::State::PLANNING);
  planner.cancel();
  EXPECT_EQ(planner.state(), MotionPlanner::State::CANCELED);
  EXPECT_EQ(planner.result().message, "canceled");
  // The planning thread is free again: a reachable goal is planned in moments, not hours.
  ASSERT_EQ(planner.request(reachable()), "");
  ASSERT_TRUE(waitFor([&] { return planner.state() != MotionPlanner::State::PLANNING; }, 5.0))
      << "the planner is still busy with the cancelled query";
  EXPECT_EQ(planner.state(), MotionPlanner::State::SUCCEEDED) << planner.result().message;
}

TEST(PlanningCancel, ANewerRequestReplacesTheOneInProgress)
{
  RosMotionPlanner planner { ros::NodeHandle() };
  std::string refusal;
  ASSERT_TRUE(waitFor([&] { return (refusal = planner.request(unreachable())) == ""; }, 30.0)) << refusal;
  ros::WallDuration(0.5).sleep();
  ASSERT_EQ(planner.request(reachable()), "");
  ASSERT_TRUE(waitFor([&] { return planner.state() != MotionPlanner::State::PLANNING; }, 5.0))
      << "the newer request waited for the one it replaced";
  EXPECT_EQ(planner.state(), MotionPlanner::State::SUCCEEDED) << planner.result().message;
  EXPECT_FALSE(planner.result().positions.empty());
}

}  // namespace

int main(int argc, char** argv)
{
  return abt_test::runRostests(argc, argv, "planning_cancel_rostest", nullptr);
}
