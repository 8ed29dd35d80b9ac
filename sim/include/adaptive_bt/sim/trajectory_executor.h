#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "adaptive_bt/sim/arm_model.h"

namespace adaptive_bt::sim
{
/// One waypoint of a joint trajectory.
struct TrajectoryPoint
{
  Eigen::VectorXd q;
  double time_from_start_s = 0.0;
};

/// Runs joint trajectories: start, progress feedback, cancel. ROS-free: used directly in
/// lockstep and inside the hardware nodelet, so strategies see the same behaviour in both.
///
/// start() rejects (with the reason) a trajectory that is empty, has NaN, the wrong number of
/// joints, a target outside the joint limits, times that do not increase, or a segment faster
/// than a joint's velocity limit. Between waypoints the setpoint is interpolated linearly; the
/// joint servo of the simulator follows it.
class TrajectoryExecutor
{
public:
  enum class State
  {
    IDLE,
    RUNNING,
    SUCCEEDED,
    ABORTED,   ///< the arm stopped it (overload, stale commands)
    CANCELED,  ///< cancel()
  };

  explicit TrajectoryExecutor(const ArmModel& model) : model_(&model) {}

  /// Starts `points` at time `now_s` from the arm's current `q_now` (the first segment runs
  /// from q_now). Returns "" when accepted, else why not (the previous goal keeps running).
  std::string start(const std::vector<TrajectoryPoint>& points, const Eigen::VectorXd& q_now, double now_s);
  void cancel();
  void abort(const std::string& reason);

  /// The setpoint at `now_s` (position and velocity); completes the goal at its end.
  void setpoint(double now_s, Eigen::VectorXd& q_des, Eigen::VectorXd& qd_des);

  State state() const { return state_; }
  bool isActive() const { return state_ == State::RUNNING; }
  /// Fraction of the goal's duration elapsed, 0–1.
  double progress(double now_s) const;
  const std::string& abortReason() const { return abort_reason_; }
  /// The largest |effort| seen while the goal ran (the simulator reports it), per joint.
  Eigen::VectorXd peak_effort_nm;

private:
  const ArmModel* model_;
  State state_ = State::IDLE;
  std::vector<TrajectoryPoint> points_;
  double start_s_ = 0.0;
  std::string abort_reason_;
  Eigen::VectorXd hold_;
};

const char* toStr(TrajectoryExecutor::State state);

}  // namespace adaptive_bt::sim
