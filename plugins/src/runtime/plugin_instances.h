#pragma once

// Private to the runtime: the named plugin instances of one AdaptiveRuntime, and stage 3 of
// loading a task (instantiate its plugins all or nothing).

#include <map>
#include <memory>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/plugin_catalog.h"
#include "adaptive_bt/resource_registry.h"
#include "adaptive_bt/runtime/adaptive_task_spec.h"
#include "adaptive_bt/strategy.h"
#include "adaptive_bt/strategy_selector.h"
#include "adaptive_bt/task_state_estimator.h"

namespace adaptive_bt::runtime
{
template <typename T>
struct Instance
{
  std::shared_ptr<T> plugin;
  std::string type;
  ParameterMap params;
};

template <typename T>
constexpr PluginKind kindOf()
{
  if constexpr (std::is_same_v<T, Strategy>)
    return PluginKind::STRATEGY;
  else if constexpr (std::is_same_v<T, Condition>)
    return PluginKind::CONDITION;
  else if constexpr (std::is_same_v<T, StrategySelector>)
    return PluginKind::SELECTOR;
  else
  {
    static_assert(std::is_same_v<T, TaskStateEstimator>, "not an adaptive-BT plugin base");
    return PluginKind::ESTIMATOR;
  }
}

/// What one committed InstanceStaging added, so that a document load that fails later can
/// take it back (PluginInstances::forget).
struct AddedInstances
{
  std::vector<std::pair<PluginKind, std::string>> instances;
  std::vector<std::string> node_ids;  ///< node types registered for its strategies
  std::vector<std::string> strategies_given_nodes;
};

/// Every named instance of a runtime, by kind. Threading: the tree-building thread.
class PluginInstances
{
public:
  template <typename T>
  std::map<std::string, Instance<T>>& of()
  {
    if constexpr (std::is_same_v<T, Strategy>)
      return strategies_;
    else if constexpr (std::is_same_v<T, Condition>)
      return conditions_;
    else if constexpr (std::is_same_v<T, StrategySelector>)
      return selectors_;
    else
      return estimators_;
  }
  template <typename T>
  const std::map<std::string, Instance<T>>& of() const
  {
    return const_cast<PluginInstances*>(this)->of<T>();
  }
  template <typename T>
  const Instance<T>* find(const std::string& name) const
  {
    const auto& map = of<T>();
    auto it = map.find(name);
    return it == map.end() ? nullptr : &it->second;
  }
  /// Adds an initialized instance; LogicError when the name is taken.
  template <typename T>
  void add(const std::string& name, Instance<T> instance)
  {
    auto& map = of<T>();
    if (map.count(name))
      throw LogicError(std::string("a ") + toStr(kindOf<T>()) + " named '" + name + "' already exists");
    map.emplace(name, std::move(instance));
  }
  /// Type and parameters of an instance of `kind`, or false.
  bool describe(PluginKind kind, const std::string& name, std::string& type,
                std::map<std::string, std::string>& params) const;
  std::vector<std::string> names(PluginKind kind) const;
  /// Removes what `added` added (and unregisters its node types from `factory`).
  void forget(const AddedInstances& added, NodeFactory* factory);

  /// Strategies whose node types are in the factory already (registered once per instance).
  std::set<std::string>& strategiesWithNodes() { return strategies_with_nodes_; }

private:
  std::map<std::string, Instance<Strategy>> strategies_;
  std::map<std::string, Instance<Condition>> conditions_;
  std::map<std::string, Instance<StrategySelector>> selectors_;
  std::map<std::string, Instance<TaskStateEstimator>> estimators_;
  std::set<std::string> strategies_with_nodes_;
};

/// Stage 3: creates and initializes a task's new plugin instances and registers its
/// strategies' node types, all or nothing. Until commit() nothing is visible in the
/// PluginInstances; the destructor of an uncommitted staging unregisters the node types it
/// registered, so a failed load leaves nothing behind and a corrected reload with the same
/// names works. Every failure is collected as a problem with the element's location.
class InstanceStaging
{
public:
  InstanceStaging(PluginInstances& instances, const PluginCatalog& catalog, const ResourceRegistry& resources,
                  NodeFactory* factory);
  ~InstanceStaging();
  InstanceStaging(const InstanceStaging&) = delete;
  InstanceStaging& operator=(const InstanceStaging&) = delete;

  /// The instance an element names: an existing one, or a new one created from its type and
  /// initialized with its parameters. nullptr (and a problem) when that fails.
  template <typename T>
  std::shared_ptr<T> resolve(const PluginElementSpec& element);

  /// Stages a strategy's own condition under `instance_name` ("<strategy>.<name>"), unless
  /// an instance of that name exists (a reload). Returns the condition or nullptr.
  std::shared_ptr<Condition> resolveOwnCondition(const std::string& instance_name, const OwnCondition& own,
                                                 const Strategy& strategy, const SourceLocation& where);

  /// Registers the node types of strategy `name` once (rolled back with the rest). Once
  /// committed, the factory keeps the strategy alive: its node builders call into it, and the
  /// factory may outlive this runtime.
  void registerNodes(const std::string& name, const std::shared_ptr<Strategy>& strategy, const SourceLocation& where);

  void addProblem(const SourceLocation& where, const std::string& message) { problems_.push_back({ where, message }); }
  const std::vector<SpecProblem>& problems() const { return problems_; }

  /// Makes every staged instance visible. Only without problems. Returns what it added.
  AddedInstances commit();

private:
  template <typename T>
  std::map<std::string, Instance<T>>& staged();
  /// Moves the staged instances of kind T into the PluginInstances, noting each in `added`.
  template <typename T>
  void moveStaged(AddedInstances& added)
  {
    for (auto& [name, inst] : staged<T>())
    {
      instances_.add<T>(name, std::move(inst));
      added.instances.emplace_back(kindOf<T>(), name);
    }
  }

  PluginInstances& instances_;
  const PluginCatalog& catalog_;
  const ResourceRegistry& resources_;
  NodeFactory* factory_;
  std::map<std::string, Instance<Strategy>> strategies_;
  std::map<std::string, Instance<Condition>> conditions_;
  std::map<std::string, Instance<StrategySelector>> selectors_;
  std::map<std::string, Instance<TaskStateEstimator>> estimators_;
  std::vector<std::string> registered_node_ids_;
  std::vector<std::string> strategies_given_nodes_;
  std::vector<std::shared_ptr<Strategy>> strategies_with_builders_;
  std::vector<SpecProblem> problems_;
  bool committed_ = false;
};

template <typename T>
std::map<std::string, Instance<T>>& InstanceStaging::staged()
{
  if constexpr (std::is_same_v<T, Strategy>)
    return strategies_;
  else if constexpr (std::is_same_v<T, Condition>)
    return conditions_;
  else if constexpr (std::is_same_v<T, StrategySelector>)
    return selectors_;
  else
    return estimators_;
}

template <typename T>
std::shared_ptr<T> InstanceStaging::resolve(const PluginElementSpec& element)
{
  if (const Instance<T>* existing = instances_.find<T>(element.name))
    return existing->plugin;  // validation checked that type and parameters agree
  auto& staged_map = staged<T>();
  auto it = staged_map.find(element.name);
  if (it != staged_map.end())
    return it->second.plugin;
  if (!element.type)
  {
    addProblem(element.where, std::string(toStr(kindOf<T>())) + " '" + element.name + "' does not exist");
    return nullptr;
  }
  try
  {
    std::shared_ptr<T> plugin = catalog_.create<T>(*element.type, baseClassOf(kindOf<T>()));
    if (!plugin)
      throw RuntimeError("the catalog created no object for '" + *element.type + "'");
    ParameterMap params(element.params);
    plugin->initialize(element.name, *element.type, params, resources_);
    staged_map[element.name] = { plugin, *element.type, ParameterMap(element.params) };
    return plugin;
  }
  catch (const LoadError& ex)
  {
    addProblem(element.where, ex.detail());
  }
  catch (const std::exception& ex)
  {
    addProblem(element.where, ex.what());
  }
  return nullptr;
}

}  // namespace adaptive_bt::runtime
