#pragma once

#include <string>
#include <vector>

#include "adaptive_bt/experience/attempt_record.h"
#include "adaptive_bt/experience/task_state.h"
#include "adaptive_bt/plugin_base.h"
#include "adaptive_bt/plugin_parameter.h"

namespace adaptive_bt
{
class Strategy;

/// Task conditions say the task is complete (SUCCESS = done, FAILURE = still going); strategy
/// conditions guard a constraint (SUCCESS = fine, FAILURE = violated: preempt the attempt).
enum class ConditionKind
{
  TASK,
  STRATEGY,
};

/// What a condition sees when checked.
struct ConditionContext
{
  const std::string* task = nullptr;          ///< the adaptive task checking it
  const Strategy* active_strategy = nullptr;  ///< the strategy running now (never null while one runs)
  double now_s = 0.0;                         ///< clock of the tree
  double attempt_elapsed_s = 0.0;
  /// The task state estimated now (the task's estimator), or null when the task has none or its
  /// estimate is unavailable this time.
  const TaskState* task_state = nullptr;
};

struct ConditionResult
{
  bool satisfied = true;
  /// When it fires (a strategy condition not satisfied, a task condition satisfied): why, for
  /// the operator ("wrist effort 31.2 Nm > safe limit 30.0 Nm of low_torque").
  std::string reason;
  /// A strategy condition that fires because it cannot judge (its input is missing, stale,
  /// non-finite or out of range), not because the strategy violated it. The strategy is still
  /// halted in the same tick (no data is not safe), but the attempt ends `sensor_fault`: not
  /// counted, not learned from, and the next attempt waits until the condition can judge again
  /// (docs/adaptive.md, "When a sensor fails"). Ignored on a task condition.
  bool sensor_fault = false;
};

/// A synchronous check over robot state, ticked as a condition node (`<CheckCondition
/// condition="NAME"/>`) on every tick of the running strategy.
///
/// The base reads the standard parameter `reattempt` (counted | regrasp | strategy_switch |
/// not_counted; default: defaultReattemptCause()) that says how a re-attempt after this
/// condition fired is accounted.
class Condition : public PluginBase
{
public:
  /// Checks the condition. Threading: the tick thread; must not block and should take
  /// microseconds (it runs on every tick). An exception never leaves the runtime: it becomes
  /// a PLUGIN_ERROR event naming this condition and its message, and the runtime fails closed —
  /// a strategy condition that throws counts as violated (the strategy is halted in the same
  /// tick); a task condition that throws counts as not done and ends the attempt as a counted
  /// failure, since nobody can tell whether the task is done. The same holds for
  /// resetForAttempt().
  ConditionResult check(const ConditionContext& context) { return onCheck(context); }
  /// Called when an attempt starts (clears per-attempt state such as a latched spike).
  void resetForAttempt() { onResetForAttempt(); }

  virtual ConditionKind kind() const = 0;
  ReattemptCause reattemptCause() const { return cause_; }

  /// The parameters every condition accepts, read by this base before onConfigure() (keep the
  /// two together): the Groot2 model of <TaskCondition> and <StrategyCondition> declares them
  /// beside each class's own.
  static std::vector<PluginParameter> commonParameters()
  {
    return { { "reattempt", "std::string", "",
               "how a re-attempt after it fired is accounted: counted, regrasp, strategy_switch or not_counted "
               "(default: the class's own)" } };
  }

protected:
  virtual ConditionResult onCheck(const ConditionContext& context) = 0;
  virtual void onResetForAttempt() {}
  virtual void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) = 0;
  virtual ReattemptCause defaultReattemptCause() const { return ReattemptCause::COUNTED; }

private:
  std::string kindName() const final { return "condition"; }
  void onInitialize(const ParameterMap& params, const ResourceRegistry& resources) final
  {
    cause_ = defaultReattemptCause();
    if (params.has("reattempt"))
      cause_ = reattemptCauseFromString(params.get<std::string>("reattempt", ""));
    onConfigure(params, resources);
  }
  ReattemptCause cause_ = ReattemptCause::COUNTED;
};

}  // namespace adaptive_bt
