#pragma once

#include <optional>

#include "adaptive_bt/experience/task_state.h"
#include "adaptive_bt/plugin_base.h"

namespace adaptive_bt
{
/// Estimates the task state `s` (see TaskState) from the robot's measurements.
class TaskStateEstimator : public PluginBase
{
public:
  /// A new trial of the task begins. `known_initial_state`: an accurate initial state when
  /// the operator knows it (e.g. the rotation still needed until tight), else empty.
  /// Threading: tick thread, before the trial's first attempt; must not block.
  void beginTrial(const std::optional<double>& known_initial_state) { onBeginTrial(known_initial_state); }
  /// The current estimate. Threading: tick thread, called on every tick while a strategy runs;
  /// must not block and should take microseconds. When it throws, or returns a non-finite
  /// value or goal, the runtime emits a PLUGIN_ERROR event and treats the state as unknown for
  /// the attempt (TaskState::available false for the selector; the attempt recorded with
  /// state_known false): nothing is invented.
  TaskState estimate() const { return onEstimate(); }
  /// The task was completed. Returns the per-trial offset to record, if the estimator's
  /// states of this trial are to be read as (raw − offset) from now on (a tightened valve
  /// shows where "tight" was, so the last state of the trial reads 0); empty otherwise.
  std::optional<double> taskCompleted() { return onTaskCompleted(); }

protected:
  virtual void onBeginTrial(const std::optional<double>& known_initial_state) = 0;
  virtual TaskState onEstimate() const = 0;
  virtual std::optional<double> onTaskCompleted() { return std::nullopt; }

private:
  std::string kindName() const final { return "estimator"; }
};

}  // namespace adaptive_bt
