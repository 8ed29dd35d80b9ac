#include "adaptive_bt/executor/task_executor.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "adaptive_bt/core/xml_document.h"
#include "adaptive_bt/executor/joined_names.h"
#include "adaptive_bt/reports_failure_reason.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt
{
const char* toStr(GoalState state)
{
  switch (state)
  {
    case GoalState::PENDING:
      return "pending";
    case GoalState::ACTIVE:
      return "active";
    case GoalState::STOPPING:
      return "stopping";
    case GoalState::SUCCEEDED:
      return "succeeded";
    case GoalState::ABORTED:
      return "aborted";
    case GoalState::PREEMPTED:
      return "preempted";
  }
  return "?";
}

namespace
{
std::string readDocument(const TreeDocument& document)
{
  if (document.path.empty())
    return document.text;
  std::ifstream in(document.path);
  if (!in)
    throw LoadError(document.path, 0, "cannot read the tree file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// "node 'reach' (adaptive_bt.MoveArmToJoints) at Main/reach": the name an operator
/// wrote, the type, and where it sits (the subtrees it is in, and its name).
std::string describeNode(const std::string& name, const std::string& id, const std::string& path)
{
  return "node '" + name + "' (" + id + ") at " + path;
}

/// A blackboard key as a goal may name it: not empty, no blanks, none of the characters the
/// XML port syntax gives a meaning ({, }, =).
bool isValidKey(const std::string& key)
{
  if (key.empty())
    return false;
  for (char c : key)
    if (std::isspace(static_cast<unsigned char>(c)) || c == '{' || c == '}' || c == '=')
      return false;
  return true;
}
}  // namespace

struct TaskExecutor::Goal
{
  uint64_t id = 0;
  std::string tree_id;
  std::vector<Param> params;
  std::vector<std::pair<std::string, double>> known_states;
  GoalState state = GoalState::PENDING;
  std::string cancel_reason;
  std::vector<std::string> stopped_tasks;  ///< running when the stop was requested
  std::vector<std::string> started_tasks;  ///< in the order they started
  std::vector<std::string> plugin_errors;
  /// The exit reason already states plugin_errors.front() (a node outside any task threw).
  bool reason_states_plugin_error = false;
  // The observer and the nodes below refer to the tree: declared after it, so destroyed first.
  Tree tree;
  std::unique_ptr<TreeStateObserver> observer;
  /// The tree's nodes that say why they fail (ReportsFailureReason), by UID.
  std::unordered_map<uint16_t, std::pair<const TreeNode*, const ReportsFailureReason*>> explaining_nodes;
};

TaskExecutor::TaskExecutor(std::shared_ptr<AdaptiveRuntime> runtime, std::shared_ptr<NodeFactory> factory,
                           const TreeDocument& document, std::shared_ptr<const ResourceRegistry> resources)
    : runtime_(std::move(runtime)), factory_(std::move(factory)), resources_(std::move(resources))
{
  if (!runtime_ || !factory_)
    throw LogicError("TaskExecutor: the runtime and the factory must not be null");
  document_name_ = document.path.empty() ? document.name : document.path;
  const std::string text = readDocument(document);
  // The document's own trees and its main tree, from its top level (includes and the
  // strategies' subtrees are registered too, but are not goals one names).
  const XmlElement root = parseXml(text, document_name_);
  for (const XmlElement& child : root.children)
    if (child.tag == "BehaviorTree")
      if (const std::string* id = child.attribute("ID"))
        tree_ids_.push_back(*id);
  factory_->registerBehaviorTreeFromText(text, document_name_);
  std::sort(tree_ids_.begin(), tree_ids_.end());
  if (const std::string* main = root.attribute("main_tree_to_execute"))
    main_tree_id_ = *main;
  else if (tree_ids_.size() == 1)
    main_tree_id_ = tree_ids_.front();
  runtime_->setEventSink([this](const RuntimeEvent& event) { onEvent(event); });
}

TaskExecutor::~TaskExecutor()
{
  // The trees go before the runtime's sink refers to a dead executor.
  active_.reset();
  pending_.reset();
  runtime_->setEventSink(nullptr);
}

//------------------------------------------------------------------------------------ goals

std::string TaskExecutor::parseParams(const std::vector<std::string>& params, std::vector<Param>& blackboard,
                                      std::vector<std::pair<std::string, double>>& known_states) const
{
  const std::string prefix = kKnownStatePrefix;
  for (size_t i = 0; i < params.size(); ++i)
  {
    const std::string& p = params[i];
    const std::string where = "parameter " + std::to_string(i + 1) + " '" + p + "'";
    const size_t eq = p.find('=');
    if (eq == std::string::npos)
      return where + ": expected key=value";
    const std::string key = p.substr(0, eq);
    const std::string value = p.substr(eq + 1);
    if (key.rfind(prefix, 0) == 0)
    {
      const std::string task = key.substr(prefix.size());
      const auto tasks = runtime_->taskNames();
      if (std::find(tasks.begin(), tasks.end(), task) == tasks.end())
        return where + ": " + prefix +
               "TASK=VALUE names no adaptive task of the document; its tasks: " + joinedNames(tasks);
      double state = 0.0;
      size_t used = 0;
      try
      {
        state = std::stod(value, &used);
      }
      catch (const std::exception&)
      {
        used = 0;
      }
      if (used == 0 || used != value.size() || !std::isfinite(state))
        return where + ": the known state of task '" + task + "' must be a finite number, not '" + value + "'";
      known_states.emplace_back(task, state);
      continue;
    }
    if (!isValidKey(key))
      return where + ": '" + key + "' is not a blackboard key (expected a name without blanks, '{', '}' or '=')";
    blackboard.push_back({ key, value });
  }
  return "";
}

TaskExecutor::StartResult TaskExecutor::start(const std::string& tree_id, const std::vector<std::string>& params)
{
  StartResult out;
  const std::string id = tree_id.empty() ? main_tree_id_ : tree_id;
  if (id.empty())
  {
    out.message = document_name_ + " names no main tree (main_tree_to_execute) and defines several; name one of: " +
                  joinedNames(tree_ids_);
    return out;
  }
  if (std::find(tree_ids_.begin(), tree_ids_.end(), id) == tree_ids_.end())
  {
    out.message = "unknown tree '" + id + "'; " + document_name_ + " defines: " + joinedNames(tree_ids_);
    return out;
  }
  auto goal = std::make_unique<Goal>();
  out.message = parseParams(params, goal->params, goal->known_states);
  if (!out.message.empty())
    return out;
  goal->id = next_goal_++;
  goal->tree_id = id;
  out.goal = goal->id;
  if (!active_)
  {
    out.message = activate(*goal);
    if (!out.message.empty())
      return out;
    active_ = std::move(goal);
    out.accepted = true;
    return out;
  }
  if (pending_)
    endPendingGoal("replaced by a newer goal before it started");
  pending_ = std::move(goal);
  out.accepted = true;
  if (active_->state == GoalState::ACTIVE)
    cancel(active_->id, "preempted by a newer goal");
  return out;
}

std::string TaskExecutor::activate(Goal& goal)
{
  progress_.clear();
  ++progress_revision_;
  for (const auto& [task, state] : goal.known_states)
    runtime_->setKnownInitialState(task, state);
  try
  {
    goal.tree = factory_->createTree(goal.tree_id);
  }
  catch (const std::exception& ex)
  {
    for (const auto& [task, state] : goal.known_states)
      runtime_->setKnownInitialState(task, std::nullopt);
    return "tree '" + goal.tree_id + "' cannot be built: " + ex.what();
  }
  for (const Param& p : goal.params)
  {
    try
    {
      goal.tree.rootBlackboard()->set<std::string>(p.key, p.value);
    }
    catch (const std::exception& ex)
    {
      for (const auto& [task, state] : goal.known_states)
        runtime_->setKnownInitialState(task, std::nullopt);
      goal.tree = Tree();
      return "parameter '" + p.key + "=" + p.value + "' of tree '" + goal.tree_id + "': " + ex.what();
    }
  }
  // The adaptive tasks of this tree, in tick order, for the feedback.
  goal.tree.applyVisitor(
      [this, &goal](TreeNode& node)
      {
        if (const auto* explains = dynamic_cast<const ReportsFailureReason*>(&node))
          goal.explaining_nodes[node.UID()] = { &node, explains };
        if (node.registrationName() != "AttemptLoop")
          return;
        if (const std::string* task = findRemap(node.config().input_ports, "task"))
          if (!progressOf(*task))
          {
            AdaptiveTaskProgress p;
            p.task = *task;
            progress_.push_back(p);
          }
      });
  goal.observer = std::make_unique<TreeStateObserver>(goal.tree);
  tree_state_.clear();
  ++tree_state_revision_;
  goal.state = GoalState::ACTIVE;
  return "";
}

void TaskExecutor::activatePending()
{
  while (!active_ && pending_)
  {
    std::unique_ptr<Goal> goal = std::move(pending_);
    const std::string why = activate(*goal);
    if (why.empty())
    {
      active_ = std::move(goal);
      return;
    }
    endUnstarted(*goal, GoalState::ABORTED, why);
  }
}

void TaskExecutor::endUnstarted(const Goal& goal, GoalState state, const std::string& reason)
{
  GoalResult r;
  r.goal = goal.id;
  r.tree_id = goal.tree_id;
  r.state = state;
  r.exit_reason = reason;
  ended_.push_back(std::move(r));
}

void TaskExecutor::endPendingGoal(const std::string& reason, GoalState state)
{
  endUnstarted(*pending_, state, reason);
  pending_.reset();
}

bool TaskExecutor::cancel(uint64_t goal, const std::string& reason)
{
  if (pending_ && pending_->id == goal)
  {
    endPendingGoal("cancelled before it started: " + reason);
    return true;
  }
  if (!active_ || active_->id != goal)
    return false;
  if (active_->state != GoalState::ACTIVE)
    return true;  // already stopping
  active_->cancel_reason = reason;
  for (const auto& task : runtime_->taskNames())
    if (const TaskReport* r = runtime_->report(task); r && r->running)
      active_->stopped_tasks.push_back(task);
  if (runtime_->requestStopAll(reason) == 0)
  {
    // Nothing to recover: stop everything at once (the actions cancel their motions).
    active_->stopped_tasks.clear();
    try
    {
      active_->tree.haltTree();
    }
    catch (const std::exception& ex)
    {
      failClosed(std::string("halting it threw: ") + ex.what());
      return true;
    }
    finish(GoalState::PREEMPTED, "cancelled: " + reason);
    activatePending();
    return true;
  }
  active_->state = GoalState::STOPPING;
  return true;
}

void TaskExecutor::cancelAll(const std::string& reason)
{
  if (pending_)
    endPendingGoal("cancelled before it started: " + reason);
  if (active_)
    cancel(active_->id, reason);
}

void TaskExecutor::haltNow(const std::string& reason, bool aborted)
{
  // A goal that was waiting ends as the running one does: aborted (a hardware fault) or
  // preempted (a stop).
  if (pending_)
    endPendingGoal(std::string(aborted ? "aborted before it started: " : "cancelled before it started: ") + reason,
                   aborted ? GoalState::ABORTED : GoalState::PREEMPTED);
  if (!active_)
    return;
  try
  {
    active_->tree.haltTree();
  }
  catch (const std::exception& ex)
  {
    failClosed(reason + "; halting the tree threw: " + ex.what());
    return;
  }
  finish(aborted ? GoalState::ABORTED : GoalState::PREEMPTED, reason);
}

NodeStatus TaskExecutor::tick()
{
  if (!active_)
  {
    activatePending();
    return NodeStatus::IDLE;
  }
  NodeStatus status = NodeStatus::IDLE;
  try
  {
    status = active_->tree.tickOnce();
  }
  catch (const NodeExecutionError& ex)
  {
    // A node outside any adaptive task (the runtime guards the plugins inside one): named in
    // the exit reason and, as a plugin error of the goal, on the events.
    const std::string node = describeNode(ex.nodeName(), ex.nodeId(), ex.nodePath());
    emitExecutorEvent(RuntimeEvent::Type::PLUGIN_ERROR, node, ex.cause());
    active_->reason_states_plugin_error = active_->plugin_errors.size() == 1;
    failClosed("a tick threw in " + node + ": " + ex.cause());
    activatePending();
    return NodeStatus::FAILURE;
  }
  catch (const std::exception& ex)
  {
    failClosed(std::string("a tick threw: ") + ex.what());
    activatePending();
    return NodeStatus::FAILURE;
  }
  takeTreeState();
  if (status == NodeStatus::RUNNING)
  {
    if (active_->state != GoalState::STOPPING)
      return status;
    for (const auto& task : active_->stopped_tasks)
      if (const TaskReport* r = runtime_->report(task); r && r->running)
        return status;
    // Every stopped task has recovered and ended: nothing of the cancelled goal may go on.
    try
    {
      active_->tree.haltTree();
    }
    catch (const std::exception& ex)
    {
      failClosed(std::string("halting it after the recovery threw: ") + ex.what());
      activatePending();
      return NodeStatus::FAILURE;
    }
    finish(GoalState::PREEMPTED, "cancelled: " + active_->cancel_reason);
    activatePending();
    return NodeStatus::FAILURE;
  }
  // A cancelled goal is preempted however its root ended: in the tick where a stopped task
  // ends, its parent may go on to the next child (a Fallback's), which must not make the
  // cancelled goal a success.
  if (active_->state == GoalState::STOPPING)
    finish(GoalState::PREEMPTED, "cancelled: " + active_->cancel_reason);
  else if (status == NodeStatus::SUCCESS)
    finish(GoalState::SUCCEEDED, "");
  else
    finish(GoalState::ABORTED, "tree '" + active_->tree_id + "' returned " + toStr(status) + explainFailedNodes());
  activatePending();
  return status;
}

std::string TaskExecutor::explainFailedNodes()
{
  // Read once, when the goal fails: the snapshot of this tick says which nodes returned
  // FAILURE in it (their parents may have reset them to IDLE since).
  std::string out;
  for (const TreeStateObserver::NodeState& state : tree_state_)
  {
    if (state.status != NodeStatus::FAILURE)
      continue;
    auto it = active_->explaining_nodes.find(state.uid);
    if (it == active_->explaining_nodes.end() || it->second.second->failureReason().empty())
      continue;
    const TreeNode& node = *it->second.first;
    const std::string described = describeNode(node.name(), node.registrationName(), node.fullPath());
    const std::string& why = it->second.second->failureReason();
    emitExecutorEvent(RuntimeEvent::Type::NODE_FAILED, described, why);
    out += (out.empty() ? ": " : "; ") + described + " failed: " + why;
  }
  return out;
}

void TaskExecutor::emitExecutorEvent(RuntimeEvent::Type type, const std::string& node, const std::string& reason)
{
  RuntimeEvent e;
  e.type = type;
  e.time_s = std::chrono::duration<double>(active_->tree.clock().now()).count();
  e.plugin = node;
  e.reason = reason;
  onEvent(e);
}

void TaskExecutor::failClosed(const std::string& what)
{
  std::string reason = "tree '" + active_->tree_id + "': " + what;
  try
  {
    active_->tree.haltTree();
    reason += "; the tree was halted";
  }
  catch (const std::exception& ex)
  {
    reason += std::string("; halting the tree threw too: ") + ex.what();
  }
  // Whatever the tree left moving is stopped, as the runtime does for a strategy that throws.
  if (resources_)
  {
    try
    {
      if (ArmMotion* arm = resources_->find<ArmMotion>())
        arm->cancel();
      if (BaseMotion* base = resources_->find<BaseMotion>())
        base->cancel();
      reason += ", the arm and the base were stopped";
    }
    catch (const std::exception& ex)
    {
      reason += std::string("; stopping the arm or the base threw: ") + ex.what();
    }
  }
  finish(GoalState::ABORTED, reason);
}

void TaskExecutor::finish(GoalState state, const std::string& reason)
{
  Goal& g = *active_;
  GoalResult r;
  r.goal = g.id;
  r.tree_id = g.tree_id;
  r.state = state;
  r.success = state == GoalState::SUCCEEDED;
  r.plugin_errors = g.plugin_errors;
  r.progress = progress_;
  std::string failed_tasks;
  for (const auto& task : g.started_tasks)
  {
    const TaskReport* report = runtime_->report(task);
    if (!report)
      continue;
    AdaptiveTaskOutcome o;
    o.task = task;
    o.success = report->success;
    o.stopped = report->stopped;
    o.counted_attempts = report->counted_attempts;
    o.attempts = int(report->attempts.size());
    o.exit_reason = report->exit_reason;
    o.trial_id = report->trial_id;
    if (!o.success && !o.exit_reason.empty())
      failed_tasks += "; task '" + task + "': " + o.exit_reason;
    r.tasks.push_back(std::move(o));
  }
  if (!r.success)
  {
    r.exit_reason = reason + failed_tasks;
    if (!g.plugin_errors.empty() && !g.reason_states_plugin_error)
      r.exit_reason += "; plugin error: " + g.plugin_errors.front();
  }
  for (const auto& [task, state] : g.known_states)
    runtime_->setKnownInitialState(task, std::nullopt);
  // Each goal in which an adaptive task ran recorded a trial: the next such goal is the next
  // trial. A goal that never started, or whose tree reached no adaptive task, recorded none.
  if (!r.tasks.empty())
  {
    RuntimeOptions options = runtime_->options();
    ++options.trial_index;
    runtime_->setOptions(options);
  }
  ended_.push_back(std::move(r));
  active_.reset();
  tree_state_.clear();
  ++tree_state_revision_;
}

std::vector<GoalResult> TaskExecutor::takeEndedGoals()
{
  std::vector<GoalResult> out;
  out.swap(ended_);
  return out;
}

std::optional<uint64_t> TaskExecutor::activeGoal() const
{
  return active_ ? std::optional<uint64_t>(active_->id) : std::nullopt;
}

std::optional<uint64_t> TaskExecutor::pendingGoal() const
{
  return pending_ ? std::optional<uint64_t>(pending_->id) : std::nullopt;
}

std::optional<GoalState> TaskExecutor::goalState(uint64_t goal) const
{
  if (active_ && active_->id == goal)
    return active_->state;
  if (pending_ && pending_->id == goal)
    return pending_->state;
  return std::nullopt;
}

std::string TaskExecutor::activeTreeId() const
{
  return active_ ? active_->tree_id : std::string();
}

//--------------------------------------------------------------------- feedback and state

AdaptiveTaskProgress* TaskExecutor::progressOf(const std::string& task)
{
  for (auto& p : progress_)
    if (p.task == task)
      return &p;
  return nullptr;
}

void TaskExecutor::onEvent(const RuntimeEvent& e)
{
  if (active_ && e.task.empty())
  {
    // The executor's own events, about a node outside any adaptive task: no task's progress.
    if (e.type == RuntimeEvent::Type::PLUGIN_ERROR)
      active_->plugin_errors.push_back(e.plugin + ": " + e.reason);
  }
  else if (active_)
  {
    if (e.type == RuntimeEvent::Type::TASK_STARTED &&
        std::find(active_->started_tasks.begin(), active_->started_tasks.end(), e.task) == active_->started_tasks.end())
      active_->started_tasks.push_back(e.task);
    if (e.type == RuntimeEvent::Type::PLUGIN_ERROR)
      active_->plugin_errors.push_back(e.plugin + ": " + e.reason);
    AdaptiveTaskProgress* p = progressOf(e.task);
    if (!p)
    {
      // A task the tree reaches in a way the scan did not see (a SubTree built lazily).
      AdaptiveTaskProgress fresh;
      fresh.task = e.task;
      progress_.push_back(fresh);
      p = &progress_.back();
    }
    switch (e.type)
    {
      case RuntimeEvent::Type::TASK_STARTED:
        *p = AdaptiveTaskProgress();
        p->task = e.task;
        p->started = true;
        p->running = true;
        break;
      case RuntimeEvent::Type::STRATEGY_SELECTED:
        p->attempt = e.attempt_index + 1;
        p->counted_attempts = e.counted_attempts;
        p->strategy = e.selection.strategy;
        p->parameter = e.selection.parameter;
        p->explanation = e.selection.reason;
        break;
      case RuntimeEvent::Type::SELECTION_FAILED:
        p->counted_attempts = e.counted_attempts;
        p->strategy.clear();
        p->explanation = e.selection.reason;
        break;
      case RuntimeEvent::Type::ATTEMPT_ENDED:
        p->counted_attempts = e.counted_attempts;
        p->ended_attempt = e.attempt_index + 1;
        p->ended_outcome = toStr(e.attempt.record.outcome);
        p->ended_by = e.attempt.record.ended_by;
        p->end_reason = e.attempt.record.reason;
        break;
      case RuntimeEvent::Type::TASK_ENDED:
        p->running = false;
        p->counted_attempts = e.counted_attempts;
        break;
      case RuntimeEvent::Type::STOP_REQUESTED:
        p->stop_reason = e.reason;
        break;
      case RuntimeEvent::Type::PLUGIN_ERROR:
      case RuntimeEvent::Type::NODE_FAILED:
        break;
    }
    ++progress_revision_;
  }
  if (listener_)
    listener_(e);
}

void TaskExecutor::takeTreeState()
{
  if (!active_ || !active_->observer)
    return;
  std::vector<TreeStateObserver::NodeState> now = active_->observer->takeSnapshot();
  bool changed = now.size() != tree_state_.size();
  for (size_t i = 0; !changed && i < now.size(); ++i)
    changed = now[i].status != tree_state_[i].status;
  if (changed)
  {
    tree_state_ = std::move(now);
    ++tree_state_revision_;
  }
}

}  // namespace adaptive_bt
