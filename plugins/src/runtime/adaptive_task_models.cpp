#include "adaptive_bt/runtime/adaptive_task_models.h"

#include <algorithm>
#include <map>
#include <string>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/runtime/adaptive_task_spec.h"
#include "adaptive_bt/strategy.h"
#include "adaptive_bt/strategy_selector.h"
#include "adaptive_bt/task_state_estimator.h"

namespace adaptive_bt
{
namespace
{
PortInfo inputPort(const std::string& type_name, const std::string& description, const std::string& default_value)
{
  PortInfo port(PortDirection::INPUT, TypeInfo::named(type_name));
  port.setDescription(description);
  if (!default_value.empty())
    port.setDefaultValue(default_value);
  return port;
}

std::string withDefault(const PluginParameter& p)
{
  return p.default_value.empty() ? p.description : p.description + " (default " + p.default_value + ")";
}

NodeManifest elementModel(NodeType type, const std::string& id, PortsList ports, std::string description)
{
  NodeManifest m;
  m.type = type;
  m.registration_id = id;
  m.ports = std::move(ports);
  m.description = std::move(description);
  return m;
}

/// `type`, the base's common parameters, then the union of the declared parameters of every
/// class of that base in the catalog (sorted by lookup name, so the model does not depend on
/// the order plugins were added).
PortsList pluginPorts(const std::string& base_description, const std::vector<std::string>& class_names,
                      const PluginCatalog& catalog, const std::vector<PluginParameter>& common)
{
  PortsList ports;
  ports.emplace_back("type", inputPort("std::string",
                                       "lookup name of the " + base_description + "'s class (e.g. adaptive_bt/" +
                                           (base_description == "strategy"    ? "JointTwistStrategy"
                                            : base_description == "condition" ? "EffortLimitCondition"
                                            : base_description == "selector"  ? "CostMinimizingSelector"
                                                                              : "ValveRotationEstimator") +
                                           "); absent: the instance of that name made earlier (by the host or "
                                           "another element)",
                                       ""));
  for (const PluginParameter& p : common)
    ports.emplace_back(p.name, inputPort(p.type, withDefault(p) + " [every " + base_description + "]", ""));

  struct Union
  {
    std::string type;
    std::vector<std::string> meanings;
  };
  std::vector<std::string> order;
  std::map<std::string, Union> declared;
  std::vector<std::string> names = class_names;
  std::sort(names.begin(), names.end());
  for (const std::string& class_name : names)
  {
    const std::vector<PluginParameter>* parameters = catalog.declaredParameters(class_name);
    if (!parameters)
      continue;
    for (const PluginParameter& p : *parameters)
    {
      const bool is_common =
          std::any_of(common.begin(), common.end(), [&](const PluginParameter& c) { return c.name == p.name; });
      if (is_common)
        continue;  // the base reads it; a class cannot take it over
      auto [it, added] = declared.try_emplace(p.name, Union { p.type, {} });
      if (added)
        order.push_back(p.name);
      else if (it->second.type != p.type)
        it->second.type = "AnyTypeAllowed";  // the classes disagree; each meaning says its own
      it->second.meanings.push_back(class_name + ": " + withDefault(p));
    }
  }
  for (const std::string& name : order)
  {
    const Union& u = declared.at(name);
    std::string description;
    for (const std::string& meaning : u.meanings)
      description += (description.empty() ? "" : " | ") + meaning;
    ports.emplace_back(name, inputPort(u.type, description, ""));
  }
  return ports;
}
}  // namespace

std::vector<NodeManifest> adaptiveTaskElementModels(const PluginCatalog& catalog)
{
  const AdaptiveTaskSpec defaults;
  PortsList task_ports;
  task_ports.emplace_back("max_attempts",
                          inputPort("int", "counted attempts allowed", std::to_string(defaults.max_attempts)));
  task_ports.emplace_back("max_total_attempts",
                          inputPort("int",
                                    "all attempts, counted or not (a guard against endless regrasps); "
                                    "default 20 × max_attempts",
                                    ""));
  task_ports.emplace_back(
      "state_window",
      inputPort("std::string", "s_L;s_U: the selector's window s_L <= s' - s <= s_U, in task-state units",
                parameterText(defaults.state_window_lo) + ";" + parameterText(defaults.state_window_hi)));
  task_ports.emplace_back("state_bin_width",
                          inputPort("double", "resolution of the recorded effort summaries, in task-state units",
                                    parameterText(defaults.state_bin_width)));
  task_ports.emplace_back(
      "sensor_timeout_s",
      inputPort("double", "how long the next attempt waits after a sensor fault before the task fails (s)",
                parameterText(defaults.sensor_timeout_s)));
  task_ports.emplace_back(
      "selector", inputPort("std::string", "name of a selector made earlier, instead of a <Selector> child", ""));
  task_ports.emplace_back(
      "estimator", inputPort("std::string", "name of an estimator made earlier, instead of an <Estimator> child", ""));

  const std::vector<std::string> strategies = catalog.names<Strategy>("adaptive_bt::Strategy");
  const std::vector<std::string> conditions = catalog.names<Condition>("adaptive_bt::Condition");
  const std::vector<std::string> selectors = catalog.names<StrategySelector>("adaptive_bt::StrategySelector");
  const std::vector<std::string> estimators = catalog.names<TaskStateEstimator>("adaptive_bt::TaskStateEstimator");
  const PortsList condition_ports = pluginPorts("condition", conditions, catalog, Condition::commonParameters());

  std::vector<NodeManifest> models;
  models.push_back(elementModel(NodeType::CONTROL, "AdaptiveTask", std::move(task_ports),
                                "an adaptive task (docs/adaptive.md): strategies, conditions, selector, estimator, "
                                "setup, exit and recovery; expands into engine nodes when the tree loads"));
  models.push_back(elementModel(NodeType::ACTION, "Selector", pluginPorts("selector", selectors, catalog, {}),
                                "the task's strategy selector"));
  models.push_back(elementModel(NodeType::ACTION, "Estimator", pluginPorts("estimator", estimators, catalog, {}),
                                "the task's state estimator"));
  models.push_back(elementModel(NodeType::ACTION, "Strategy",
                                pluginPorts("strategy", strategies, catalog, Strategy::commonParameters()),
                                "one strategy of the task"));
  models.push_back(elementModel(NodeType::CONDITION, "TaskCondition", condition_ports,
                                "a task condition: all succeed when the task is done"));
  models.push_back(elementModel(NodeType::CONDITION, "StrategyCondition", condition_ports,
                                "a strategy condition: checked on every tick of the running strategy"));
  models.push_back(elementModel(NodeType::DECORATOR, "Setup", {},
                                "runs at the start of each attempt, before the strategy is selected"));
  models.push_back(elementModel(NodeType::DECORATOR, "Exit", {},
                                "runs when the strategy's part of an attempt succeeded, before the task-done check"));
  models.push_back(elementModel(NodeType::DECORATOR, "Recovery", {}, "runs after a failed attempt (and after a stop)"));
  return models;
}

}  // namespace adaptive_bt
