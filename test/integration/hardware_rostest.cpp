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

namespace
{
using Client = actionlib::SimpleActionClient<adaptive_bt::ExecuteJointTrajectoryAction>;

std::mutex g_mutex;
sensor_msgs::JointState g_last;
int g_joint_states = 0;
double g_clock_s = -1.0;
std::atomic<bool> g_heartbeat { true };

void jointCb(const sensor_msgs::JointState::ConstPtr& m)
{
  std::lock_guard<std::mutex> l(g_mutex);
  g_last = *m;
  ++g_joint_states;
}
void clockCb(const rosgraph_msgs::Clock::ConstPtr& m)
{
  std::lock_guard<std::mutex> l(g_mutex);
  g_clock_s = m->clock.toSec();
}

sensor_msgs::JointState last()
{
  std::lock_guard<std::mutex> l(g_mutex);
  return g_last;
}

bool waitFor(const std::function<bool()>& pred, double wall_s)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_s);
  while (ros::WallTime::now() < end)
  {
    if (pred())
      return true;
    ros::WallDuration(0.01).sleep();
  }
  return pred();
}

adaptive_bt::ExecuteJointTrajectoryGoal moveJoint1(double delta_rad, double seconds)
{
  const auto js = last();
  adaptive_bt::ExecuteJointTrajectoryGoal goal;
  goal.joint_names = { "joint1", "joint2", "joint3", "joint4", "joint5", "joint6" };
  adaptive_bt::JointTrajectoryPoint p;
  p.positions.assign(js.position.begin(), js.position.begin() + 6);
  p.positions[0] += delta_rad;
  p.time_from_start = ros::Duration(seconds);
  goal.points.push_back(p);
  return goal;
}

}  // namespace

TEST(HardwareNodelet, JointStatesClockAndTf)
{
  ASSERT_TRUE(waitFor([] { return g_joint_states > 20; }, 20.0)) << "no joint states";
  const auto js = last();
  ASSERT_EQ(js.name.size(), 7u);
  EXPECT_EQ(js.name[0], "joint1");
  EXPECT_EQ(js.name[6], "jointGripper");
  ASSERT_EQ(js.effort.size(), 7u);
  EXPECT_GT(std::fabs(js.effort[1]), 1.0);  // joint2 holds the arm against gravity
  EXPECT_GT(js.header.stamp.toSec(), 0.0);

  double c0;
  {
    std::lock_guard<std::mutex> l(g_mutex);
    c0 = g_clock_s;
  }
  ASSERT_GE(c0, 0.0) << "no /clock";
  EXPECT_TRUE(waitFor(
      [c0]
      {
        std::lock_guard<std::mutex> l(g_mutex);
        return g_clock_s > c0 + 0.5;
      },
      5.0));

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
  ASSERT_TRUE(waitFor([] { return g_joint_states > 0; }, 10.0));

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

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "hardware_rostest");
  ros::NodeHandle nh;
  ros::Subscriber js = nh.subscribe("joint_states", 10, jointCb);
  ros::Subscriber clock = nh.subscribe("/clock", 10, clockCb);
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
  return rc;
}
