#include "ros_arm_motion.h"

#include <chrono>
#include <cmath>

#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt::nodelets
{
RosArmMotion::RosArmMotion(ros::NodeHandle& nh, const std::string& action, std::vector<Joint> joints,
                           std::shared_ptr<const RosJointStateSource> joint_states, const std::string& stop_topic)
    : nh_(nh), action_(nh.resolveName(action)), joints_(std::move(joints)), joint_states_(std::move(joint_states))
{
  if (!stop_topic.empty())
    stop_pub_ = nh_.advertise<adaptive_bt::ArmStop>(stop_topic, 10);
  for (const auto& j : joints_)
    names_.push_back(j.name);
}

bool RosArmMotion::connect()
{
  // No spin thread: the callbacks come on the executor's queue.
  if (!client_ && ros::Time::isValid())
    client_ = std::make_unique<actionlib::SimpleActionClient<Action>>(nh_, action_, false);
  return client_ != nullptr;
}

std::vector<double> RosArmMotion::currentPositions() const
{
  const JointStateReading& r = joint_states_->latest();
  if (!r.received())
    throw RuntimeError("ArmMotion: no joint state has arrived yet, so the arm's positions are unknown");
  std::vector<double> q(names_.size(), 0.0);
  for (size_t i = 0; i < names_.size(); ++i)
  {
    size_t k = 0;
    while (k < r.names.size() && r.names[k] != names_[i])
      ++k;
    if (k == r.names.size() || k >= r.position_rad.size())
      throw RuntimeError("ArmMotion: the joint state has no position of " + names_[i]);
    q[i] = r.position_rad[k];
  }
  return q;
}

std::pair<double, double> RosArmMotion::jointLimits(size_t index) const
{
  const Joint& j = joints_.at(index);
  return { j.lower_rad, j.upper_rad };
}

std::string RosArmMotion::start(const std::vector<std::vector<double>>& positions,
                                const std::vector<double>& times_from_start_s)
{
  if (positions.size() != times_from_start_s.size())
    return "positions and times differ in length (" + std::to_string(positions.size()) + " and " +
           std::to_string(times_from_start_s.size()) + ")";
  if (positions.empty())
    return "the trajectory has no waypoint";
  double previous_s = 0.0;
  for (size_t p = 0; p < positions.size(); ++p)
  {
    if (positions[p].size() != joints_.size())
      return "point " + std::to_string(p) + " has " + std::to_string(positions[p].size()) + " positions for " +
             std::to_string(joints_.size()) + " joints";
    if (!(times_from_start_s[p] > previous_s) || !std::isfinite(times_from_start_s[p]))
      return "point " + std::to_string(p) + ": times from start must increase from 0 (got " +
             std::to_string(times_from_start_s[p]) + " s)";
    previous_s = times_from_start_s[p];
    for (size_t j = 0; j < joints_.size(); ++j)
    {
      const double q = positions[p][j];
      if (!std::isfinite(q))
        return "point " + std::to_string(p) + ": the target of " + joints_[j].name + " is not a number";
      if (q < joints_[j].lower_rad || q > joints_[j].upper_rad)
        return "point " + std::to_string(p) + ": " + joints_[j].name + " target " + std::to_string(q) +
               " rad is beyond its limits [" + std::to_string(joints_[j].lower_rad) + ", " +
               std::to_string(joints_[j].upper_rad) + "] rad";
    }
  }
  if (!isServerConnected())
    return "the arm action " + action_ + " is not connected (is the hardware nodelet running?)";
  adaptive_bt::ExecuteJointTrajectoryGoal goal;
  goal.joint_names = names_;
  for (size_t p = 0; p < positions.size(); ++p)
  {
    adaptive_bt::JointTrajectoryPoint point;
    point.positions = positions[p];
    point.time_from_start = ros::Duration(times_from_start_s[p]);
    goal.points.push_back(std::move(point));
  }
  status_ = MotionStatus();
  status_.state = MotionStatus::State::RUNNING;
  client_->sendGoal(
      goal, [this](const actionlib::SimpleClientGoalState& s, const auto& r) { doneCb(s, r); },
      actionlib::SimpleActionClient<Action>::SimpleActiveCallback(),
      [this](const auto& feedback) { feedbackCb(feedback); });
  return "";
}

void RosArmMotion::doneCb(const actionlib::SimpleClientGoalState& state,
                          const adaptive_bt::ExecuteJointTrajectoryResultConstPtr& result)
{
  if (status_.state != MotionStatus::State::RUNNING)
    return;  // cancelled here already: CANCELED stays
  if (state == actionlib::SimpleClientGoalState::SUCCEEDED)
  {
    status_.state = MotionStatus::State::SUCCEEDED;
    status_.progress = 1.0;
    return;
  }
  status_.state = MotionStatus::State::FAILED;
  if (result && !result->error_string.empty())
    status_.message = result->error_string;
  else
    status_.message = std::string("the arm action ended ") + state.toString() +
                      (state.getText().empty() ? "" : ": " + state.getText());
}

void RosArmMotion::feedbackCb(const adaptive_bt::ExecuteJointTrajectoryFeedbackConstPtr& feedback)
{
  if (status_.state == MotionStatus::State::RUNNING)
    status_.progress = feedback->progress;
}

void RosArmMotion::cancel()
{
  if (status_.state != MotionStatus::State::RUNNING)
    return;
  if (stop_pub_)
  {
    // Before the cancel: inside a manager both land on the hardware's one callback queue in
    // publish order, so the stop is handled first. Published as a shared pointer (no copy, no
    // serialization in the manager) and never touched again.
    adaptive_bt::ArmStopPtr stop(new adaptive_bt::ArmStop);
    stop->header.stamp = ros::Time::now();
    if (const sensor_msgs::JointState::ConstPtr& reading = joint_states_->message())
      stop->reading_stamp = reading->header.stamp;
    stop->reading_arrival_ns = joint_states_->arrivalNs();
    stop->published_ns = uint64_t(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
            .count());
    stop_pub_.publish(stop);
  }
  client_->cancelGoal();
  status_.state = MotionStatus::State::CANCELED;
}

}  // namespace adaptive_bt::nodelets
