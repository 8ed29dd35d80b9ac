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

/// When a goal counts as reached. The defaults are the z1_ros trajectory controller's goal
/// tolerance and stop_trajectory_duration (SIM_PARAMS.md §1.6).
struct ArrivalCriteria
{
  /// Every joint must be within this of the final point.
  double tolerance_rad = 0.01;
  /// How long after the final point's time the arm may take to get there; then the goal aborts.
  double settle_timeout_s = 0.5;
};

/// Runs joint trajectories: start, progress feedback, cancel. ROS-free: used directly in
/// lockstep and inside the hardware nodelet, so strategies see the same behaviour in both.
///
/// start() rejects (with the reason) a trajectory that is empty, has NaN, the wrong number of
/// joints, a target outside the joint limits, times that do not increase, or a segment faster
/// than a joint's velocity limit. Between waypoints the setpoint is interpolated linearly; the
/// joint servo of the simulator follows it, and after the final point's time the setpoint
/// holds the final point.
///
/// The goal succeeds when the arm has arrived: observe() is given the arm's measured joint
/// positions each control period, and once the final point's time has passed and every joint
/// is within ArrivalCriteria::tolerance_rad of the final point the goal is SUCCEEDED. If it has
/// not arrived settle_timeout_s after that time it is ABORTED, the reason naming each joint
/// still out of tolerance and its error. Whoever stops the arm first ends the goal first: an
/// overload (abort()) or a strategy's condition (cancel()) during the settling time still wins.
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

  /// Throws std::invalid_argument when `arrival` is not usable (see setArrivalCriteria()).
  explicit TrajectoryExecutor(const ArmModel& model, const ArrivalCriteria& arrival = {});

  /// Replaces the arrival criteria, also for the running goal. Throws std::invalid_argument
  /// unless the tolerance is positive and the settle timeout finite and not negative.
  void setArrivalCriteria(const ArrivalCriteria& arrival);
  const ArrivalCriteria& arrivalCriteria() const { return arrival_; }

  /// Starts `points` at time `now_s` from the arm's current `q_now` (the first segment runs
  /// from q_now). Returns "" when accepted, else why not (the previous goal keeps running).
  std::string start(const std::vector<TrajectoryPoint>& points, const Eigen::VectorXd& q_now, double now_s);
  /// Why a goal aborted.
  enum class AbortCause
  {
    NONE,
    OVERLOAD,     ///< a joint's hard effort limit (abort() by the simulator)
    NOT_ARRIVED,  ///< the arm was not within the tolerance by the settle timeout
  };
  void cancel();
  void abort(const std::string& reason, AbortCause cause = AbortCause::OVERLOAD);

  /// The setpoint at `now_s` (position and velocity); the final point once its time has passed.
  void setpoint(double now_s, Eigen::VectorXd& q_des, Eigen::VectorXd& qd_des);
  /// The arm's joint positions measured at `now_s` (the simulator gives its true positions,
  /// not the noisy reading): completes the goal when the arm has arrived, aborts it when it
  /// has not arrived within the settle timeout. Does nothing unless a goal is running.
  void observe(double now_s, const Eigen::VectorXd& q_rad);

  State state() const { return state_; }
  bool isActive() const { return state_ == State::RUNNING; }
  /// Fraction of the goal's duration elapsed. It reads 1 only for a SUCCEEDED goal: while the
  /// arm settles after the final point's time, and for an aborted or cancelled goal, it stays
  /// below 1 (at most the largest double below 1), so 1 always means "arrived".
  double progress(double now_s) const;
  const std::string& abortReason() const { return abort_reason_; }
  AbortCause abortCause() const { return abort_cause_; }
  /// The largest |effort| seen while the goal ran (the simulator reports it), per joint.
  Eigen::VectorXd peak_effort_nm;

private:
  const ArmModel* model_;
  ArrivalCriteria arrival_;
  State state_ = State::IDLE;
  std::vector<TrajectoryPoint> points_;
  double start_s_ = 0.0;
  std::string abort_reason_;
  AbortCause abort_cause_ = AbortCause::NONE;
};

const char* toStr(TrajectoryExecutor::State state);

}  // namespace adaptive_bt::sim
