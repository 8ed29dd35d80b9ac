#include "adaptive_bt/adaptive_runtime.h"

#include <algorithm>
#include <chrono>

#include "adaptive_bt/runtime/adaptive_task_expansion.h"
#include "adaptive_bt/runtime/adaptive_task_models.h"
#include "adaptive_bt/runtime/adaptive_task_spec.h"
#include "adaptive_bt/runtime/adaptive_task_validation.h"
#include "nodes/attempt_loop_node.h"
#include "nodes/check_condition_node.h"
#include "nodes/check_task_done_node.h"
#include "nodes/mark_task_done_node.h"
#include "nodes/record_attempt_sample_node.h"
#include "nodes/select_strategy_node.h"
#include "nodes/strategy_guard_node.h"
#include "nodes/task_recovery_node.h"
#include "plugin_instances.h"
#include "task_run.h"

namespace adaptive_bt
{
using runtime::InstanceStaging;
using runtime::NamedCondition;
using runtime::PluginInstances;
using runtime::RuntimeContext;
using runtime::TaskDefinition;
using runtime::TaskRun;

struct AdaptiveRuntime::Impl : public PluginDirectory
{
  std::shared_ptr<RuntimeContext> context = std::make_shared<RuntimeContext>();
  PluginInstances instances;
  std::map<std::string, std::shared_ptr<TaskRun>> runs;
  NodeFactory* factory = nullptr;

  std::shared_ptr<TaskRun> runOf(const std::string& task)
  {
    auto& run = runs[task];
    if (!run)
      run = std::make_shared<TaskRun>(task, context);
    return run;
  }

  /// The run a node of `task` is bound to; the task must have been loaded.
  std::shared_ptr<TaskRun> boundRun(const NodeConfig& config, const std::string& node_id)
  {
    const std::string task = runtime::literalPort(config, node_id, "task");
    auto it = runs.find(task);
    if (it == runs.end() || !it->second->isDefined())
      throw RuntimeError(node_id + " '" + config.path + "': adaptive task '" + task +
                         "' is not defined (no <AdaptiveTask name=\"" + task + "\"> was loaded)");
    return it->second;
  }

  //----------------------------------------------------------------- PluginDirectory
  std::optional<Instance> findInstance(PluginKind kind, const std::string& name) const override
  {
    Instance found;
    if (!instances.describe(kind, name, found.type, found.params))
      return std::nullopt;
    return found;
  }
  std::vector<std::string> instanceNames(PluginKind kind) const override { return instances.names(kind); }
  std::vector<std::string> knownTypes(PluginKind kind) const override
  {
    const std::string base = baseClassOf(kind);
    switch (kind)
    {
      case PluginKind::STRATEGY:
        return context->catalog->names<Strategy>(base);
      case PluginKind::CONDITION:
        return context->catalog->names<Condition>(base);
      case PluginKind::SELECTOR:
        return context->catalog->names<StrategySelector>(base);
      case PluginKind::ESTIMATOR:
        return context->catalog->names<TaskStateEstimator>(base);
    }
    return {};
  }
  const AdaptiveTaskSpec* findTask(const std::string& name) const override
  {
    auto it = runs.find(name);
    return it != runs.end() && it->second->isDefined() ? &it->second->definition().spec : nullptr;
  }

  //------------------------------------------------------------------------ expansion
  XmlElement expand(const XmlElement& element, ExpansionContext& ctx);

  /// Registers node type T, built bound to the run of the task its `task` port names.
  template <typename T>
  static void registerTaskNode(NodeFactory& f, const std::shared_ptr<Impl>& impl, const std::string& id,
                               const std::string& description)
  {
    std::weak_ptr<Impl> weak = impl;
    f.registerBuilder(makeManifest<T>(id, description),
                      [weak, id](const std::string& name, const NodeConfig& config) -> std::unique_ptr<TreeNode>
                      {
                        auto self = weak.lock();
                        if (!self)
                          throw RuntimeError(id + ": the adaptive runtime no longer exists");
                        return std::make_unique<T>(name, config, self->boundRun(config, id));
                      });
  }

  template <typename T>
  void add(const std::string& name, std::shared_ptr<T> plugin, const std::string& type, const ParameterMap& params)
  {
    if (!plugin)
      throw LogicError(std::string("add ") + toStr(runtime::kindOf<T>()) + " '" + name + "': null plugin");
    if (instances.find<T>(name))
      throw LogicError(std::string("a ") + toStr(runtime::kindOf<T>()) + " named '" + name + "' already exists");
    if (!plugin->isInitialized())
      plugin->initialize(name, type, params, *context->resources);
    instances.add<T>(name, { plugin, type, params });
  }
};

XmlElement AdaptiveRuntime::Impl::expand(const XmlElement& element, ExpansionContext& ctx)
{
  // 1. parse, 2. validate: every problem of the element at once, nothing created yet.
  ParsedAdaptiveTask parsed = parseAdaptiveTask(element);
  AdaptiveTaskSpec& spec = parsed.spec;
  std::vector<SpecProblem> problems = std::move(parsed.problems);
  for (auto& p : validateAdaptiveTask(spec, *this))
    problems.push_back(std::move(p));
  throwIfProblems(problems, spec.name);

  // 3. instantiate, all or nothing: the staging rolls back unless committed below.
  InstanceStaging staging(instances, *context->catalog, *context->resources, factory);
  auto def = std::make_shared<TaskDefinition>();
  def->spec = spec;
  def->selector_name = spec.selector->name;
  def->selector = staging.resolve<StrategySelector>(*spec.selector);
  if (spec.estimator)
  {
    def->estimator_name = spec.estimator->name;
    def->estimator = staging.resolve<TaskStateEstimator>(*spec.estimator);
  }
  for (const auto* list : { &spec.task_conditions, &spec.strategy_conditions })
    for (const PluginElementSpec& c : *list)
      if (std::shared_ptr<Condition> cond = staging.resolve<Condition>(c))
      {
        const bool is_task = list == &spec.task_conditions;
        if ((cond->kind() == ConditionKind::TASK) != is_task)
          staging.addProblem(c.where, cond->describe() + " is a " + (is_task ? "strategy" : "task") +
                                          " condition; list it as <" +
                                          (is_task ? "StrategyCondition" : "TaskCondition") + ">");
      }
  std::vector<StrategyExpansion> expansions;
  for (const PluginElementSpec& s : spec.strategies)
  {
    std::shared_ptr<Strategy> strategy = staging.resolve<Strategy>(s);
    if (!strategy)
      continue;
    def->strategy_names.push_back(s.name);
    def->strategies.push_back(strategy);
    StrategyExpansion x;
    x.name = s.name;
    try
    {
      x.subtree_id = strategy->subtreeId();
      for (const OwnCondition& own : strategy->ownConditions())
      {
        const std::string instance = s.name + "." + own.name;
        if (staging.resolveOwnCondition(instance, own, *strategy, s.where))
          x.own_conditions.push_back(instance);
      }
      const std::string extra = strategy->conditionsXml();
      if (!extra.empty())
        x.extra_condition_elements =
            parseXml("<Conditions>" + extra + "</Conditions>", "<" + strategy->describe() + " conditions>").children;
    }
    catch (const LoadError& ex)
    {
      staging.addProblem(s.where, strategy->describe() + ": " + ex.what());
    }
    catch (const std::exception& ex)
    {
      staging.addProblem(s.where, strategy->describe() + ": " + ex.what());
    }
    staging.registerNodes(s.name, strategy, s.where);
    expansions.push_back(std::move(x));
    try
    {
      for (const auto& lim : strategy->effortLimits())
        if (std::find(def->joint_names.begin(), def->joint_names.end(), lim.joint) == def->joint_names.end())
          def->joint_names.push_back(lim.joint);
    }
    catch (const std::exception& ex)
    {
      staging.addProblem(s.where, strategy->describe() + ": effortLimits() threw: " + ex.what());
    }
  }
  throwIfProblems(staging.problems(), spec.name);

  // The strategies' subtrees join the document being loaded.
  for (const auto& strategy : def->strategies)
  {
    try
    {
      ctx.addTrees(strategy->subtreeXml(), "<" + strategy->describe() + " subtree>");
    }
    catch (const LoadError&)
    {
      throw;
    }
    catch (const std::exception& ex)
    {
      throw LoadError(spec.where.file, spec.where.line, strategy->describe() + ": its subtree XML: " + ex.what());
    }
  }

  // 4. expand (pure), then make it all visible.
  XmlElement tree = expandAdaptiveTask(spec, expansions);
  std::shared_ptr<TaskRun> run = runOf(spec.name);
  std::shared_ptr<const TaskDefinition> previous = run->sharedDefinition();  // set on a reload
  runtime::AddedInstances added = staging.commit();
  run->define(std::move(def));
  // If the rest of the document fails to load, this task is taken back too: the instances it
  // added, its node types and its definition (restored to the one before a reload). The undo
  // runs inside the same load call, on this thread, while the runtime that expands exists.
  ctx.onLoadFailed(
      [this, run, previous, added]()
      {
        instances.forget(added, factory);
        run->define(previous);
      });
  return tree;
}

//------------------------------------------------------------------------------ public API

AdaptiveRuntime::AdaptiveRuntime(std::shared_ptr<const ResourceRegistry> resources,
                                 std::shared_ptr<const PluginCatalog> catalog, std::shared_ptr<ExperienceStore> store)
    : impl_(std::make_shared<Impl>())
{
  RuntimeContext& c = *impl_->context;
  c.resources = resources ? std::move(resources) : std::make_shared<ResourceRegistry>();
  c.catalog = catalog ? std::move(catalog) : std::make_shared<PluginCatalog>();
  c.store = std::move(store);
  c.joints = c.resources->find<JointStateSource>();
  c.arm = c.resources->find<ArmMotion>();
}

AdaptiveRuntime::~AdaptiveRuntime() = default;

void AdaptiveRuntime::install(NodeFactory& factory)
{
  if (impl_->factory)
    throw LogicError("AdaptiveRuntime::install(): already installed into a factory");
  impl_->factory = &factory;
  std::weak_ptr<Impl> weak = impl_;
  factory.registerExpander("AdaptiveTask",
                           [weak](const XmlElement& e, ExpansionContext& ctx)
                           {
                             auto impl = weak.lock();
                             if (!impl)
                               throw LoadError(e.fileName(), e.line,
                                               "<AdaptiveTask>: the adaptive runtime no longer exists");
                             return impl->expand(e, ctx);
                           });
  // For Groot2 (bt_run --models): the task element and its children, with the parameters
  // the catalog's classes declare now.
  for (NodeManifest& model : adaptiveTaskElementModels(*impl_->context->catalog))
    factory.registerElementModel(std::move(model));
  using namespace runtime;
  Impl::registerTaskNode<AttemptLoopNode>(factory, impl_, "AttemptLoop",
                                          "re-attempts an adaptive task; only counted attempts use up max_attempts");
  Impl::registerTaskNode<SelectStrategyNode>(factory, impl_, "SelectStrategy",
                                             "selects the next attempt's strategy; FAILURE if none is feasible");
  Impl::registerTaskNode<RecordAttemptSampleNode>(
      factory, impl_, "RecordAttemptSample",
      "records joint efforts and task state of the running attempt; FAILURE when it must end at once");
  Impl::registerTaskNode<MarkTaskDoneNode>(factory, impl_, "MarkTaskDone",
                                           "latches that the task conditions succeeded");
  Impl::registerTaskNode<CheckTaskDoneNode>(factory, impl_, "CheckTaskDone",
                                            "SUCCESS if the task conditions succeeded during this attempt");
  Impl::registerTaskNode<TaskRecoveryNode>(factory, impl_, "TaskRecovery",
                                           "the recovery subtree of an adaptive task (also run after a stop request)");
  // Two nodes are bound to a plugin as well as to their task.
  factory.registerBuilder(
      makeManifest<CheckConditionNode>("CheckCondition",
                                       "checks a task condition (SUCCESS = done) or strategy "
                                       "condition (FAILURE = violated)"),
      [weak](const std::string& name, const NodeConfig& config) -> std::unique_ptr<TreeNode>
      {
        auto impl = weak.lock();
        if (!impl)
          throw RuntimeError("CheckCondition: the adaptive runtime no longer exists");
        auto run = impl->boundRun(config, "CheckCondition");
        const std::string cname = literalPort(config, "CheckCondition", "condition");
        const auto* inst = impl->instances.find<Condition>(cname);
        if (!inst)
          throw RuntimeError("CheckCondition '" + config.path + "': no condition instance named '" + cname + "'");
        NamedCondition bound { cname, inst->plugin, ConditionKind::STRATEGY };
        try
        {
          bound.kind = inst->plugin->kind();
        }
        catch (const std::exception& ex)
        {
          throw RuntimeError("CheckCondition '" + config.path + "': " + inst->plugin->describe() +
                             ": kind() threw: " + ex.what());
        }
        run->bindCondition(bound);
        return std::make_unique<CheckConditionNode>(name, config, run, bound);
      });
  factory.registerBuilder(makeManifest<StrategyGuardNode>(
                              "StrategyGuard", "ticks a strategy's subtree; a strategy that throws fails the attempt"),
                          [weak](const std::string& name, const NodeConfig& config) -> std::unique_ptr<TreeNode>
                          {
                            auto impl = weak.lock();
                            if (!impl)
                              throw RuntimeError("StrategyGuard: the adaptive runtime no longer exists");
                            auto run = impl->boundRun(config, "StrategyGuard");
                            const std::string strategy = literalPort(config, "StrategyGuard", "strategy");
                            if (run->definition().strategyIndex(strategy) < 0)
                              throw RuntimeError("StrategyGuard '" + config.path + "': '" + strategy +
                                                 "' is not a strategy of task '" + run->name() + "'");
                            return std::make_unique<StrategyGuardNode>(name, config, run, strategy);
                          });
}

void AdaptiveRuntime::setOptions(const RuntimeOptions& options)
{
  impl_->context->options = options;
}

const RuntimeOptions& AdaptiveRuntime::options() const
{
  return impl_->context->options;
}

void AdaptiveRuntime::setKnownInitialState(const std::string& task, std::optional<double> state)
{
  impl_->context->known_initial[task] = state;
}

void AdaptiveRuntime::setEventSink(std::function<void(const RuntimeEvent&)> sink)
{
  impl_->context->sink = std::move(sink);
}

void AdaptiveRuntime::addStrategy(const std::string& name, std::shared_ptr<Strategy> strategy, const std::string& type,
                                  const ParameterMap& params)
{
  impl_->add<Strategy>(name, std::move(strategy), type, params);
}

void AdaptiveRuntime::addCondition(const std::string& name, std::shared_ptr<Condition> condition,
                                   const std::string& type, const ParameterMap& params)
{
  impl_->add<Condition>(name, std::move(condition), type, params);
}

void AdaptiveRuntime::addSelector(const std::string& name, std::shared_ptr<StrategySelector> selector,
                                  const std::string& type, const ParameterMap& params)
{
  impl_->add<StrategySelector>(name, std::move(selector), type, params);
}

void AdaptiveRuntime::addEstimator(const std::string& name, std::shared_ptr<TaskStateEstimator> estimator,
                                   const std::string& type, const ParameterMap& params)
{
  impl_->add<TaskStateEstimator>(name, std::move(estimator), type, params);
}

bool AdaptiveRuntime::requestStop(const std::string& task, const std::string& reason)
{
  auto it = impl_->runs.find(task);
  if (it == impl_->runs.end())
    return false;
  const double now_s = impl_->factory && impl_->factory->clock()
                           ? std::chrono::duration<double>(impl_->factory->clock()->now()).count()
                           : 0.0;
  return it->second->requestStop(reason, now_s);
}

int AdaptiveRuntime::requestStopAll(const std::string& reason)
{
  int stopped = 0;
  for (const auto& kv : impl_->runs)
    if (kv.second->running() && requestStop(kv.first, reason))
      ++stopped;
  return stopped;
}

std::vector<JointHeadroom> AdaptiveRuntime::headroom(const std::string& task) const
{
  auto it = impl_->runs.find(task);
  return it == impl_->runs.end() ? std::vector<JointHeadroom>() : it->second->headroom();
}

const TaskReport* AdaptiveRuntime::report(const std::string& task) const
{
  auto it = impl_->runs.find(task);
  return it == impl_->runs.end() || !it->second->hasStarted() ? nullptr : &it->second->report();
}

std::vector<std::string> AdaptiveRuntime::taskNames() const
{
  std::vector<std::string> out;
  for (const auto& kv : impl_->runs)
    if (kv.second->isDefined())
      out.push_back(kv.first);
  return out;
}

ExperienceStore* AdaptiveRuntime::store() const
{
  return impl_->context->store.get();
}

}  // namespace adaptive_bt
