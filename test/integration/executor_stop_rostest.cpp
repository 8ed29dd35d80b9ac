// The stop path (docs/executor.md, "The stop path"), run by executor_stop.test (the executor
// sends the direct stop beside the cancel) and executor_stop_cancel_only.test (~direct_stop
// false: the cancel alone). In both the arm stops when a RunTask goal is cancelled during a
// motion; the direct stop's answers on /hardware/arm_stops say which path stopped it.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "adaptive_bt/ArmStop.h"
#include "adaptive_bt/ArmStopApplied.h"
#include "adaptive_bt/ExecuteJointTrajectoryAction.h"
#include "executor_test_helpers.h"

namespace
{
using abt_test::waitFor;
using adaptive_bt::ArmStopApplied;

bool expectDirectStop()
{
  bool direct = true;
  ros::NodeHandle("~").getParam("direct_stop", direct);
  return direct;
}

/// Waits until the arm has stopped and stays still; the joint1 angle it stopped at.
double waitStill(abt_test::LatestMessage<sensor_msgs::JointState>& joints)
{
  ros::WallDuration(0.3).sleep();
  const double stopped = joints.last().position[0];
  ros::WallDuration(0.5).sleep();
  EXPECT_NEAR(joints.last().position[0], stopped, 0.005) << "the arm still moves";
  return stopped;
}
}  // namespace

TEST(ExecutorStop, CancellingDuringAMotionStopsTheArm)
{
  const bool direct = expectDirectStop();
  abt_test::ExecutorWatch watch;
  abt_test::LatestMessage<ArmStopApplied> answers(watch.nh, "/hardware/arm_stops");
  ASSERT_EQ(watch.waitReady(60.0), "");
  auto& joints = watch.joints;

  abt_test::RunTaskGoal goal(watch.client);
  goal.send("", { "target=" + abt_test::armPositions(joints.last(), 1.0), "duration_s=8.0" });
  ASSERT_TRUE(waitFor([&] { return goal.state() == actionlib::SimpleClientGoalState::ACTIVE; }, 20.0));
  ros::WallDuration(1.0).sleep();
  ASSERT_GT(abt_test::armSpeed(joints.last()), 0.05) << "the arm does not move";
  const double joint1_at_cancel = joints.last().position[0];
  watch.client.cancelGoal();

  ASSERT_TRUE(waitFor([&] { return watch.arm_results.count() > 0; }, 3.0)) << "the arm's goal did not end";
  const auto ended = watch.arm_results.last();
  EXPECT_EQ(ended.status.status, actionlib_msgs::GoalStatus::PREEMPTED) << ended.status.text;
  const double stopped = waitStill(joints);
  EXPECT_LT(stopped - joint1_at_cancel, 0.1) << "the arm went on after the cancel";
  ASSERT_TRUE(goal.waitDone(10.0));
  EXPECT_EQ(goal.state(), actionlib::SimpleClientGoalState::PREEMPTED);

  if (direct)
  {
    // The direct stop came first and stopped the motion; the cancel found the goal ended.
    ASSERT_TRUE(waitFor([&] { return answers.count() > 0; }, 2.0)) << "no answer on /hardware/arm_stops";
    EXPECT_EQ(answers.count(), 1);
    const ArmStopApplied a = answers.last();
    EXPECT_EQ(a.stopped_by, ArmStopApplied::DIRECT);
    EXPECT_GT(a.stopped_ns, a.stop.reading_arrival_ns);
    EXPECT_GT(a.stop.reading_arrival_ns, 0u);
    EXPECT_EQ(ended.status.text, "stopped: the executor's direct stop");
  }
  else
  {
    ros::WallDuration(0.5).sleep();
    EXPECT_EQ(answers.count(), 0) << "a direct stop was sent with ~direct_stop false";
    EXPECT_EQ(ended.status.text, "cancelled: the arm stopped");
  }
}

TEST(ExecutorStop, ADirectStopOlderThanTheArmGoalLeavesItAlone)
{
  ros::NodeHandle nh;
  abt_test::LatestMessage<sensor_msgs::JointState> joints(nh, "/joint_states");
  abt_test::LatestMessage<ArmStopApplied> answers(nh, "/hardware/arm_stops");
  ros::Publisher stops = nh.advertise<adaptive_bt::ArmStop>("/arm/stop", 10);
  actionlib::SimpleActionClient<adaptive_bt::ExecuteJointTrajectoryAction> arm("/arm/execute_trajectory", true);
  ASSERT_TRUE(arm.waitForServer(ros::Duration(30.0)));
  ASSERT_TRUE(waitFor([&] { return joints.count() > 0 && stops.getNumSubscribers() > 0; }, 10.0));
  const int answers_before = answers.count();

  const ros::Time before_goal = ros::Time::now();
  ros::WallDuration(0.05).sleep();  // ROS time moves on (500 Hz of /clock)
  adaptive_bt::ExecuteJointTrajectoryGoal g;
  const sensor_msgs::JointState start = joints.last();
  for (size_t i = 0; i < 6; ++i)
    g.joint_names.push_back(start.name[i]);
  adaptive_bt::JointTrajectoryPoint p;
  p.positions.assign(start.position.begin(), start.position.begin() + 6);
  p.positions[0] -= 1.0;
  p.time_from_start = ros::Duration(8.0);
  g.points.push_back(p);
  arm.sendGoal(g);
  ASSERT_TRUE(waitFor([&] { return arm.getState() == actionlib::SimpleClientGoalState::ACTIVE; }, 5.0));
  ros::WallDuration(0.5).sleep();

  adaptive_bt::ArmStopPtr old_stop(new adaptive_bt::ArmStop);
  old_stop->header.stamp = before_goal;
  stops.publish(old_stop);
  ASSERT_TRUE(waitFor([&] { return answers.count() > answers_before; }, 2.0));
  EXPECT_EQ(answers.last().stopped_by, ArmStopApplied::NONE);
  ros::WallDuration(0.3).sleep();
  EXPECT_EQ(arm.getState(), actionlib::SimpleClientGoalState::ACTIVE);
  EXPECT_GT(abt_test::armSpeed(joints.last()), 0.05) << "the old stop stopped the newer goal";

  adaptive_bt::ArmStopPtr stop(new adaptive_bt::ArmStop);
  stop->header.stamp = ros::Time::now();
  stops.publish(stop);
  ASSERT_TRUE(waitFor([&] { return answers.count() > answers_before + 1; }, 2.0));
  EXPECT_EQ(answers.last().stopped_by, ArmStopApplied::DIRECT);
  ASSERT_TRUE(waitFor([&] { return arm.getState().isDone(); }, 2.0));
  EXPECT_EQ(arm.getState(), actionlib::SimpleClientGoalState::PREEMPTED);
  waitStill(joints);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "executor_stop_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
