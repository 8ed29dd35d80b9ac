#pragma once

#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/joint_index_map.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::conditions
{
/// Strategy condition: every joint's |effort| stays within the *active strategy's* safe
/// limit (Strategy::effortLimits()), so one instance serves every strategy of a task.
///
/// Needs JointStateSource. Fires (FAILURE) when a limit is exceeded in `debounce_samples`
/// consecutive readings (new readings: checking one reading twice counts it once), when a
/// limited joint is missing from the reading, when its effort is not a number, or when the
/// reading is older than `stale_after_s` (no data is not safe). Those last three (and no
/// reading at all) are sensor faults (ConditionResult::sensor_fault): the strategy is halted
/// all the same, but the attempt is not counted or learned from, and the next one waits until
/// the readings are usable again.
/// Re-attempt cause by default: strategy_switch (the selector may pick a stronger strategy;
/// if it picks the same one again, the attempt counts).
/// \code
///   stale_after_s: 0.1
///   debounce_samples: 1
/// \endcode
class EffortLimitCondition : public Condition
{
public:
  ConditionKind kind() const override { return ConditionKind::STRATEGY; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  ConditionResult onCheck(const ConditionContext& context) override;
  void onResetForAttempt() override
  {
    over_count_ = 0;
    last_counted_stamp_s_ = -1.0;
  }
  ReattemptCause defaultReattemptCause() const override { return ReattemptCause::STRATEGY_SWITCH; }

private:
  std::shared_ptr<JointStateSource> joints_;
  double stale_after_s_ = 0.1;
  int debounce_samples_ = 1;
  int over_count_ = 0;
  double last_counted_stamp_s_ = -1.0;  ///< the reading the debounce count last moved on
  const void* indexed_strategy_ = nullptr;
  JointIndexMap index_;  ///< the active strategy's limited joints in the reading
};

}  // namespace adaptive_bt::conditions
