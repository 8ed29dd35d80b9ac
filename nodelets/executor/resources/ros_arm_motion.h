#pragma once

#include <actionlib/client/simple_action_client.h>
#include <ros/node_handle.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "adaptive_bt/ArmStop.h"
#include "adaptive_bt/ExecuteJointTrajectoryAction.h"
#include "adaptive_bt/robot_resources.h"
#include "ros_joint_state_source.h"

namespace adaptive_bt::nodelets
{
/// ArmMotion as an actionlib client of the hardware nodelet's `arm/execute_trajectory`, in the
/// same states and messages as the lockstep SimArmMotion:
/// - start() checks what the arm would refuse at once (a waypoint of the wrong length, NaN, a
///   target beyond a joint's limits, times not increasing) and returns why; otherwise it sends
///   the goal and the state is RUNNING at once. What only the hardware can judge (a segment
///   faster than the velocity limits, a latched fault) comes back as FAILED with the reason.
/// - FAILED carries the action's error_string (an overload, a lost heartbeat, not arrived, a
///   hardware fault); SUCCEEDED when the arm arrived; progress from the action's feedback.
/// - cancel() cancels the goal and is CANCELED at once, as the simulator's executor is; the
///   hardware stops the arm when the cancel arrives (within the manager, microseconds). With a
///   stop topic, cancel() first publishes the direct stop (adaptive_bt/ArmStop, a shared
///   pointer) there: in one manager it reaches the hardware's callback queue ahead of the
///   cancel, without actionlib's serialized GoalID and its goal bookkeeping (docs/executor.md,
///   "The stop path"). The cancel still follows, so the goal ends even if the stop is lost.
/// currentPositions() reads the latest joint state (throws before the first one).
/// The action client is created by connect(), not by the constructor: actionlib's client waits
/// in its constructor for a valid ROS time, and under /use_sim_time that would block a nodelet
/// manager's loading thread before the hardware nodelet that publishes /clock is loaded.
/// Threading: tick thread; the client's callbacks are served by the same callback queue.
class RosArmMotion : public ArmMotion
{
public:
  struct Joint
  {
    std::string name;
    double lower_rad;
    double upper_rad;
  };
  /// `stop_topic` "" sends no direct stop: the cancel alone stops the arm.
  RosArmMotion(ros::NodeHandle& nh, const std::string& action, std::vector<Joint> joints,
               std::shared_ptr<const RosJointStateSource> joint_states, const std::string& stop_topic = "");

  const std::vector<std::string>& jointNames() const override { return names_; }
  std::vector<double> currentPositions() const override;
  std::pair<double, double> jointLimits(size_t index) const override;
  std::string start(const std::vector<std::vector<double>>& positions,
                    const std::vector<double>& times_from_start_s) override;
  MotionStatus status() const override { return status_; }
  void cancel() override;

  /// Creates the action client once ROS time is valid; true when it exists.
  bool connect();
  bool isServerConnected() const { return client_ && client_->isServerConnected(); }
  /// The action's resolved name, for messages.
  const std::string& actionName() const { return action_; }

private:
  using Action = adaptive_bt::ExecuteJointTrajectoryAction;
  void doneCb(const actionlib::SimpleClientGoalState& state,
              const adaptive_bt::ExecuteJointTrajectoryResultConstPtr& result);
  void feedbackCb(const adaptive_bt::ExecuteJointTrajectoryFeedbackConstPtr& feedback);

  ros::NodeHandle nh_;
  std::unique_ptr<actionlib::SimpleActionClient<Action>> client_;
  ros::Publisher stop_pub_;
  std::string action_;
  std::vector<std::string> names_;
  std::vector<Joint> joints_;
  std::shared_ptr<const RosJointStateSource> joint_states_;
  MotionStatus status_;
};

}  // namespace adaptive_bt::nodelets
