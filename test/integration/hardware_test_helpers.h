#pragma once

// What the hardware nodelet's rostests share: waiting on wall time, the latest message of a
// topic, arm goals built from the current joint state, and scripting ScriptedHardware.
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "adaptive_bt/ExecuteJointTrajectoryAction.h"

namespace abt_test
{
/// Polls `pred` every 10 ms of wall time until it holds or `wall_s` have passed.
inline bool waitFor(const std::function<bool()>& pred, double wall_s)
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

/// The latest message on a topic and how many arrived (callbacks on any spinner thread).
template <class Msg>
class LatestMessage
{
public:
  LatestMessage(ros::NodeHandle& nh, const std::string& topic)
      : sub_(nh.subscribe(topic, 100, &LatestMessage::callback, this))
  {
  }
  Msg last() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_;
  }
  int count() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }
  /// Every message received so far (for latched topics that change rarely).
  std::vector<Msg> history() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return history_;
  }

private:
  void callback(const typename Msg::ConstPtr& m)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = *m;
    ++count_;
    if (history_.size() < kMaxHistory)
      history_.push_back(*m);
  }
  static constexpr size_t kMaxHistory = 1000;
  mutable std::mutex mutex_;
  Msg last_;
  int count_ = 0;
  std::vector<Msg> history_;
  ros::Subscriber sub_;
};

/// A goal that moves joint1 by `delta_rad` from the current joint state in `seconds`.
inline adaptive_bt::ExecuteJointTrajectoryGoal moveJoint1(const sensor_msgs::JointState& current, double delta_rad,
                                                          double seconds)
{
  adaptive_bt::ExecuteJointTrajectoryGoal goal;
  goal.joint_names = { "joint1", "joint2", "joint3", "joint4", "joint5", "joint6" };
  adaptive_bt::JointTrajectoryPoint p;
  p.positions.assign(current.position.begin(), current.position.begin() + 6);
  p.positions[0] += delta_rad;
  p.time_from_start = ros::Duration(seconds);
  goal.points.push_back(p);
  return goal;
}

/// Scripts ScriptedHardware (test/test_plugins): which calls throw from now on, and whether
/// goal callbacks are starved so the control thread runs between hand-over and acceptance.
inline bool scriptHardware(const std::vector<std::string>& failing_calls, bool starve_goal_callbacks = false)
{
  ros::NodeHandle nh("scripted_hardware");
  nh.setParam("failing_calls", failing_calls);
  nh.setParam("starve_goal_callbacks", starve_goal_callbacks);
  if (!ros::service::waitForService("scripted_hardware/apply", ros::Duration(20.0)))
    return false;
  std_srvs::Trigger trigger;
  return ros::service::call("scripted_hardware/apply", trigger) && trigger.response.success;
}

}  // namespace abt_test
