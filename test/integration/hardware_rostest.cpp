// The hardware nodelet under a master: joint states with efforts, /clock, tf, and the arm
// action (round trip, preemption, bad goals, heartbeat loss).
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include "adaptive_bt/ExecuteJointTrajectoryAction.h"
#include "adaptive_bt/GripperCommandAction.h"
#include "adaptive_bt/NavigateBaseAction.h"
#include "hardware_test_helpers.h"

namespace
{
using Client = actionlib::SimpleActionClient<adaptive_bt::ExecuteJointTrajectoryAction>;
using abt_test::waitFor;

std::unique_ptr<abt_test::LatestMessage<sensor_msgs::JointState>> g_joint_states;
std::unique_ptr<abt_test::LatestMessage<rosgraph_msgs::Clock>> g_clock;
std::atomic<bool> g_heartbeat { true };

sensor_msgs::JointState last()
{
  return g_joint_states->last();
}

adaptive_bt::ExecuteJointTrajectoryGoal moveJoint1(double delta_rad, double seconds)
{
  return abt_test::moveJoint1(last(), delta_rad, seconds);
}

/// The base's planar pose in the world from tf (NaN when there is none yet).
struct PlanarPose
{
  double x_m = std::nan(""), y_m = std::nan(""), yaw_rad = std::nan("");
};
PlanarPose basePose(tf2_ros::Buffer& buffer)
{
  PlanarPose pose;
  try
  {
    const auto t = buffer.lookupTransform("world", "base", ros::Time(0)).transform;
    pose.x_m = t.translation.x;
    pose.y_m = t.translation.y;
    const auto& q = t.rotation;
    pose.yaw_rad = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  }
  catch (const tf2::TransformException&)
  {
  }
  return pose;
}
double baseX(tf2_ros::Buffer& buffer)
{
  return basePose(buffer).x_m;
}

}  // namespace

TEST(HardwareNodelet, JointStatesClockAndTf)
{
  ASSERT_TRUE(waitFor([] { return g_joint_states->count() > 20; }, 20.0)) << "no joint states";
  const auto js = last();
  ASSERT_EQ(js.name.size(), 7u);
  EXPECT_EQ(js.name[0], "joint1");
  EXPECT_EQ(js.name[6], "jointGripper");
  ASSERT_EQ(js.effort.size(), 7u);
  EXPECT_GT(std::fabs(js.effort[1]), 1.0);  // joint2 holds the arm against gravity
  EXPECT_GT(js.header.stamp.toSec(), 0.0);

  // Its subscription may connect after the joint states' one.
  ASSERT_TRUE(waitFor([] { return g_clock->count() > 0; }, 10.0)) << "no /clock";
  const double c0 = g_clock->last().clock.toSec();
  EXPECT_TRUE(waitFor([c0] { return g_clock->last().clock.toSec() > c0 + 0.5; }, 5.0));

  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  std::string error;
  ASSERT_TRUE(waitFor([&] { return buffer.canTransform("world", "tool", ros::Time(0), &error); }, 10.0)) << error;
  const auto t = buffer.lookupTransform("world", "tool", ros::Time(0));
  EXPECT_GT(t.transform.translation.x, 0.3);  // in front of the base
  EXPECT_TRUE(buffer.canTransform("world", "needle_valve_handle", ros::Time(0)));
  EXPECT_TRUE(buffer.canTransform("link06", "wrist_camera", ros::Time(0)));
}

TEST(HardwareNodelet, TrajectoryRoundTripPreemptionAndBadGoals)
{
  Client client("arm/execute_trajectory", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(20.0)));
  ASSERT_TRUE(waitFor([] { return g_joint_states->count() > 0; }, 10.0));

  // Round trip.
  const double j1 = last().position[0];
  int feedback = 0;
  client.sendGoal(moveJoint1(0.2, 1.0), Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                  [&](const adaptive_bt::ExecuteJointTrajectoryFeedbackConstPtr& f)
                  { feedback += f->progress >= 0.0 ? 1 : 0; });
  ASSERT_TRUE(client.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << client.getState().getText();
  EXPECT_EQ(client.getResult()->error_code, 0);
  EXPECT_EQ(client.getResult()->peak_effort.size(), 6u);
  EXPECT_GT(feedback, 0);
  ros::Duration(0.3).sleep();
  EXPECT_NEAR(last().position[0], j1 + 0.2, 0.01);

  // Preemption: cancelling stops the arm at once.
  client.sendGoal(moveJoint1(-1.0, 4.0));
  ros::Duration(0.8).sleep();
  client.cancelGoal();
  ASSERT_TRUE(client.waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::PREEMPTED) << client.getState().getText();
  ros::Duration(0.2).sleep();
  const double stopped = last().position[0];
  ros::Duration(0.5).sleep();
  EXPECT_NEAR(last().position[0], stopped, 0.01);
  EXPECT_GT(stopped, j1 + 0.2 - 0.9);  // it did not finish the motion

  // Bad goals are rejected with the reason, never executed.
  auto nan_goal = moveJoint1(0.1, 1.0);
  nan_goal.points[0].positions[2] = std::nan("");
  client.sendGoal(nan_goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::REJECTED);
  EXPECT_NE(client.getResult()->error_string.find("joint3 is not a number"), std::string::npos)
      << client.getResult()->error_string;
  auto unknown = moveJoint1(0.1, 1.0);
  unknown.joint_names[4] = "elbow";
  client.sendGoal(unknown);
  ASSERT_TRUE(client.waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::REJECTED);
  EXPECT_NE(client.getResult()->error_string.find("unknown joint 'elbow'"), std::string::npos);
  auto beyond = moveJoint1(0.0, 10.0);
  beyond.points[0].positions[1] = 3.5;
  client.sendGoal(beyond);
  ASSERT_TRUE(client.waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::REJECTED);
}

TEST(HardwareNodelet, ArmStopsWhenTheHeartbeatStops)
{
  Client client("arm/execute_trajectory", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(20.0)));
  g_heartbeat = false;
  client.sendGoal(moveJoint1(0.5, 4.0));
  ASSERT_TRUE(client.waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(client.getResult()->error_code, adaptive_bt::ExecuteJointTrajectoryResult::HEARTBEAT_LOST);
  g_heartbeat = true;
}

TEST(HardwareNodelet, GripperAndBaseActions)
{
  actionlib::SimpleActionClient<adaptive_bt::GripperCommandAction> gripper("gripper/command", true);
  ASSERT_TRUE(gripper.waitForServer(ros::Duration(20.0)));
  adaptive_bt::GripperCommandGoal close;
  close.close = true;
  close.max_effort = 5.0;
  gripper.sendGoal(close);
  ASSERT_TRUE(gripper.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(gripper.getState(), actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_FALSE(gripper.getResult()->grasped);  // nothing between the jaws here
  EXPECT_NEAR(last().position[6], 0.0, 1e-3);  // closed (the reading has 1e-4 rad of noise)
  close.max_effort = std::nan("");
  gripper.sendGoal(close);
  ASSERT_TRUE(gripper.waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(gripper.getState(), actionlib::SimpleClientGoalState::REJECTED);

  actionlib::SimpleActionClient<adaptive_bt::NavigateBaseAction> base("base/navigate", true);
  ASSERT_TRUE(base.waitForServer(ros::Duration(20.0)));
  adaptive_bt::NavigateBaseGoal goal;
  goal.x = 0.3;
  goal.y = 0.0;
  goal.yaw = 0.0;
  base.sendGoal(goal);
  ASSERT_TRUE(base.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(base.getState(), actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_NEAR(base.getResult()->duration, 0.3 / 0.3, 1e-6);  // 0.3 m at 0.3 m/s
}

namespace
{
/// A goal 3 m ahead of `start` (10 s at 0.3 m/s), facing as it does.
adaptive_bt::NavigateBaseGoal threeMetresAhead(const PlanarPose& start)
{
  adaptive_bt::NavigateBaseGoal far;
  far.x = start.x_m + 3.0;
  far.y = start.y_m;
  far.yaw = start.yaw_rad;
  return far;
}
}  // namespace

// Cancelling a navigation goal stops the base where it is (issue 7); a newer goal replaces the
// running one, which ends PREEMPTED instead of staying ACTIVE.
TEST(HardwareNodelet, CancellingNavigationStopsTheBase)
{
  actionlib::SimpleActionClient<adaptive_bt::NavigateBaseAction> base("base/navigate", true);
  ASSERT_TRUE(base.waitForServer(ros::Duration(20.0)));
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  ASSERT_TRUE(waitFor([&] { return std::isfinite(baseX(buffer)); }, 10.0)) << "no world->base transform";
  const PlanarPose start = basePose(buffer);
  const double x0 = start.x_m;

  const adaptive_bt::NavigateBaseGoal far = threeMetresAhead(start);
  base.sendGoal(far);
  ASSERT_TRUE(waitFor([&] { return baseX(buffer) > x0 + 0.05; }, 5.0)) << "the base did not start walking";
  base.cancelGoal();
  ASSERT_TRUE(base.waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(base.getState(), actionlib::SimpleClientGoalState::PREEMPTED) << base.getState().getText();
  EXPECT_FALSE(base.getResult()->arrived);
  ros::Duration(0.2).sleep();  // tf is broadcast at 100 Hz
  const double stopped = baseX(buffer);
  ros::Duration(1.0).sleep();
  EXPECT_NEAR(baseX(buffer), stopped, 1e-3) << "the base kept walking after its goal was cancelled";
  EXPECT_LT(stopped, x0 + 1.5);

  // A newer goal replaces the walking one: the first ends PREEMPTED, the second arrives.
  actionlib::SimpleActionClient<adaptive_bt::NavigateBaseAction> other("base/navigate", true);
  ASSERT_TRUE(other.waitForServer(ros::Duration(20.0)));
  base.sendGoal(far);
  ros::Duration(0.3).sleep();
  adaptive_bt::NavigateBaseGoal back = far;
  back.x = stopped;
  other.sendGoal(back);
  ASSERT_TRUE(base.waitForResult(ros::Duration(5.0))) << "the replaced goal stayed " << base.getState().toString();
  EXPECT_EQ(base.getState(), actionlib::SimpleClientGoalState::PREEMPTED) << base.getState().getText();
  ASSERT_TRUE(other.waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(other.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << other.getState().getText();
  ros::Duration(0.2).sleep();
  EXPECT_NEAR(baseX(buffer), stopped, 1e-3);
}

// The base, like the arm, stops when the heartbeat stops: the executor that sent it is gone, so
// nobody would stop it at its goal (before the fix it walked on and the goal SUCCEEDED).
TEST(HardwareNodelet, BaseStopsWhenTheHeartbeatStops)
{
  actionlib::SimpleActionClient<adaptive_bt::NavigateBaseAction> base("base/navigate", true);
  ASSERT_TRUE(base.waitForServer(ros::Duration(20.0)));
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  ASSERT_TRUE(waitFor([&] { return std::isfinite(baseX(buffer)); }, 10.0)) << "no world->base transform";
  const PlanarPose start = basePose(buffer);
  const adaptive_bt::NavigateBaseGoal far = threeMetresAhead(start);
  base.sendGoal(far);
  ASSERT_TRUE(waitFor([&] { return baseX(buffer) > start.x_m + 0.05; }, 5.0)) << "the base did not start walking";
  g_heartbeat = false;
  ASSERT_TRUE(base.waitForResult(ros::Duration(5.0))) << "the base walked on without a heartbeat";
  g_heartbeat = true;
  EXPECT_EQ(base.getState(), actionlib::SimpleClientGoalState::ABORTED) << base.getState().getText();
  EXPECT_NE(base.getState().getText().find("no heartbeat"), std::string::npos) << base.getState().getText();
  EXPECT_FALSE(base.getResult()->arrived);
  ros::Duration(0.2).sleep();
  const double stopped = baseX(buffer);
  ros::Duration(1.0).sleep();
  EXPECT_NEAR(baseX(buffer), stopped, 1e-3) << "the base kept walking";
  EXPECT_LT(stopped, start.x_m + 1.5);
  // Back where it started, for the tests after this one.
  base.sendGoal(
      [&]
      {
        adaptive_bt::NavigateBaseGoal back = far;
        back.x = start.x_m;
        return back;
      }());
  ASSERT_TRUE(base.waitForResult(ros::Duration(10.0)));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "hardware_rostest");
  ros::NodeHandle nh;
  g_joint_states = std::make_unique<abt_test::LatestMessage<sensor_msgs::JointState>>(nh, "joint_states");
  g_clock = std::make_unique<abt_test::LatestMessage<rosgraph_msgs::Clock>>(nh, "/clock");
  ros::Publisher heartbeat = nh.advertise<std_msgs::Empty>("heartbeat", 10);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  std::atomic<bool> stop { false };
  std::thread beat(
      [&]
      {
        while (!stop)
        {
          if (g_heartbeat)
            heartbeat.publish(std_msgs::Empty());
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
      });
  const int rc = RUN_ALL_TESTS();
  stop = true;
  beat.join();
  spinner.stop();
  g_joint_states.reset();
  g_clock.reset();
  return rc;
}
