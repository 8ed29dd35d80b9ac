#pragma once

#include <cmath>
#include <vector>

namespace adaptive_bt
{
/// The task state `s` of the paper's appendix, as a TaskStateEstimator reports it.
///
/// - valve: rotation away from tight, in rad (tightening: `goal` 0, a large default `value`
///   while unknown; loosening: `value` 0 when tight, `goal` the requested angle);
/// - button: 0 (off) or 1 (on);
/// - object: a load index, and `effort_change_nm` = T_obj − T_pre per joint (efforts right
///   after minus right before lifting), from which the speed factor is computed.
struct TaskState
{
  double value = 0.0;
  /// The value the task is complete at.
  double goal = 0.0;
  /// False when `value` is a default rather than a measurement or a known initial state.
  bool known = true;
  /// False when the estimator failed this time (threw or gave a non-finite value): value and
  /// goal are then NaN and must not be used.
  bool available = true;
  std::vector<double> effort_change_nm;

  double remaining() const { return std::fabs(goal - value); }
  /// +1 when progress increases the state, −1 when it decreases it.
  double direction() const { return goal >= value ? 1.0 : -1.0; }
};

}  // namespace adaptive_bt
