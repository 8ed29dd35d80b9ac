#include "adaptive_bt/runtime/adaptive_task_expansion.h"

namespace adaptive_bt
{
std::string strategyKeyOf(const std::string& task)
{
  return task + "_strategy";
}

std::string parameterKeyOf(const std::string& task)
{
  return task + "_parameter";
}

namespace
{
/// Builds the elements of one task, all located at the task element.
class Builder
{
public:
  explicit Builder(const AdaptiveTaskSpec& spec) : spec_(spec)
  {
    file_ = std::make_shared<const std::string>(spec.where.file);
  }

  XmlElement make(const std::string& tag, std::vector<std::pair<std::string, std::string>> attributes = {}) const
  {
    XmlElement e;
    e.tag = tag;
    e.file = file_;
    e.line = spec_.where.line;
    e.attributes = std::move(attributes);
    return e;
  }
  std::pair<std::string, std::string> task() const { return { "task", spec_.name }; }

private:
  const AdaptiveTaskSpec& spec_;
  std::shared_ptr<const std::string> file_;
};

}  // namespace

XmlElement expandAdaptiveTask(const AdaptiveTaskSpec& spec, const std::vector<StrategyExpansion>& strategies)
{
  const Builder b(spec);
  const std::string& T = spec.name;
  const std::string strategy_key = strategyKeyOf(T);
  const std::string parameter_key = parameterKeyOf(T);

  XmlElement loop = b.make("AttemptLoop", { b.task(), { "max_attempts", std::to_string(spec.max_attempts) } });
  loop.setAttribute("name", T);
  XmlElement attempt = b.make("Sequence", { { "name", T + ".Attempt" } });
  if (spec.setup)
    attempt.children.push_back(*spec.setup);
  attempt.children.push_back(b.make(
      "SelectStrategy", { b.task(), { "strategy", "{" + strategy_key + "}" }, { "parameter", "{" + parameter_key + "}" } }));

  XmlElement strategy_conditions = b.make("ReactiveSequence", { { "name", T + ".StrategyConditions" } });
  strategy_conditions.children.push_back(b.make("RecordAttemptSample", { b.task() }));
  for (const auto& c : spec.strategy_conditions)
    strategy_conditions.children.push_back(b.make("CheckCondition", { b.task(), { "condition", c.name } }));
  XmlElement database = b.make("Sequence", { { "name", T + ".StrategyDatabase" } });
  for (const StrategyExpansion& st : strategies)
  {
    const std::string not_selected = strategy_key + " != '" + st.name + "'";
    if (!st.own_conditions.empty() || !st.extra_condition_elements.empty())
    {
      XmlElement own = b.make("ReactiveSequence", { { "name", st.name + ".Conditions" }, { "_successIf", not_selected } });
      for (const auto& c : st.own_conditions)
        own.children.push_back(b.make("CheckCondition", { b.task(), { "condition", c } }));
      for (XmlElement c : st.extra_condition_elements)
      {
        if (c.tag == "CheckCondition" && !c.attribute("task"))
          c.attributes.insert(c.attributes.begin(), b.task());
        own.children.push_back(std::move(c));
      }
      strategy_conditions.children.push_back(std::move(own));
    }
    XmlElement guard = b.make("StrategyGuard", { b.task(), { "strategy", st.name } });
    guard.children.push_back(b.make("SubTree", { { "ID", st.subtree_id },
                                                 { "_successIf", not_selected },
                                                 { "strategy", st.name },
                                                 { "parameter", "{" + parameter_key + "}" } }));
    database.children.push_back(std::move(guard));
  }
  XmlElement guarded = b.make("ReactiveSequence", { { "name", T + ".GuardedStrategy" } });
  guarded.children.push_back(std::move(strategy_conditions));
  guarded.children.push_back(std::move(database));

  XmlElement monitor;
  if (spec.task_conditions.empty())
  {
    monitor = std::move(guarded);
  }
  else
  {
    monitor = b.make("ReactiveFallback", { { "name", T + ".ConditionMonitor" } });
    XmlElement task_conditions = b.make("ReactiveSequence", { { "name", T + ".TaskConditions" } });
    for (const auto& c : spec.task_conditions)
      task_conditions.children.push_back(b.make("CheckCondition", { b.task(), { "condition", c.name } }));
    task_conditions.children.push_back(b.make("MarkTaskDone", { b.task() }));
    monitor.children.push_back(std::move(task_conditions));
    monitor.children.push_back(std::move(guarded));
  }

  XmlElement run_and_exit = b.make("Sequence", { { "name", T + ".RunAndExit" } });
  run_and_exit.children.push_back(std::move(monitor));
  if (spec.exit)
    run_and_exit.children.push_back(*spec.exit);
  run_and_exit.children.push_back(b.make("CheckTaskDone", { b.task() }));

  XmlElement recovery = b.make("TaskRecovery", { b.task() });
  recovery.children.push_back(spec.recovery ? *spec.recovery : b.make("AlwaysSuccess"));
  XmlElement force_failure = b.make("ForceFailure", { { "name", T + ".Recovery" } });
  force_failure.children.push_back(std::move(recovery));

  XmlElement fallback = b.make("Fallback");
  fallback.children.push_back(std::move(run_and_exit));
  fallback.children.push_back(std::move(force_failure));
  attempt.children.push_back(std::move(fallback));
  loop.children.push_back(std::move(attempt));
  return loop;
}

}  // namespace adaptive_bt
