#pragma once

// What the executor's rostests share: a RunTask client that records its feedback, the arm's
// joint state, and waiting on wall time (the simulation runs faster than real time).
#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include "adaptive_bt/ExecuteJointTrajectoryActionResult.h"
#include "adaptive_bt/RunTaskAction.h"
#include "hardware_test_helpers.h"

namespace abt_test
{
using RunTaskClient = actionlib::SimpleActionClient<adaptive_bt::RunTaskAction>;

/// A RunTask goal in flight: its feedback as it arrives, then its state and result.
class RunTaskGoal
{
public:
  explicit RunTaskGoal(RunTaskClient& client) : client_(client) {}

  void send(const std::string& tree, const std::vector<std::string>& params)
  {
    adaptive_bt::RunTaskGoal goal;
    goal.tree = tree;
    goal.params = params;
    client_.sendGoal(goal, RunTaskClient::SimpleDoneCallback(), RunTaskClient::SimpleActiveCallback(),
                     [this](const adaptive_bt::RunTaskFeedbackConstPtr& f)
                     {
                       std::lock_guard<std::mutex> lock(mutex_);
                       feedback_.push_back(*f);
                     });
  }
  /// Waits (wall time) until the goal is done; false on timeout.
  bool waitDone(double wall_s)
  {
    return waitFor([this] { return client_.getState().isDone(); }, wall_s);
  }
  actionlib::SimpleClientGoalState state() const { return client_.getState(); }
  adaptive_bt::RunTaskResultConstPtr result() const { return client_.getResult(); }
  std::vector<adaptive_bt::RunTaskFeedback> feedback() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return feedback_;
  }
  /// True once some feedback names `strategy` as the running attempt's.
  bool sawStrategy(const std::string& strategy) const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& f : feedback_)
      for (const auto& t : f.tasks)
        if (t.strategy == strategy)
          return true;
    return false;
  }

private:
  RunTaskClient& client_;
  mutable std::mutex mutex_;
  std::vector<adaptive_bt::RunTaskFeedback> feedback_;
};

/// A private parameter of the test node ("" when unset).
inline std::string privateParam(const std::string& name)
{
  std::string value;
  ros::NodeHandle("~").getParam(name, value);
  return value;
}

/// The hardware's joint states and arm results, and a RunTask client of the executor.
struct ExecutorWatch
{
  ros::NodeHandle nh;
  LatestMessage<sensor_msgs::JointState> joints { nh, "/joint_states" };
  LatestMessage<adaptive_bt::ExecuteJointTrajectoryActionResult> arm_results { nh, "/arm/execute_trajectory/result" };
  RunTaskClient client { "/executor/run_task", true };

  /// Waits for the RunTask server and a joint state; "" when both came, else what did not.
  std::string waitReady(double wall_s)
  {
    if (!waitFor([&] { return client.isServerConnected(); }, wall_s))
      return "no RunTask server on /executor/run_task";
    if (!waitFor([&] { return joints.count() > 0; }, 10.0))
      return "no joint states";
    return "";
  }
};

/// "a;b;c;d;e;f" of the first six positions of a joint state.
inline std::string armPositions(const sensor_msgs::JointState& js, double joint1_offset_rad = 0.0)
{
  std::string out;
  for (size_t i = 0; i < 6 && i < js.position.size(); ++i)
    out += (i ? ";" : "") + std::to_string(js.position[i] + (i == 0 ? joint1_offset_rad : 0.0));
  return out;
}

/// The largest |velocity| of the arm's six joints.
inline double armSpeed(const sensor_msgs::JointState& js)
{
  double v = 0.0;
  for (size_t i = 0; i < 6 && i < js.velocity.size(); ++i)
    v = std::max(v, std::fabs(js.velocity[i]));
  return v;
}

}  // namespace abt_test
