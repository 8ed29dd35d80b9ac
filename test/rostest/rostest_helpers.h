#pragma once

// What the perception and planning rostests share, on top of the hardware rostests' helpers:
// running a MotionPlan on the hardware nodelet's arm action, waiting for ROS time, main().
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <functional>
#include <string>

#include "adaptive_bt/ExecuteJointTrajectoryAction.h"
#include "adaptive_bt/motion_planner.h"
#include "hardware_test_helpers.h"

namespace abt_test
{
/// Runs plans through `arm/execute_trajectory`, as ArmMotion would under ROS.
class ArmExecutor
{
public:
  explicit ArmExecutor(ros::NodeHandle& nh) : client_(nh, "arm/execute_trajectory", false) {}

  /// "" once the arm has run `plan` to its end, else why not.
  std::string run(const adaptive_bt::MotionPlan& plan, double wall_timeout_s)
  {
    if (!client_.waitForServer(ros::Duration(20.0)))
      return "no arm/execute_trajectory server";
    adaptive_bt::ExecuteJointTrajectoryGoal goal;
    goal.joint_names = { "joint1", "joint2", "joint3", "joint4", "joint5", "joint6" };
    for (size_t k = 0; k < plan.positions.size(); ++k)
    {
      adaptive_bt::JointTrajectoryPoint p;
      p.positions = plan.positions[k];
      p.time_from_start = ros::Duration(plan.times_from_start_s[k]);
      goal.points.push_back(p);
    }
    client_.sendGoal(goal);
    if (!waitFor([this] { return client_.getState().isDone(); }, wall_timeout_s))
      return "the arm did not finish within " + std::to_string(wall_timeout_s) + " s";
    const auto state = client_.getState();
    if (state != actionlib::SimpleClientGoalState::SUCCEEDED)
      return "the arm's goal ended " + state.toString() + ": " + state.getText() + " (" +
             client_.getResult()->error_string + ")";
    return "";
  }

  /// Waits until every joint of `joint_states` moves slower than `rad_s`: a goal succeeds as the
  /// arm comes within 0.01 rad of its end, still settling, and a plan made from a start it then
  /// leaves would be refused for its first segment's speed.
  static bool waitUntilStill(const LatestMessage<sensor_msgs::JointState>& joint_states, double wall_timeout_s,
                             double rad_s = 1e-3)
  {
    return waitFor(
        [&]
        {
          const auto js = joint_states.last();
          if (js.velocity.size() < 6)
            return false;
          for (size_t i = 0; i < 6; ++i)
            if (std::fabs(js.velocity[i]) > rad_s)
              return false;
          return true;
        },
        wall_timeout_s);
  }

private:
  actionlib::SimpleActionClient<adaptive_bt::ExecuteJointTrajectoryAction> client_;
};

/// Waits (at most `wall_s`) until ROS time — the simulator's, through /clock — reaches `t_s`.
inline bool waitForRosTime(double t_s, double wall_s)
{
  return waitFor([t_s] { return ros::Time::now().toSec() >= t_s; }, wall_s);
}

/// A rostest's main(): gtest and ROS initialised, two spinner threads, `setup` before the tests
/// and `teardown` after them (for what must go before ros::shutdown()).
inline int runRostests(int argc, char** argv, const char* node_name, const std::function<void(ros::NodeHandle&)>& setup,
                       const std::function<void()>& teardown = nullptr)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, node_name);
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  if (setup)
    setup(nh);
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  if (teardown)
    teardown();
  ros::shutdown();
  return result;
}

}  // namespace abt_test
