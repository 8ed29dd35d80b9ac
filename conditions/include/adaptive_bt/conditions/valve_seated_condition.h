#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/joint_index_map.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::conditions
{
/// Task condition: the valve is tight, from the effort signature of its seat while a strategy
/// turns it steadily with the arm (the needle valve's high-torque side grasp, docs/tasks.md). Held
/// rigidly, the valve's torque spreads over several joints, so no one joint's level marks the
/// seat; its stop does: the joint efforts, taken together, rise steeply when the turn meets the
/// seated valve while the arm keeps moving.
///
/// Satisfied when, on `samples` consecutive new readings, the change of the joint efforts (the
/// Euclidean norm over `joints` of the mean of the last `average_readings` readings against the
/// same mean `window_s` earlier) exceeds `rise_rate_nm_s` × `window_s`, while the valve turns and
/// the arm moves steadily: the measured valve rotation (DeviceStateSource, which moves only while
/// the valve is held) advanced by at least `min_turn_rate_rad_s` over both the last `steady_s` and
/// the last `window_s`, and the norm of the joint velocities stayed at least half its mean over
/// the last `steady_s` and at least `min_speed_rad_s`. The gates keep out the efforts of moving
/// the arm to the valve, and the effort steps of starting and stopping a turn (the joints'
/// friction and damping). A step in the efforts (where the turn's
/// waypoints meet, the speeds change a little, and with them the joints' damping) shows as a rise
/// for `window_s` only; the seat's stop is a rise that lasts, so `samples` spans longer than the
/// window. Latency: half the average (5 readings: 4 ms at 500 Hz) plus `samples` readings (80 ms).
///
/// Needs JointStateSource and DeviceStateSource.
/// \code
///   joints: joint1;joint2;joint3;joint4;joint5;joint6
///   rise_rate_nm_s: 10      measured on the needle valve's side-grasp turn at 0.12 rad/s: up to
///                           1.4 N·m/s before the stop (gravity as the arm turns, the seat's
///                           curve), 10.3 N·m/s for one window at a waypoint's step, 13-15 N·m/s
///                           sustained at the stop
///   window_s: 0.05
///   average_readings: 5
///   samples: 40            readings (80 ms at 500 Hz), longer than window_s
///   steady_s: 0.3
///   min_speed_rad_s: 0.02
///   min_turn_rate_rad_s: 0.05
///   strategies: ""          ';'-separated; empty: any
/// \endcode
class ValveSeatedCondition : public Condition
{
public:
  ConditionKind kind() const override { return ConditionKind::TASK; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  ConditionResult onCheck(const ConditionContext& context) override;
  void onResetForAttempt() override;

private:
  struct Reading
  {
    double stamp_s;
    std::vector<double> effort_nm;
    double speed_rad_s;   ///< norm of the joint velocities
    double rotation_rad;  ///< the valve's measured rotation then
  };
  /// Mean efforts of the `average_readings_` readings ending at index `last` of history_.
  std::vector<double> meanEffortsEndingAt(size_t last) const;

  std::shared_ptr<JointStateSource> joints_;
  std::shared_ptr<DeviceStateSource> device_;
  std::vector<std::string> joint_names_;
  double rise_rate_nm_s_ = 10.0;
  double window_s_ = 0.05;
  int average_readings_ = 5;
  int samples_ = 40;
  double steady_s_ = 0.3;
  double min_speed_rad_s_ = 0.02;
  double min_turn_rate_rad_s_ = 0.05;
  std::vector<std::string> strategies_;
  std::deque<Reading> history_;
  double last_stamp_s_ = -1.0;
  int count_ = 0;
  double last_rise_nm_s_ = 0.0;
  JointIndexMap index_;
};

}  // namespace adaptive_bt::conditions
