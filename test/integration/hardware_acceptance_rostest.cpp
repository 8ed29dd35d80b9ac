// A goal that finishes before its goal callback has accepted it still reaches its final state
// (issue 7): the control thread used to get the goal before setAccepted(), so a goal that was
// already done when handed over was finished while still PENDING (actionlib ignores that) and
// then accepted, and stayed ACTIVE for ever. ScriptedHardware forces that interleaving on
// every goal through the scheduler (see its class comment).
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include "adaptive_bt/ExecuteJointTrajectoryAction.h"
#include "adaptive_bt/GripperCommandAction.h"
#include "adaptive_bt/NavigateBaseAction.h"
#include "hardware_test_helpers.h"

namespace
{
// Goals per action. The scheduler makes the interleaving all but certain, not certain: on a
// CPU shared with other busy processes a SCHED_IDLE thread still gets a small share of it.
constexpr int kGoals = 5;

std::unique_ptr<abt_test::LatestMessage<sensor_msgs::JointState>> g_joint_states;

/// Starts starving goal callbacks once the control thread is running (it pins itself to its
/// CPU on the first period after the script is applied).
void starveGoalCallbacks()
{
  ASSERT_TRUE(abt_test::waitFor([] { return g_joint_states->count() > 0; }, 20.0)) << "no joint states";
  ASSERT_TRUE(abt_test::scriptHardware({}, true)) << "cannot script the hardware";
  ros::WallDuration(0.1).sleep();
}

template <class Client>
void expectSucceededWithin(Client& client, double wall_s, int goal_number)
{
  const bool done = client.waitForResult(ros::Duration(wall_s));
  EXPECT_TRUE(done) << "goal " << goal_number << " is still " << client.getState().toString() << " after " << wall_s
                    << " s";
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED)
      << "goal " << goal_number << ": " << client.getState().getText();
}

}  // namespace

TEST(HardwareAcceptance, ArmGoalDoneAtHandOverSucceeds)
{
  ASSERT_NO_FATAL_FAILURE(starveGoalCallbacks());
  actionlib::SimpleActionClient<adaptive_bt::ExecuteJointTrajectoryAction> client("arm/execute_trajectory", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(20.0)));
  for (int goal = 1; goal <= kGoals; ++goal)
  {
    // One point at the current position at 0 s: done as soon as it starts.
    client.sendGoal(abt_test::moveJoint1(g_joint_states->last(), 0.0, 0.0));
    expectSucceededWithin(client, 3.0, goal);
  }
}

TEST(HardwareAcceptance, GripperGoalDoneBeforeAcceptanceSucceeds)
{
  ASSERT_NO_FATAL_FAILURE(starveGoalCallbacks());
  actionlib::SimpleActionClient<adaptive_bt::GripperCommandAction> client("gripper/command", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(20.0)));
  for (int goal = 1; goal <= kGoals; ++goal)
  {
    // The gripper is open already: it is still from the start and done after 25 periods, within
    // the 50 periods the control thread runs while the goal callback is starved.
    adaptive_bt::GripperCommandGoal open;
    open.close = false;
    open.max_effort = 1.0;
    client.sendGoal(open);
    expectSucceededWithin(client, 3.0, goal);
  }
}

TEST(HardwareAcceptance, NavigationGoalDoneAtHandOverSucceeds)
{
  ASSERT_NO_FATAL_FAILURE(starveGoalCallbacks());
  actionlib::SimpleActionClient<adaptive_bt::NavigateBaseAction> client("base/navigate", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(20.0)));
  for (int goal = 1; goal <= kGoals; ++goal)
  {
    adaptive_bt::NavigateBaseGoal here;  // the base is at the origin: no walk at all
    client.sendGoal(here);
    expectSucceededWithin(client, 3.0, goal);
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "hardware_acceptance_rostest");
  ros::NodeHandle nh;
  g_joint_states = std::make_unique<abt_test::LatestMessage<sensor_msgs::JointState>>(nh, "joint_states");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  g_joint_states.reset();
  return rc;
}
