#include "adaptive_bt/runtime/attempt_ledger.h"

#include <algorithm>

#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt
{
void AttemptLedger::beginTrial(int max_attempts, int max_total_attempts)
{
  if (max_attempts < 1 || max_total_attempts < max_attempts)
    throw LogicError("AttemptLedger: need 1 <= max_attempts <= max_total_attempts, got " +
                     std::to_string(max_attempts) + " and " + std::to_string(max_total_attempts));
  max_attempts_ = max_attempts;
  max_total_attempts_ = max_total_attempts;
  counted_ = 0;
  counted_state_.clear();
  strategies_.clear();
  pending_switch_ = -1;
}

std::vector<AttemptLedger::Decision> AttemptLedger::decide(int index, bool counted)
{
  counted_state_[size_t(index)] = counted;
  if (counted)
    ++counted_;
  return { { index, counted } };
}

std::vector<AttemptLedger::Decision> AttemptLedger::endAttempt(const std::string& strategy, ReattemptCause cause)
{
  const int index = totalAttempts();
  counted_state_.emplace_back();
  strategies_.push_back(strategy);
  switch (cause)
  {
    case ReattemptCause::COUNTED:
      return decide(index, true);
    case ReattemptCause::REGRASP:
    case ReattemptCause::NOT_COUNTED:
      return decide(index, false);
    case ReattemptCause::STRATEGY_SWITCH:
      // Two switch attempts in a row without a selection in between (the next attempt's
      // setup failed): the earlier one did not switch, so it counts.
      std::vector<Decision> out = trialEnded();
      pending_switch_ = index;
      return out;
  }
  return {};
}

std::vector<AttemptLedger::Decision> AttemptLedger::strategySelected(const std::string& strategy)
{
  if (pending_switch_ < 0)
    return {};
  const int index = pending_switch_;
  pending_switch_ = -1;
  return decide(index, strategies_[size_t(index)] == strategy);
}

std::vector<AttemptLedger::Decision> AttemptLedger::trialEnded()
{
  if (pending_switch_ < 0)
    return {};
  const int index = pending_switch_;
  pending_switch_ = -1;
  return decide(index, true);
}

std::optional<bool> AttemptLedger::counted(int index) const
{
  if (index < 0 || size_t(index) >= counted_state_.size())
    return std::nullopt;
  return counted_state_[size_t(index)];
}

std::string AttemptLedger::exhaustedReason() const
{
  return "attempts exhausted: " + std::to_string(counted_) + " counted attempts of " + std::to_string(max_attempts_) +
         " allowed";
}

std::string AttemptLedger::tooManyReason() const
{
  return "too many re-attempts: " + std::to_string(totalAttempts()) +
         " attempts in all (max_total_attempts=" + std::to_string(max_total_attempts_) + ")";
}

}  // namespace adaptive_bt
