#pragma once

#include <optional>
#include <string>
#include <vector>

#include "adaptive_bt/experience/attempt_record.h"

namespace adaptive_bt
{
/// The attempt accounting of the paper's protocol, for one trial of one task, without a tree
/// or a store (stage 5 of the runtime). An attempt counts against max_attempts according to
/// its re-attempt cause:
/// - COUNTED: when it ends;
/// - REGRASP, NOT_COUNTED: never;
/// - STRATEGY_SWITCH: only if the next selected strategy is the same one again, or the trial
///   ends before another strategy is selected (the switch did not happen).
/// Decisions come back as a list, for the caller to record (the store writes them with the
/// next commit).
class AttemptLedger
{
public:
  struct Decision
  {
    int attempt_index = 0;
    bool counted = false;
  };

  /// A new trial: no attempts yet. `max_attempts` >= 1 counted attempts are allowed and
  /// `max_total_attempts` >= max_attempts in all.
  void beginTrial(int max_attempts, int max_total_attempts);

  /// Records the end of the next attempt (its index is the number of attempts before it) with
  /// the strategy it used ("" when none was selected) and its cause. Returns the decisions
  /// made now: this attempt's, unless its cause is STRATEGY_SWITCH.
  std::vector<Decision> endAttempt(const std::string& strategy, ReattemptCause cause);
  /// A strategy was selected for the next attempt: decides a pending STRATEGY_SWITCH attempt
  /// (it counts when `strategy` is the one it used).
  std::vector<Decision> strategySelected(const std::string& strategy);
  /// The trial ends: a pending STRATEGY_SWITCH attempt counts.
  std::vector<Decision> trialEnded();

  int countedAttempts() const { return counted_; }
  int totalAttempts() const { return int(counted_state_.size()); }
  int maxAttempts() const { return max_attempts_; }
  int maxTotalAttempts() const { return max_total_attempts_; }
  bool attemptsExhausted() const { return counted_ >= max_attempts_; }
  bool tooManyAttempts() const { return totalAttempts() >= max_total_attempts_; }
  /// Whether attempt `index` counted; empty while undecided.
  std::optional<bool> counted(int index) const;
  /// "attempts exhausted: 5 counted attempts of 5 allowed".
  std::string exhaustedReason() const;
  std::string tooManyReason() const;

private:
  std::vector<Decision> decide(int index, bool counted);

  int max_attempts_ = 1;
  int max_total_attempts_ = 20;
  int counted_ = 0;
  std::vector<std::optional<bool>> counted_state_;
  std::vector<std::string> strategies_;
  int pending_switch_ = -1;
};

}  // namespace adaptive_bt
