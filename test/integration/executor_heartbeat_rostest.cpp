// Killing the standalone executor (SIGKILL: no shutdown code runs) during an arm motion: the
// heartbeat stops, and the hardware nodelet stops the arm by itself (HEARTBEAT_LOST). With the
// private parameter `signal: INT` (executor_sigint.test) it is stopped as Ctrl-C stops it
// instead: the executor halts the motion itself before it leaves (PREEMPTED, not the heartbeat).
#include <gtest/gtest.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <csignal>

#include "executor_test_helpers.h"

namespace
{
using abt_test::waitFor;

/// The process id of node `name`, asked from the node itself (as rosnode does); -1 if unknown.
int pidOf(const std::string& name)
{
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = name;
  if (!ros::master::execute("lookupNode", args, result, payload, true))
    return -1;
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port))
    return -1;
  XmlRpc::XmlRpcClient client(host.c_str(), int(port), "/");
  XmlRpc::XmlRpcValue caller, reply;
  caller[0] = ros::this_node::getName();
  if (!client.execute("getPid", caller, reply) || reply.getType() != XmlRpc::XmlRpcValue::TypeArray || reply.size() < 3)
    return -1;
  return static_cast<int>(reply[2]);
}
}  // namespace

TEST(ExecutorHeartbeat, KillingTheStandaloneExecutorStopsTheArm)
{
  abt_test::ExecutorWatch watch;
  ASSERT_EQ(watch.waitReady(60.0), "");
  auto& joints = watch.joints;
  auto& arm_results = watch.arm_results;
  auto& client = watch.client;
  const int pid = pidOf("/executor");
  ASSERT_GT(pid, 0) << "cannot find the executor's process";

  abt_test::RunTaskGoal goal(client);
  goal.send("", { "target=" + abt_test::armPositions(joints.last(), 1.0), "duration_s=8.0" });
  ASSERT_TRUE(waitFor([&] { return goal.state() == actionlib::SimpleClientGoalState::ACTIVE; }, 20.0));
  ros::WallDuration(1.0).sleep();  // about 0.12 rad into the motion
  ASSERT_GT(abt_test::armSpeed(joints.last()), 0.05) << "the arm does not move";
  const double joint1_at_kill = joints.last().position[0];
  std::string signal_name = "KILL";
  ros::NodeHandle("~").getParam("signal", signal_name);
  const bool interrupt = signal_name == "INT";
  ASSERT_EQ(::kill(pid, interrupt ? SIGINT : SIGKILL), 0);

  // Killed, the hardware notices within its heartbeat timeout (0.3 s) and stops the arm;
  // interrupted, the executor's own halt stops it first.
  ASSERT_TRUE(waitFor([&] { return arm_results.count() > 0; }, 3.0)) << "the arm's goal did not end";
  const auto ended = arm_results.last();
  EXPECT_EQ(ended.result.error_code, interrupt ? adaptive_bt::ExecuteJointTrajectoryResult::PREEMPTED
                                               : adaptive_bt::ExecuteJointTrajectoryResult::HEARTBEAT_LOST)
      << ended.result.error_string;
  ros::WallDuration(0.5).sleep();
  const double joint1_stopped = joints.last().position[0];
  ros::WallDuration(0.5).sleep();
  EXPECT_NEAR(joints.last().position[0], joint1_stopped, 0.005) << "the arm still moves";
  // It stopped well short of the 1 rad target: about 0.3 s of motion after the kill at most.
  EXPECT_LT(joint1_stopped - joint1_at_kill, 0.2);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "executor_heartbeat_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
