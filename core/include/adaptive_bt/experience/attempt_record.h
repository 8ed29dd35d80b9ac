#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace adaptive_bt
{
/// How an attempt ended.
enum class AttemptOutcome
{
  TASK_COMPLETE,      ///< the task conditions succeeded
  CONDITION_FIRED,    ///< a strategy condition failed (a constraint was about to be violated)
  STRATEGY_FINISHED,  ///< the strategy completed its bounded motion before the task was done
  STRATEGY_FAILED,    ///< the strategy itself failed (e.g. a planning failure)
  HALTED,             ///< the whole task was halted from outside
  /// A strategy condition could not judge (its sensor data missing, stale or invalid): the
  /// strategy was stopped as a precaution. Not counted, and not evidence about the strategy.
  SENSOR_FAULT,
};

/// How a re-attempt after an attempt is accounted, in the paper's protocol: re-attempts to
/// change strategy or to regrasp (device pose limit) do not use up `max_attempts`.
enum class ReattemptCause
{
  COUNTED,          ///< a failure: the attempt counts
  REGRASP,          ///< the device pose limit was reached: regrasp, does not count
  STRATEGY_SWITCH,  ///< counts only if the next attempt uses the same strategy again
  NOT_COUNTED,      ///< the strategy finished its bounded motion: does not count
};

const char* toStr(AttemptOutcome outcome);
const char* toStr(ReattemptCause cause);
/// Inverse of toStr; throws RuntimeError naming the accepted values.
AttemptOutcome attemptOutcomeFromString(const std::string& text);
ReattemptCause reattemptCauseFromString(const std::string& text);

/// One sample of the joint-effort trace, indexed by time and by task state.
struct EffortSample
{
  double t_s = 0.0;  ///< seconds since the attempt started
  /// Task state as measured (raw, before any per-trial offset); not recorded when the
  /// attempt's state is unknown (AttemptRecord::state_known false).
  double state = 0.0;
  std::vector<double> effort_nm;
};

/// Where a record belongs: every record is scoped so ablations and trials can be told apart.
struct TrialScope
{
  std::string run;              ///< e.g. the experiment invocation
  std::string task;             ///< adaptive task name
  std::string ablation;         ///< "A", "B", "C" or "" outside experiments
  std::string device_instance;  ///< which physical (or simulated) device
  uint64_t seed = 0;
  int trial_index = 0;
};

/// Everything recorded about one attempt.
struct AttemptRecord
{
  int64_t trial_id = 0;
  int attempt_index = 0;  ///< 0-based, within the trial, all attempts
  std::string task;
  std::string strategy;
  double parameter = 0.0;  ///< continuous strategy parameter (speed factor), 0 if none
  std::string params;      ///< the strategy instance's parameters, "key=value;..."
  double start_state = 0.0;
  double end_state = 0.0;
  /// False when the task state was unknown during the attempt (the estimator threw or gave a
  /// non-finite value). start_state, end_state and every sample's state are then not recorded
  /// (the store holds NULL for them, flagged by state_known = 0), and the attempt adds nothing
  /// to effort bins or progress rates. True: every state must be finite.
  bool state_known = true;
  AttemptOutcome outcome = AttemptOutcome::STRATEGY_FAILED;
  std::string ended_by;  ///< the condition that ended it, or "" when none did
  std::string reason;    ///< human-readable
  ReattemptCause cause = ReattemptCause::COUNTED;
  double started_at_s = 0.0;  ///< clock time at the start
  /// Of it, the strategy's setup (approach and grasp, Strategy::noteSetupDone); not stored.
  /// duration_s counts from the end of the setup.
  double setup_duration_s = 0.0;
  double duration_s = 0.0;  ///< from the start (or the end of the setup) to the end
  std::vector<std::string> joint_names;
  std::vector<EffortSample> samples;
};

}  // namespace adaptive_bt
