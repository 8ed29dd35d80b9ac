// An exception from the Hardware backend (issue 7): it stops the arm, aborts the goals with
// the message and keeps the manager alive; the nodelet latches the fault, publishes it on
// ~fault, rejects new goals with the reason, and ~reset clears it (a backend that still throws
// latches it again). ScriptedHardware (test/test_plugins) throws from the calls it is told to.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>

#include <functional>

#include "adaptive_bt/ExecuteJointTrajectoryAction.h"
#include "adaptive_bt/GripperCommandAction.h"
#include "adaptive_bt/HardwareFault.h"
#include "adaptive_bt/NavigateBaseAction.h"
#include "hardware_test_helpers.h"

namespace
{
using abt_test::waitFor;
using ArmClient = actionlib::SimpleActionClient<adaptive_bt::ExecuteJointTrajectoryAction>;
using GripperClient = actionlib::SimpleActionClient<adaptive_bt::GripperCommandAction>;
using BaseClient = actionlib::SimpleActionClient<adaptive_bt::NavigateBaseAction>;
using State = actionlib::SimpleClientGoalState;

std::unique_ptr<abt_test::LatestMessage<sensor_msgs::JointState>> g_joint_states;
std::unique_ptr<abt_test::LatestMessage<adaptive_bt::HardwareFault>> g_fault;
std::unique_ptr<ArmClient> g_arm;
std::unique_ptr<GripperClient> g_gripper;
std::unique_ptr<BaseClient> g_base;

bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

void connect()
{
  ASSERT_TRUE(waitFor([] { return g_joint_states->count() > 0; }, 20.0)) << "no joint states";
  ASSERT_TRUE(g_arm->waitForServer(ros::Duration(20.0)));
  ASSERT_TRUE(g_gripper->waitForServer(ros::Duration(20.0)));
  ASSERT_TRUE(g_base->waitForServer(ros::Duration(20.0)));
}

bool faultActive()
{
  return g_fault->count() > 0 && g_fault->last().active;
}

std_srvs::Trigger::Response callReset()
{
  std_srvs::Trigger trigger;
  EXPECT_TRUE(ros::service::waitForService("hardware/reset", ros::Duration(10.0))) << "no hardware/reset service";
  EXPECT_TRUE(ros::service::call("hardware/reset", trigger)) << "hardware/reset failed";
  return trigger.response;
}

/// Heals the backend and clears the fault through ~reset.
void healAndReset()
{
  ASSERT_TRUE(abt_test::scriptHardware({}));
  const auto response = callReset();
  EXPECT_TRUE(response.success) << response.message;
  EXPECT_TRUE(waitFor([] { return !faultActive(); }, 5.0)) << "the fault is still latched: " << g_fault->last().message;
}

/// Waits for the latched fault and checks that it names `call`.
void expectFaultIn(const std::string& call)
{
  ASSERT_TRUE(waitFor(faultActive, 5.0)) << "no fault latched after " << call << " threw";
  const auto fault = g_fault->last();
  EXPECT_EQ(fault.call, call);
  EXPECT_TRUE(contains(fault.message, "scripted failure of " + call)) << fault.message;
}

adaptive_bt::NavigateBaseGoal walkForward(double distance_m)
{
  adaptive_bt::NavigateBaseGoal goal;
  goal.x = distance_m;
  return goal;
}

adaptive_bt::GripperCommandGoal closeGripper()
{
  adaptive_bt::GripperCommandGoal goal;
  goal.close = true;
  goal.max_effort = 5.0;
  return goal;
}

}  // namespace

TEST(HardwareFaults, StartsClear)
{
  ASSERT_NO_FATAL_FAILURE(connect());
  ASSERT_TRUE(waitFor([] { return g_fault->count() > 0; }, 10.0)) << "nothing on hardware/fault";
  const auto fault = g_fault->last();
  EXPECT_FALSE(fault.active);
  EXPECT_TRUE(fault.message.empty()) << fault.message;
}

TEST(HardwareFaults, WriteFailureAbortsTheGoalsAndRejectsNewOnesUntilReset)
{
  ASSERT_NO_FATAL_FAILURE(connect());
  g_arm->sendGoal(abt_test::moveJoint1(g_joint_states->last(), 0.5, 4.0));
  g_base->sendGoal(walkForward(3.0));
  ros::WallDuration(0.3).sleep();
  ASSERT_TRUE(abt_test::scriptHardware({ "write" }));

  ASSERT_TRUE(g_arm->waitForResult(ros::Duration(5.0))) << "the arm goal is still " << g_arm->getState().toString();
  EXPECT_EQ(g_arm->getState(), State::ABORTED);
  EXPECT_EQ(g_arm->getResult()->error_code, adaptive_bt::ExecuteJointTrajectoryResult::HARDWARE_FAULT);
  EXPECT_TRUE(contains(g_arm->getResult()->error_string, "scripted failure of write()"))
      << g_arm->getResult()->error_string;
  ASSERT_TRUE(g_base->waitForResult(ros::Duration(5.0))) << "the base goal is still " << g_base->getState().toString();
  EXPECT_EQ(g_base->getState(), State::ABORTED);
  EXPECT_TRUE(contains(g_base->getState().getText(), "scripted failure of write()")) << g_base->getState().getText();
  EXPECT_FALSE(g_base->getResult()->arrived);

  expectFaultIn("write()");
  EXPECT_TRUE(g_fault->last().commands_halted) << "write() threw, so it must not be called again";

  // New goals are rejected with the reason while the fault is latched.
  g_arm->sendGoal(abt_test::moveJoint1(g_joint_states->last(), 0.1, 1.0));
  ASSERT_TRUE(g_arm->waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(g_arm->getState(), State::REJECTED);
  EXPECT_EQ(g_arm->getResult()->error_code, adaptive_bt::ExecuteJointTrajectoryResult::HARDWARE_FAULT);
  EXPECT_TRUE(contains(g_arm->getResult()->error_string, "scripted failure of write()"))
      << g_arm->getResult()->error_string;
  EXPECT_TRUE(contains(g_arm->getResult()->error_string, "reset")) << g_arm->getResult()->error_string;
  g_gripper->sendGoal(closeGripper());
  ASSERT_TRUE(g_gripper->waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(g_gripper->getState(), State::REJECTED);
  EXPECT_TRUE(contains(g_gripper->getState().getText(), "scripted failure of write()"));
  g_base->sendGoal(walkForward(1.0));
  ASSERT_TRUE(g_base->waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(g_base->getState(), State::REJECTED);

  // The manager is alive and still publishes what read() gives.
  const int before = g_joint_states->count();
  EXPECT_TRUE(waitFor([before] { return g_joint_states->count() > before + 10; }, 5.0));

  // A reset while write() still throws clears the latch, and the next period latches it again.
  const size_t history_before = g_fault->history().size();
  const auto response = callReset();
  EXPECT_TRUE(response.success) << response.message;
  ASSERT_TRUE(waitFor(
      [history_before]
      {
        const auto history = g_fault->history();
        return history.size() >= history_before + 2 && !history[history_before].active && history.back().active;
      },
      5.0))
      << "the fault was not cleared and latched again";
  expectFaultIn("write()");
  g_arm->sendGoal(abt_test::moveJoint1(g_joint_states->last(), 0.1, 1.0));
  ASSERT_TRUE(g_arm->waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(g_arm->getState(), State::REJECTED);

  // Healed and reset: goals run again.
  ASSERT_NO_FATAL_FAILURE(healAndReset());
  g_arm->sendGoal(abt_test::moveJoint1(g_joint_states->last(), 0.1, 0.5));
  ASSERT_TRUE(g_arm->waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(g_arm->getState(), State::SUCCEEDED) << g_arm->getState().getText();
}

TEST(HardwareFaults, ResetFailsWhileReadStillThrows)
{
  ASSERT_NO_FATAL_FAILURE(connect());
  ASSERT_TRUE(abt_test::scriptHardware({ "read" }));
  expectFaultIn("read()");
  EXPECT_FALSE(g_fault->last().commands_halted) << "the arm stopped, so write() may keep holding it";
  // No reading, nothing published: never stale joint states.
  ros::WallDuration(0.1).sleep();
  const int frozen = g_joint_states->count();
  ros::WallDuration(0.3).sleep();
  EXPECT_EQ(g_joint_states->count(), frozen);

  const auto response = callReset();
  EXPECT_FALSE(response.success);
  EXPECT_TRUE(contains(response.message, "scripted failure of read()")) << response.message;
  EXPECT_TRUE(faultActive());

  ASSERT_NO_FATAL_FAILURE(healAndReset());
  EXPECT_TRUE(waitFor([frozen] { return g_joint_states->count() > frozen + 10; }, 5.0))
      << "joint states did not resume";
}

TEST(HardwareFaults, WhenStoppingTheArmFailsTooCommandsHalt)
{
  ASSERT_NO_FATAL_FAILURE(connect());
  g_arm->sendGoal(abt_test::moveJoint1(g_joint_states->last(), 0.5, 4.0));
  ros::WallDuration(0.3).sleep();
  ASSERT_TRUE(abt_test::scriptHardware({ "trajectoryStatus", "stopTrajectory" }));
  ASSERT_TRUE(g_arm->waitForResult(ros::Duration(5.0))) << "the arm goal is still " << g_arm->getState().toString();
  EXPECT_EQ(g_arm->getState(), State::ABORTED);
  EXPECT_TRUE(contains(g_arm->getResult()->error_string, "scripted failure of trajectoryStatus()"))
      << g_arm->getResult()->error_string;
  expectFaultIn("trajectoryStatus()");
  const auto fault = g_fault->last();
  EXPECT_TRUE(fault.commands_halted);
  EXPECT_TRUE(contains(fault.message, "scripted failure of stopTrajectory()")) << fault.message;

  // write() is no longer called: ScriptedHardware's clock (advanced by write()) stands still,
  // while read() keeps the joint states coming.
  ros::WallDuration(0.1).sleep();
  const double stamp_s = g_joint_states->last().header.stamp.toSec();
  const int count = g_joint_states->count();
  ros::WallDuration(0.3).sleep();
  EXPECT_GT(g_joint_states->count(), count + 10);
  EXPECT_EQ(g_joint_states->last().header.stamp.toSec(), stamp_s);

  ASSERT_NO_FATAL_FAILURE(healAndReset());
  EXPECT_TRUE(waitFor([stamp_s] { return g_joint_states->last().header.stamp.toSec() > stamp_s; }, 5.0))
      << "write() was not called again after the reset";
}

// Every other backend call: the exception latches a fault naming the call, and the goal that
// made the call is rejected (goal callbacks) or aborted (control thread, cancel callbacks).
TEST(HardwareFaults, EveryBackendCallIsGuarded)
{
  ASSERT_NO_FATAL_FAILURE(connect());
  struct Case
  {
    std::string call;
    std::function<void()> trigger_and_check;
  };
  const auto rejected = [](auto& client)
  {
    ASSERT_TRUE(client->waitForResult(ros::Duration(5.0)));
    EXPECT_EQ(client->getState(), State::REJECTED);
    EXPECT_TRUE(contains(client->getState().getText(), "scripted failure of")) << client->getState().getText();
  };
  const auto aborted = [](auto& client)
  {
    ASSERT_TRUE(client->waitForResult(ros::Duration(5.0))) << "still " << client->getState().toString();
    EXPECT_EQ(client->getState(), State::ABORTED);
    EXPECT_TRUE(contains(client->getState().getText(), "scripted failure of")) << client->getState().getText();
  };
  const std::vector<Case> cases = {
    { "frames", [] {} },
    { "startTrajectory",
      [&]
      {
        g_arm->sendGoal(abt_test::moveJoint1(g_joint_states->last(), 0.1, 1.0));
        rejected(g_arm);
      } },
    { "commandGripper",
      [&]
      {
        g_gripper->sendGoal(closeGripper());
        rejected(g_gripper);
      } },
    { "gripperPosition",
      [&]
      {
        g_gripper->sendGoal(closeGripper());
        rejected(g_gripper);
      } },
    { "navigateTo",
      [&]
      {
        g_base->sendGoal(walkForward(1.0));
        rejected(g_base);
      } },
    { "isNavigating",
      [&]
      {
        g_base->sendGoal(walkForward(1.0));
        aborted(g_base);
      } },
    { "stopNavigation",
      [&]
      {
        g_base->sendGoal(walkForward(1.0));
        ros::WallDuration(0.2).sleep();
        g_base->cancelGoal();
        aborted(g_base);
      } },
    { "stopTrajectory",
      [&]
      {
        g_arm->sendGoal(abt_test::moveJoint1(g_joint_states->last(), -0.2, 2.0));
        ros::WallDuration(0.2).sleep();
        g_arm->cancelGoal();
        aborted(g_arm);
      } },
  };
  for (const auto& c : cases)
  {
    SCOPED_TRACE(c.call + "()");
    ASSERT_TRUE(abt_test::scriptHardware({ c.call }));
    c.trigger_and_check();
    expectFaultIn(c.call + "()");
    ASSERT_NO_FATAL_FAILURE(healAndReset());
  }
  // isGrasping() is called when the gripper has stopped moving: it aborts the gripper goal.
  SCOPED_TRACE("isGrasping()");
  ASSERT_TRUE(abt_test::scriptHardware({ "isGrasping" }));
  g_gripper->sendGoal(closeGripper());
  aborted(g_gripper);
  expectFaultIn("isGrasping()");
  ASSERT_NO_FATAL_FAILURE(healAndReset());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "hardware_faults_rostest");
  ros::NodeHandle nh;
  g_joint_states = std::make_unique<abt_test::LatestMessage<sensor_msgs::JointState>>(nh, "joint_states");
  g_fault = std::make_unique<abt_test::LatestMessage<adaptive_bt::HardwareFault>>(nh, "hardware/fault");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  g_arm = std::make_unique<ArmClient>("arm/execute_trajectory", true);
  g_gripper = std::make_unique<GripperClient>("gripper/command", true);
  g_base = std::make_unique<BaseClient>("base/navigate", true);
  const int rc = RUN_ALL_TESTS();
  g_arm.reset();
  g_gripper.reset();
  g_base.reset();
  spinner.stop();
  g_joint_states.reset();
  g_fault.reset();
  return rc;
}
