#include "adaptive_bt/conditions/task_goal_reached_condition.h"

#include <algorithm>

#include "adaptive_bt/strategy.h"

namespace adaptive_bt::conditions
{
void TaskGoalReachedCondition::onConfigure(const ParameterMap& params, const ResourceRegistry&)
{
  const std::string when = params.get<std::string>("reached_when", "at_least");
  if (when != "at_least" && when != "at_most")
    throw RuntimeError(describe() + ": reached_when is '" + when + "'; expected at_least or at_most");
  at_least_ = when == "at_least";
  tolerance_ = params.get<double>("tolerance", tolerance_);
  if (!(tolerance_ >= 0.0))
    throw RuntimeError(describe() + ": tolerance must not be negative");
  strategies_ = params.get<std::vector<std::string>>("strategies", {});
}

ConditionResult TaskGoalReachedCondition::onCheck(const ConditionContext& ctx)
{
  if (!ctx.task_state ||
      (!strategies_.empty() && (!ctx.active_strategy || std::find(strategies_.begin(), strategies_.end(),
                                                                  ctx.active_strategy->name()) == strategies_.end())))
    return { false, "" };
  const TaskState& s = *ctx.task_state;
  if (!s.known)  // a default, not a measurement: it cannot show the task is done
    return { false, "" };
  const bool reached = at_least_ ? s.value >= s.goal - tolerance_ : s.value <= s.goal + tolerance_;
  if (!reached)
    return { false, "" };
  return { true, "the task state " + formatRounded(s.value) +
                     (at_least_ ? " reached its goal " : " came down to its goal ") + formatRounded(s.goal) };
}

}  // namespace adaptive_bt::conditions
