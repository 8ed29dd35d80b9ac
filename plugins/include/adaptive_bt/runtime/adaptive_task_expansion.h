#pragma once

#include <string>
#include <vector>

#include "adaptive_bt/core/xml_document.h"
#include "adaptive_bt/runtime/adaptive_task_spec.h"

namespace adaptive_bt
{
/// What the expansion needs of one strategy instance.
struct StrategyExpansion
{
  std::string name;
  std::string subtree_id;
  /// Instance names ("<strategy>.<name>") of the strategy's own conditions.
  std::vector<std::string> own_conditions;
  /// Condition node elements from Strategy::conditionsXml(), parsed.
  std::vector<XmlElement> extra_condition_elements;
};

/// Stage 4: the engine tree of an adaptive task (ARCHITECTURE §4), a pure function of the spec
/// and its strategies (in the spec's order). Every element carries the task element's file and
/// line, so a later error points at the task. The shape, for task T:
///
/// \code
///   AttemptLoop(task=T, max_attempts) name=T
///   └ Sequence T.Attempt
///     ├ <setup>
///     ├ SelectStrategy(task=T, strategy={T_strategy}, parameter={T_parameter})
///     └ Fallback
///       ├ Sequence T.RunAndExit
///       │ ├ ReactiveFallback T.ConditionMonitor      (without task conditions: its second child alone)
///       │ │ ├ ReactiveSequence T.TaskConditions      CheckCondition..., MarkTaskDone
///       │ │ └ ReactiveSequence T.GuardedStrategy
///       │ │   ├ ReactiveSequence T.StrategyConditions
///       │ │   │   RecordAttemptSample, CheckCondition..., per strategy with own conditions:
///       │ │   │   ReactiveSequence <s>.Conditions _successIf="T_strategy != 's'"
///       │ │   └ Sequence T.StrategyDatabase
///       │ │       per strategy: StrategyGuard(task=T, strategy=s)
///       │ │                     └ SubTree ID=<subtree> _successIf="T_strategy != 's'" strategy=s parameter={T_parameter}
///       │ ├ <exit>
///       │ └ CheckTaskDone(task=T)
///       └ ForceFailure T.Recovery
///         └ TaskRecovery(task=T) └ <recovery> (AlwaysSuccess without one)
/// \endcode
///
/// Not-selected strategies return SUCCESS without being ticked through `_successIf`, not
/// Precondition: BehaviorTree.CPP's Precondition keeps its "child running" flag when halted,
/// so after a preemption it would tick the previous strategy again without re-checking.
XmlElement expandAdaptiveTask(const AdaptiveTaskSpec& spec, const std::vector<StrategyExpansion>& strategies);

/// The blackboard key of the selected strategy's name (`<task>_strategy`) and parameter.
std::string strategyKeyOf(const std::string& task);
std::string parameterKeyOf(const std::string& task);

}  // namespace adaptive_bt
