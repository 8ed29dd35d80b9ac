// Cancelling a RunTask goal is a stop with recovery: the strategy's arm motion is cancelled at
// once (the hardware reports it PREEMPTED, "the arm stopped"), the task's recovery opens the
// gripper and moves the arm away, and only after that is the goal reported PREEMPTED.
#include <actionlib_msgs/GoalStatus.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>

#include "../common/valve_grasp_configuration.h"
#include "adaptive_bt/RuntimeEvent.h"
#include "adaptive_bt/sim/scene.h"
#include "executor_test_helpers.h"

namespace
{
using abt_test::waitFor;
}

TEST(ExecutorCancel, StopsTheArmRunsTheRecoveryThenPreempts)
{
  abt_test::ExecutorWatch watch;
  abt_test::LatestMessage<adaptive_bt::RuntimeEvent> events(watch.nh, "/executor/events");
  ASSERT_EQ(watch.waitReady(60.0), "");
  auto& joints = watch.joints;
  auto& arm_results = watch.arm_results;
  auto& client = watch.client;

  const adaptive_bt::sim::Simulator model(adaptive_bt::sim::loadScene(abt_test::privateParam("scene")));
  const std::string grasp_q = abt_test::valveGraspConfiguration(model, "needle_valve");
  ASSERT_FALSE(grasp_q.empty());
  // Where the arm starts is clear of the valve: the recovery retracts there.
  const sensor_msgs::JointState start = joints.last();
  const std::string retract_q = abt_test::armPositions(start);

  abt_test::RunTaskGoal goal(client);
  goal.send("TightenThenRelease", { "grasp_q=" + grasp_q, "retract_q=" + retract_q });
  // Wait until a strategy twists the valve.
  ASSERT_TRUE(waitFor([&] { return goal.sawStrategy("fast") && abt_test::armSpeed(joints.last()) > 0.05; }, 60.0))
      << "the strategy never moved the arm";
  ros::WallDuration(0.2).sleep();
  const int arm_results_before = arm_results.count();
  client.cancelGoal();
  const ros::WallTime cancelled = ros::WallTime::now();

  // The twist's motion ends PREEMPTED at once: the hardware stopped the arm.
  ASSERT_TRUE(waitFor([&] { return arm_results.count() > arm_results_before; }, 2.0))
      << "the arm's motion did not end after the cancel";
  const auto stopped = arm_results.history().at(size_t(arm_results_before));
  EXPECT_EQ(stopped.status.status, actionlib_msgs::GoalStatus::PREEMPTED) << stopped.status.text;
  // The executor's direct stop (arm/stop) gets there before the action's cancel (docs/executor.md).
  EXPECT_EQ(stopped.status.text, "stopped: the executor's direct stop");
  EXPECT_LT((ros::WallTime::now() - cancelled).toSec(), 2.0);
  EXPECT_FALSE(client.getState().isDone()) << "preempted before the recovery ran";

  // The recovery runs to completion, then the goal is preempted.
  ASSERT_TRUE(goal.waitDone(60.0));
  EXPECT_EQ(goal.state(), actionlib::SimpleClientGoalState::PREEMPTED) << goal.state().getText();
  const auto result = goal.result();
  ASSERT_TRUE(result);
  EXPECT_FALSE(result->success);
  EXPECT_NE(result->exit_reason.find("cancelled: cancelled by the RunTask client"), std::string::npos)
      << result->exit_reason;
  ASSERT_EQ(result->tasks.size(), 1u);
  EXPECT_EQ(result->tasks[0].task, "tighten_release");
  EXPECT_TRUE(result->tasks[0].stopped);
  EXPECT_EQ(result->tasks[0].counted_attempts, 0);  // the halted attempt does not count
  // The attempt the cancel stopped (the last one) is recorded as halted, with the cancel's reason.
  const auto all_events = events.history();
  const auto halted = std::find_if(all_events.rbegin(), all_events.rend(),
                                   [](const adaptive_bt::RuntimeEvent& e)
                                   { return e.type == "attempt_ended" && e.task == "tighten_release"; });
  ASSERT_NE(halted, all_events.rend()) << "no attempt_ended event of tighten_release";
  EXPECT_EQ(halted->outcome, "halted") << halted->reason;
  EXPECT_NE(halted->reason.find("stopped: cancelled by the RunTask client"), std::string::npos) << halted->reason;

  // When the result came the recovery had finished: the gripper open, the arm where it started.
  const sensor_msgs::JointState end = joints.last();
  for (size_t i = 0; i < 6; ++i)
    EXPECT_NEAR(end.position[i], start.position[i], 0.03) << end.name[i];
  const auto history = arm_results.history();
  ASSERT_GT(history.size(), size_t(arm_results_before) + 1);
  EXPECT_EQ(history.back().status.status, actionlib_msgs::GoalStatus::SUCCEEDED);  // the retract arrived
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "executor_cancel_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
