// The executor's robot interfaces over ROS (RosArmMotion, RosGripperControl, RosBaseMotion)
// under the generic robot actions and a TaskExecutor, against action servers of this test that
// fail on purpose: what the hardware says (the arm's error_string, the gripper's and the base's
// goal status text) and an action that is not connected reach the goal's exit reason. No
// hardware nodelet: one process, its callbacks served by this thread (ros::spinOnce()), so the
// clients' state is only touched here.
#include <actionlib/server/action_server.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <boost/make_shared.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "../common/robot_actions_executor.h"
#include "adaptive_bt/ExecuteJointTrajectoryAction.h"
#include "adaptive_bt/GripperCommandAction.h"
#include "adaptive_bt/NavigateBaseAction.h"
#include "resources/ros_arm_motion.h"
#include "resources/ros_base_motion.h"
#include "resources/ros_gripper_control.h"
#include "resources/ros_joint_state_source.h"

using namespace adaptive_bt;
using adaptive_bt::nodelets::RosArmMotion;
using adaptive_bt::nodelets::RosBaseMotion;
using adaptive_bt::nodelets::RosGripperControl;
using adaptive_bt::nodelets::RosJointStateSource;
using ::testing::HasSubstr;

namespace
{
/// Serves callbacks on this thread until `done` or `wall_s` passed.
bool spinUntil(const std::function<bool()>& done, double wall_s)
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_s);
  while (ros::ok() && ros::WallTime::now() < end)
  {
    ros::spinOnce();
    if (done())
      return true;
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

/// An action server that aborts every goal it takes, with `result` and `text`.
template <class Action>
class AbortingServer
{
public:
  using Server = actionlib::ActionServer<Action>;
  using Result = typename Action::_action_result_type::_result_type;

  AbortingServer(ros::NodeHandle& nh, const std::string& name, Result result, std::string text)
      : result_(std::move(result)), text_(std::move(text))
  {
    server_ = std::make_unique<Server>(
        nh, name,
        [this](typename Server::GoalHandle goal)
        {
          goal.setAccepted();
          goal.setAborted(result_, text_);
        },
        false);
    server_->start();
  }

private:
  Result result_;
  std::string text_;
  std::unique_ptr<Server> server_;
};

/// Runs the goal of `x`'s tree, ticking at 100 Hz (wall time: the tree's clock is the steady
/// clock) until it ends.
GoalResult run(abt_test::RobotActionsExecutor& x, double wall_s = 10.0)
{
  EXPECT_TRUE(x.executor->start("", {}).accepted);
  std::vector<GoalResult> ended;
  spinUntil(
      [&]
      {
        x.executor->tick();
        ended = x.executor->takeEndedGoals();
        return !ended.empty();
      },
      wall_s);
  if (ended.empty())
  {
    ADD_FAILURE() << "the goal did not end within " << wall_s << " s";
    return GoalResult();
  }
  return ended.front();
}

/// A walk of adaptive_bt.WalkBaseTo named `walk` on `base`, to its end.
GoalResult walkWith(const std::shared_ptr<RosBaseMotion>& base)
{
  auto resources = std::make_shared<ResourceRegistry>();
  resources->add<BaseMotion>(base);
  abt_test::RobotActionsExecutor walk(resources, R"(<adaptive_bt.WalkBaseTo name="walk" x_m="1" y_m="0"/>)");
  return run(walk);
}

/// A joint state of the arm at zero, for RosArmMotion::currentPositions().
sensor_msgs::JointState::ConstPtr armAtZero(const std::vector<std::string>& joints)
{
  auto m = boost::make_shared<sensor_msgs::JointState>();
  m->header.stamp = ros::Time::now();
  m->name = joints;
  m->position.assign(joints.size(), 0.0);
  m->velocity.assign(joints.size(), 0.0);
  m->effort.assign(joints.size(), 0.0);
  return m;
}
}  // namespace

TEST(ExecutorResources, AGripperCommandWhileTheActionIsNotConnectedFailsTheAction)
{
  ros::NodeHandle nh;
  auto joint_states = std::make_shared<RosJointStateSource>();
  auto gripper = std::make_shared<RosGripperControl>(nh, "no_gripper/command", "jointGripper", joint_states);
  ASSERT_TRUE(gripper->connect());
  ASSERT_FALSE(gripper->isServerConnected());
  auto resources = std::make_shared<ResourceRegistry>();
  resources->add<GripperControl>(gripper);
  // Opening expects nothing: before, the dropped command let it succeed on jaws that never moved.
  abt_test::RobotActionsExecutor open(resources, R"(<adaptive_bt.OpenGripper name="open"/>)");
  const GoalResult r = run(open);
  EXPECT_EQ(r.state, GoalState::ABORTED);
  EXPECT_THAT(r.exit_reason, HasSubstr("node 'open' (adaptive_bt.OpenGripper)"));
  EXPECT_THAT(r.exit_reason, HasSubstr("the gripper action /no_gripper/command is not connected"));
}

TEST(ExecutorResources, AGripperCommandTheHardwareAbortsFailsWithItsText)
{
  ros::NodeHandle nh;
  AbortingServer<adaptive_bt::GripperCommandAction> server(nh, "aborting_gripper/command",
                                                           adaptive_bt::GripperCommandResult(),
                                                           "the hardware has a fault latched: jaw motor overheated");
  auto joint_states = std::make_shared<RosJointStateSource>();
  auto gripper = std::make_shared<RosGripperControl>(nh, "aborting_gripper/command", "jointGripper", joint_states);
  ASSERT_TRUE(gripper->connect());
  ASSERT_TRUE(spinUntil([&] { return gripper->isServerConnected(); }, 10.0));
  auto resources = std::make_shared<ResourceRegistry>();
  resources->add<GripperControl>(gripper);
  abt_test::RobotActionsExecutor close(resources, R"(<adaptive_bt.CloseGripper name="close" expect_grasp="false"/>)");
  const GoalResult r = run(close);
  EXPECT_EQ(r.state, GoalState::ABORTED);
  EXPECT_THAT(r.exit_reason, HasSubstr("node 'close' (adaptive_bt.CloseGripper)"));
  EXPECT_THAT(r.exit_reason, HasSubstr("the gripper action /aborting_gripper/command ended ABORTED: the hardware "
                                       "has a fault latched: jaw motor overheated"));
}

TEST(ExecutorResources, AMoveTheArmActionAbortsFailsWithItsErrorString)
{
  ros::NodeHandle nh;
  adaptive_bt::ExecuteJointTrajectoryResult result;
  result.error_code = adaptive_bt::ExecuteJointTrajectoryResult::OVERLOAD;
  result.error_string = "joint1 reached its hard effort limit (30.2 of 30 N·m): the arm stopped";
  AbortingServer<adaptive_bt::ExecuteJointTrajectoryAction> server(nh, "aborting_arm/execute_trajectory", result,
                                                                   "overload");
  auto joint_states = std::make_shared<RosJointStateSource>();
  const std::vector<std::string> joints = { "joint1", "joint2" };
  joint_states->update(armAtZero(joints));
  auto arm = std::make_shared<RosArmMotion>(
      nh, "aborting_arm/execute_trajectory",
      std::vector<RosArmMotion::Joint> { { "joint1", -2.0, 2.0 }, { "joint2", -2.0, 2.0 } }, joint_states);
  ASSERT_TRUE(arm->connect());
  ASSERT_TRUE(spinUntil([&] { return arm->isServerConnected(); }, 10.0));
  auto resources = std::make_shared<ResourceRegistry>();
  resources->add<ArmMotion>(arm);
  abt_test::RobotActionsExecutor reach(
      resources, R"(<adaptive_bt.MoveArmToJoints name="reach" positions="0.2;0.1" duration_s="1"/>)");
  const GoalResult r = run(reach);
  EXPECT_EQ(r.state, GoalState::ABORTED);
  EXPECT_THAT(r.exit_reason, HasSubstr("node 'reach' (adaptive_bt.MoveArmToJoints)"));
  EXPECT_THAT(r.exit_reason, HasSubstr(result.error_string));
}

TEST(ExecutorResources, AWalkTheBaseActionAbortsFailsWithItsText)
{
  ros::NodeHandle nh;
  AbortingServer<adaptive_bt::NavigateBaseAction> server(
      nh, "aborting_base/navigate", adaptive_bt::NavigateBaseResult(), "the left hind leg is faulted");
  auto base = std::make_shared<RosBaseMotion>(nh, "aborting_base/navigate");
  ASSERT_TRUE(base->connect());
  ASSERT_TRUE(spinUntil([&] { return base->isServerConnected(); }, 10.0));
  const GoalResult r = walkWith(base);
  EXPECT_EQ(r.state, GoalState::ABORTED);
  EXPECT_THAT(r.exit_reason, HasSubstr("node 'walk' (adaptive_bt.WalkBaseTo)"));
  EXPECT_THAT(r.exit_reason,
              HasSubstr("the base action /aborting_base/navigate ended ABORTED: the left hind leg is faulted"));
}

TEST(ExecutorResources, AWalkWhileTheBaseActionIsNotConnectedFailsNamingIt)
{
  ros::NodeHandle nh;
  auto base = std::make_shared<RosBaseMotion>(nh, "no_base/navigate");
  ASSERT_TRUE(base->connect());
  const GoalResult r = walkWith(base);
  EXPECT_EQ(r.state, GoalState::ABORTED);
  EXPECT_THAT(r.exit_reason, HasSubstr("node 'walk' (adaptive_bt.WalkBaseTo)"));
  EXPECT_THAT(r.exit_reason, HasSubstr("the base action /no_base/navigate is not connected"));
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "executor_resources_rostest");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
