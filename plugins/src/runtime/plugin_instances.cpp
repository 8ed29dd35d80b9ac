#include "plugin_instances.h"

#include <algorithm>

namespace adaptive_bt::runtime
{
namespace
{
template <typename T>
bool describeIn(const std::map<std::string, Instance<T>>& map, const std::string& name, std::string& type,
                std::map<std::string, std::string>& params)
{
  auto it = map.find(name);
  if (it == map.end())
    return false;
  type = it->second.type;
  params = it->second.params.values();
  return true;
}

template <typename T>
std::vector<std::string> namesIn(const std::map<std::string, Instance<T>>& map)
{
  std::vector<std::string> out;
  for (const auto& kv : map)
    out.push_back(kv.first);
  return out;
}

}  // namespace

bool PluginInstances::describe(PluginKind kind, const std::string& name, std::string& type,
                               std::map<std::string, std::string>& params) const
{
  switch (kind)
  {
    case PluginKind::STRATEGY:
      return describeIn(strategies_, name, type, params);
    case PluginKind::CONDITION:
      return describeIn(conditions_, name, type, params);
    case PluginKind::SELECTOR:
      return describeIn(selectors_, name, type, params);
    case PluginKind::ESTIMATOR:
      return describeIn(estimators_, name, type, params);
  }
  return false;
}

std::vector<std::string> PluginInstances::names(PluginKind kind) const
{
  switch (kind)
  {
    case PluginKind::STRATEGY:
      return namesIn(strategies_);
    case PluginKind::CONDITION:
      return namesIn(conditions_);
    case PluginKind::SELECTOR:
      return namesIn(selectors_);
    case PluginKind::ESTIMATOR:
      return namesIn(estimators_);
  }
  return {};
}

InstanceStaging::InstanceStaging(PluginInstances& instances, const PluginCatalog& catalog,
                                 const ResourceRegistry& resources, NodeFactory* factory)
    : instances_(instances), catalog_(catalog), resources_(resources), factory_(factory)
{
}

InstanceStaging::~InstanceStaging()
{
  if (committed_)
    return;
  // Roll back: the node types this load registered go away with the instances that own them.
  if (factory_)
    for (const auto& id : registered_node_ids_)
      factory_->unregisterBuilder(id);
}

std::shared_ptr<Condition> InstanceStaging::resolveOwnCondition(const std::string& instance_name,
                                                                const OwnCondition& own, const Strategy& strategy,
                                                                const SourceLocation& where)
{
  if (const Instance<Condition>* existing = instances_.find<Condition>(instance_name))
    return existing->plugin;
  if (!own.condition)
  {
    addProblem(where, strategy.describe() + ": its own condition '" + own.name + "' is null");
    return nullptr;
  }
  const std::string type = strategy.type() + "#" + own.name;
  try
  {
    if (!own.condition->isInitialized())
      own.condition->initialize(instance_name, type, own.params, resources_);
  }
  catch (const std::exception& ex)
  {
    addProblem(where, ex.what());
    return nullptr;
  }
  if (own.condition->kind() != ConditionKind::STRATEGY)
  {
    addProblem(where, strategy.describe() + ": its own condition '" + own.name + "' must be a strategy condition");
    return nullptr;
  }
  conditions_[instance_name] = { own.condition, type, own.params };
  return own.condition;
}

void InstanceStaging::registerNodes(const std::string& name, const std::shared_ptr<Strategy>& strategy,
                                    const SourceLocation& where)
{
  if (instances_.strategiesWithNodes().count(name) ||
      std::find(strategies_given_nodes_.begin(), strategies_given_nodes_.end(), name) != strategies_given_nodes_.end())
    return;
  if (!factory_)
  {
    addProblem(where, "the adaptive runtime is not installed into a factory (AdaptiveRuntime::install)");
    return;
  }
  const std::vector<std::string> before = factory_->registeredIDs();
  try
  {
    strategy->registerNodes(*factory_);
  }
  catch (const std::exception& ex)
  {
    addProblem(where, strategy->describe() + ": cannot register its nodes: " + ex.what());
  }
  // Whatever it registered (also before it threw) is undone if the load fails.
  const std::vector<std::string> after = factory_->registeredIDs();
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(),
                      std::back_inserter(registered_node_ids_));
  strategies_given_nodes_.push_back(name);
  strategies_with_builders_.push_back(strategy);
}

AddedInstances InstanceStaging::commit()
{
  if (!problems_.empty())
    throw LogicError("InstanceStaging::commit() with problems");
  AddedInstances added;
  moveStaged<Strategy>(added);
  moveStaged<Condition>(added);
  moveStaged<StrategySelector>(added);
  moveStaged<TaskStateEstimator>(added);
  for (const auto& name : strategies_given_nodes_)
    instances_.strategiesWithNodes().insert(name);
  added.node_ids = registered_node_ids_;
  for (const auto& strategy : strategies_with_builders_)
    factory_->addKeepAlive(strategy);
  added.strategies_given_nodes = strategies_given_nodes_;
  committed_ = true;
  return added;
}

void PluginInstances::forget(const AddedInstances& added, NodeFactory* factory)
{
  for (const auto& [kind, name] : added.instances)
    switch (kind)
    {
      case PluginKind::STRATEGY:
        strategies_.erase(name);
        break;
      case PluginKind::CONDITION:
        conditions_.erase(name);
        break;
      case PluginKind::SELECTOR:
        selectors_.erase(name);
        break;
      case PluginKind::ESTIMATOR:
        estimators_.erase(name);
        break;
    }
  for (const auto& name : added.strategies_given_nodes)
    strategies_with_nodes_.erase(name);
  if (factory)
    for (const auto& id : added.node_ids)
      factory->unregisterBuilder(id);
}

}  // namespace adaptive_bt::runtime
