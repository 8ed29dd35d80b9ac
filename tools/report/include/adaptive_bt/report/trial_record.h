#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt::report
{
/// A report that cannot be made: names the store, the trial or the file and what is wrong.
class ReportError : public RuntimeError
{
public:
  using RuntimeError::RuntimeError;
};

/// One joint's safe effort limit under an attempt's strategy, as the attempt recorded it.
struct RecordedLimit
{
  std::string joint;
  double limit_nm = 0.0;
};

/// One recorded attempt of a trial, as the experience store holds it.
struct RecordedAttempt
{
  int64_t id = 0;
  int index = 0;         ///< 0-based, within the trial
  std::string strategy;  ///< "" for an attempt that ended before a strategy was selected
  double parameter = 0.0;
  std::string params;  ///< the strategy instance's parameters, "key=value;..."
  std::string outcome;
  std::string ended_by;
  std::string reason;
  std::string cause;
  std::optional<bool> counted;  ///< empty: not decided (a trial cut off before its end)
  double started_at_s = 0.0;    ///< the tree's clock
  double duration_s = 0.0;
  /// The strategy's safe limits, from its standard parameters `joints` and
  /// `effort_limits_nm` (the Strategy base reads them; they are recorded in `params`).
  std::vector<RecordedLimit> limits;
  /// The samples: seconds since the attempt started, and one effort per joint of the task.
  std::vector<double> t_s;
  std::vector<std::vector<double>> effort_nm;
};

/// One trial of an adaptive task and its attempts, in attempt order.
struct TrialRecord
{
  int64_t id = 0;
  std::string run;
  std::string task;
  std::string ablation;
  std::string device_instance;
  int trial_index = 0;
  std::string started_utc;
  std::optional<bool> success;  ///< empty: the trial has no result (cut off)
  std::string result_reason;
  int counted_attempts = 0;
  double duration_s = 0.0;
  std::vector<std::string> joint_names;  ///< the order of every sample's efforts
  std::vector<RecordedAttempt> attempts;
};

/// Reads trial `trial_id` from the experience store at `db_path`, opened read-only (so it may
/// run while a writer writes). Throws ReportError when the file does not exist, is not an
/// experience store, or holds no such trial (the message lists the trials it holds).
TrialRecord readTrialRecord(const std::string& db_path, int64_t trial_id);

/// The largest |effort| of joint `joint` over the attempt's samples; NaN without samples or
/// when the task has no such joint.
double peakAbsEffort(const TrialRecord& trial, const RecordedAttempt& attempt, const std::string& joint);

/// The joint an attempt came closest to its limit on (largest peak |effort| / limit), or ""
/// when the attempt has no limits.
std::string limitingJoint(const TrialRecord& trial, const RecordedAttempt& attempt);

}  // namespace adaptive_bt::report
