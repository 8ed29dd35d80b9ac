#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "adaptive_bt/core/exceptions.h"
#include "adaptive_bt/experience/attempt_record.h"

namespace adaptive_bt
{
/// A store that cannot be opened or written: names the file and what is wrong.
class ExperienceStoreError : public RuntimeError
{
public:
  using RuntimeError::RuntimeError;
};

/// Which past data a selector may see. Ablations A and B: only the current trial; ablation C
/// (and normal operation): everything recorded up to and including the current trial.
/// Every attempt is always recorded, whatever the view.
struct ExperienceView
{
  int64_t trial_id = 0;
  bool include_earlier_trials = true;
};

/// The largest |effort| per joint seen in a task-state bin, over the visible attempts of one
/// strategy. States are corrected by the per-trial offsets (see recordStateOffset()).
struct EffortBin
{
  double state_lo = 0.0;
  double state_hi = 0.0;
  std::vector<double> max_abs_effort_nm;
  uint64_t samples = 0;
};

/// Progress and durations of the visible attempts of one strategy, for time estimates. Each
/// attempt is in exactly one of the four groups.
struct StrategyProgress
{
  /// Attempts that made progress as designed (task complete, strategy finished, regrasp).
  int productive_attempts = 0;
  double productive_duration_s = 0.0;
  double productive_progress = 0.0;  ///< sum of |end_state − start_state|
  /// Attempts ended by a condition whose cause is STRATEGY_SWITCH (the cost of a switch).
  int switch_attempts = 0;
  double switch_duration_s = 0.0;
  /// Everything else (failures).
  int failed_attempts = 0;
  /// Attempts whose task state was unknown (AttemptRecord::state_known false), whatever their
  /// outcome: their progress is unknown, so they are in none of the groups above and add
  /// nothing to the rates a selector derives from them.
  int unknown_state_attempts = 0;
};

/// Summary figures of a store, each the number of rows that exist.
struct ExperienceCounts
{
  uint64_t trials = 0;
  uint64_t attempts = 0;
  uint64_t samples = 0;
};

/// Whether an earlier attempt counted against max_attempts (a strategy-switch attempt is
/// decided when the next strategy is chosen or the trial ends).
struct AccountingDecision
{
  int64_t attempt_id = 0;
  bool counted = false;
};

/// How a trial ended.
struct TrialResult
{
  bool success = false;
  std::string reason;
  int counted_attempts = 0;
  double duration_s = 0.0;
};

/// Everything written when an attempt ends (and, when it is the trial's last, the trial's
/// end), in ONE transaction: all of it is stored or none of it.
struct AttemptCommit
{
  /// The trial everything belongs to. 0 only for a commit that holds nothing but
  /// earlier_decisions (ExperienceStore::recordAccounting).
  int64_t trial_id = 0;
  const AttemptRecord* attempt = nullptr;  ///< null: the trial ends with no attempt in flight
  std::optional<bool> attempt_counted;     ///< the attempt's own accounting, when decided now
  std::vector<AccountingDecision> earlier_decisions;
  std::optional<double> state_offset;  ///< the trial's offset (finite)
  std::optional<TrialResult> trial_result;
};

/// Persistent record of every attempt, and the queries a selector needs.
///
/// Threading: one instance belongs to one thread at a time (the thread that ticks the tree).
/// Several processes may open the same store, read it while others write, and write it at the
/// same time (the writes are serialised; none is lost).
class ExperienceStore
{
public:
  virtual ~ExperienceStore() = default;

  /// Declares a task's task-state bin width and joint names (the order of every effort
  /// vector recorded for it). Idempotent; throws when they differ from what the store holds.
  virtual void declareTask(const std::string& task, double state_bin_width,
                           const std::vector<std::string>& joint_names) = 0;
  virtual std::vector<std::string> jointNames(const std::string& task) const = 0;

  /// Starts a trial and returns its id (ids increase: a later trial has a larger id).
  virtual int64_t beginTrial(const TrialScope& scope) = 0;

  /// Validates everything first (throws ExperienceStoreError naming what is wrong, writing
  /// nothing), then writes it in one transaction; returns the attempt's id (0 without one).
  ///
  /// - The attempt row, its samples and its binned summary, its own accounting, the earlier
  ///   decisions, the trial's state offset and its result are all stored, or none of them.
  /// - The attempt must be of `trial_id`, of a declared task, with one effort per joint in
  ///   every sample; with state_known, every state must be finite.
  /// - An attempt is decided once, a trial has one offset and one result, and a trial that
  ///   has a result takes no further attempts.
  /// - Several processes may commit to one store at a time: the writes are serialised (a
  ///   busy writer waits, then retries, a bounded number of times). Blocking: it writes to
  ///   disk, and waits while another process writes (milliseconds, unless that process holds
  ///   the store; SqliteExperienceStore::Options bounds the wait).
  virtual int64_t commit(const AttemptCommit& commit) = 0;

  // Conveniences, each one commit(), for tests and tools.

  /// Records one attempt, its samples and its binned summary; returns its id.
  int64_t recordAttempt(const AttemptRecord& attempt);
  /// Records whether an attempt counted against max_attempts (decided after it ended when its
  /// cause was STRATEGY_SWITCH).
  void recordAccounting(int64_t attempt_id, bool counted);
  /// Records the per-trial offset: states of that trial read as (measured − offset). Used
  /// when a tightened valve shows where "tight" was; raw rows are never rewritten.
  void recordStateOffset(int64_t trial_id, double offset);
  void endTrial(int64_t trial_id, bool success, const std::string& reason, int counted_attempts, double duration_s);

  /// Effort bins of `strategy` overlapping [state_lo, state_hi], ordered by state.
  virtual std::vector<EffortBin> effortProfile(const ExperienceView& view, const std::string& task,
                                               const std::string& strategy, double state_lo, double state_hi) const = 0;
  virtual StrategyProgress progress(const ExperienceView& view, const std::string& task,
                                    const std::string& strategy) const = 0;
  /// Counted from the rows stored (samples: rows of raw samples).
  virtual ExperienceCounts counts() const = 0;
};

inline int64_t ExperienceStore::recordAttempt(const AttemptRecord& attempt)
{
  AttemptCommit c;
  c.trial_id = attempt.trial_id;
  c.attempt = &attempt;
  return commit(c);
}

inline void ExperienceStore::recordAccounting(int64_t attempt_id, bool counted)
{
  AttemptCommit c;
  c.earlier_decisions.push_back({ attempt_id, counted });
  commit(c);
}

inline void ExperienceStore::recordStateOffset(int64_t trial_id, double offset)
{
  AttemptCommit c;
  c.trial_id = trial_id;
  c.state_offset = offset;
  commit(c);
}

inline void ExperienceStore::endTrial(int64_t trial_id, bool success, const std::string& reason, int counted_attempts,
                                      double duration_s)
{
  AttemptCommit c;
  c.trial_id = trial_id;
  c.trial_result = TrialResult { success, reason, counted_attempts, duration_s };
  commit(c);
}

}  // namespace adaptive_bt
