#pragma once

#include <string>

#include "adaptive_bt/strategy_selector.h"

namespace adaptive_bt::selectors
{
/// The earlier attempt of this trial that rules `strategy` out: the first one of it ended by a
/// condition whose re-attempt cause is strategy_switch (an effort limit fired). Null when
/// none did. The rule of the fixed-order baseline, and of the cost-minimizing selector while
/// the task state is unknown.
inline const AttemptSummary* ruledOutInTrialBy(const SelectionRequest& request, const std::string& strategy)
{
  for (const auto& prev : request.trial_attempts)
    if (prev.strategy == strategy && prev.outcome == AttemptOutcome::CONDITION_FIRED &&
        prev.cause == ReattemptCause::STRATEGY_SWITCH)
      return &prev;
  return nullptr;
}

}  // namespace adaptive_bt::selectors
