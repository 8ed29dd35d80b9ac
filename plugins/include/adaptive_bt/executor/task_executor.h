#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/core/tree_state_observer.h"
#include "adaptive_bt/resource_registry.h"
#include "adaptive_bt/runtime_event.h"

namespace adaptive_bt
{
/// Where a goal of the TaskExecutor is.
enum class GoalState
{
  PENDING,    ///< accepted; waits for the running goal to finish its stop with recovery
  ACTIVE,     ///< its tree is being ticked
  STOPPING,   ///< cancelled (or preempted by a newer goal): its adaptive tasks run their recovery
  SUCCEEDED,  ///< the root returned SUCCESS
  ABORTED,    ///< the root returned FAILURE, the tree threw, or the goal could not start
  PREEMPTED,  ///< cancelled; reported only after the recovery of the stopped tasks completed
};
const char* toStr(GoalState state);

/// What the feedback says about one adaptive task of the running tree.
struct AdaptiveTaskProgress
{
  std::string task;
  bool started = false;  ///< a trial of it began during this goal
  bool running = false;
  int attempt = 0;  ///< 1-based number of the attempt under way or last made; 0 before the first
  int counted_attempts = 0;
  std::string strategy;     ///< the strategy of that attempt ("" when none was selected)
  double parameter = 0.0;   ///< its continuous parameter (0 when it has none)
  std::string explanation;  ///< the selector's reason for the choice, or why nothing was feasible
  // The last attempt that ended (kept when the next one starts, often in the same tick).
  int ended_attempt = 0;      ///< its 1-based number; 0 before the first ended
  std::string ended_outcome;  ///< task_complete, condition_fired, strategy_finished, ...
  std::string ended_by;       ///< the condition (or plugin) that ended it ("" none)
  std::string end_reason;     ///< how it ended, in words
  std::string stop_reason;    ///< "" unless a stop was requested (the goal's cancel)
};

/// One adaptive task in a goal's result.
struct AdaptiveTaskOutcome
{
  std::string task;
  bool success = false;
  bool stopped = false;  ///< ended by the goal's cancel (stop with recovery)
  int counted_attempts = 0;
  int attempts = 0;  ///< every attempt, counted or not
  std::string exit_reason;
  int64_t trial_id = 0;  ///< its trial in the experience store (for the report)
};

/// How a goal ended.
struct GoalResult
{
  uint64_t goal = 0;
  std::string tree_id;
  GoalState state = GoalState::ABORTED;  ///< SUCCEEDED, ABORTED or PREEMPTED
  bool success = false;
  /// "" on success; else why: the failed tasks' exit reasons, the exception, the cancel.
  std::string exit_reason;
  /// Each adaptive task of the tree that started during the goal, in the order they started.
  std::vector<AdaptiveTaskOutcome> tasks;
  /// Every plugin error of the goal ("strategy 'a' (pkg/Type): what it threw"), in order.
  std::vector<std::string> plugin_errors;
  /// The feedback as it stood when the goal ended (the last attempt's end included), for a
  /// wrapper to send before the result: the next goal may start in the same tick.
  std::vector<AdaptiveTaskProgress> progress;
};

/// Where the tree document comes from: a file, or text (tests) with a name for messages.
struct TreeDocument
{
  std::string path;
  std::string text;  ///< used when `path` is empty
  std::string name = "<tree text>";
};

/// Runs the goals of a task executor without ROS: one tree at a time, built fresh for each goal
/// from a document loaded once. The ROS executor (nodelets/executor/) is a thin wrapper that
/// feeds it RunTask goals and ticks it on every joint-state message.
///
/// - **Loading.** The document is registered in the factory when the executor is constructed,
///   so a tree that does not load (a misspelt node, an adaptive task whose plugin is unknown or
///   misconfigured) fails there, with the file and line. treeIds() are the IDs of the
///   document's own <BehaviorTree>s (not the strategies' subtrees the expansion adds).
/// - **Goals.** start(tree_id, params): an unknown ID is rejected with the known ones; "" means
///   the document's main tree (main_tree_to_execute, or its only tree). `params` are
///   `key=value` strings written, as text, to the new tree's root blackboard before its first
///   tick (a typed entry parses them; a value that does not convert fails the goal, naming the
///   key). The reserved form `known_state:TASK=VALUE` is not written: it gives adaptive task
///   TASK an accurate initial task state for this goal's trial
///   (AdaptiveRuntime::setKnownInitialState; cleared when the goal ends).
/// - **One goal at a time.** A goal started while another runs waits (PENDING) while the
///   running one is stopped as by cancel(); it then starts at once. A newer pending goal
///   replaces an older pending one, which ends PREEMPTED without running.
/// - **Cancel** is the runtime's stop with recovery (requestStopAll): in the next tick the
///   running strategies are halted (so the arm stops) and the recoveries run to completion on
///   the ticks after; when the stopped tasks have ended, what is left of the tree is halted and
///   the goal ends PREEMPTED, each attempt in flight recorded as halted. With no adaptive task
///   running the tree is halted at once (haltTree(): its actions cancel their motions).
/// - **Fail closed.** Plugins are guarded by the runtime (a PLUGIN_ERROR event; the result
///   lists them). An exception that still escapes a tick (a node outside any adaptive task)
///   halts the tree, cancels the registry's ArmMotion and BaseMotion, and aborts the goal
///   with the message; nothing reaches the caller. The node that threw is named (its name,
///   registration ID and path, from the engine's NodeExecutionError) in the exit reason and in
///   a PLUGIN_ERROR event of no task whose `plugin` is that node; the result lists it among
///   the plugin errors.
/// - **Why a tree failed.** When the root returns FAILURE, each node that says why it failed
///   (ReportsFailureReason: the robot actions, with the hardware's words) and failed in that
///   tick is named with its reason in the exit reason, and in a NODE_FAILED event.
/// - **Trials.** A goal in which an adaptive task ran recorded a trial of it; when such a goal
///   ends, the runtime's RuntimeOptions::trial_index advances by one, so each such goal is a
///   trial of its own. A goal rejected, replaced or cancelled before it started, one whose
///   tree did not build, or one whose tree reached no adaptive task does not advance it.
/// - **Feedback** (progress()) is assembled from the runtime's events: per adaptive task of
///   the tree, the attempt, the strategy and the selector's explanation. The result carries
///   success, the exit reason and the counted attempts per task that ran.
///
/// The executor sets the runtime's event sink; setEventListener() receives every event after
/// the executor has used it. Threading: one thread constructs it, starts, cancels and ticks.
class TaskExecutor
{
public:
  /// `runtime` must be installed into `factory`, and node libraries loaded into it, before.
  /// `resources` (may be null) is what a fail-closed abort stops (ArmMotion, BaseMotion).
  /// Throws LoadError (file, line, what) when the document does not load.
  TaskExecutor(std::shared_ptr<AdaptiveRuntime> runtime, std::shared_ptr<NodeFactory> factory,
               const TreeDocument& document, std::shared_ptr<const ResourceRegistry> resources = nullptr);
  ~TaskExecutor();
  TaskExecutor(const TaskExecutor&) = delete;
  TaskExecutor& operator=(const TaskExecutor&) = delete;

  /// The document's <BehaviorTree> IDs, sorted, and the one run for an empty ID ("" if none).
  const std::vector<std::string>& treeIds() const { return tree_ids_; }
  const std::string& mainTreeId() const { return main_tree_id_; }

  struct StartResult
  {
    bool accepted = false;
    uint64_t goal = 0;    ///< its id when accepted
    std::string message;  ///< why not (an unknown tree, a malformed parameter), or "" when accepted
  };
  /// Starts a goal (see the class comment). When no goal runs, the tree is built now, so a
  /// parameter that does not convert to its port's type is rejected here; otherwise that is
  /// found when the goal starts, and it ends ABORTED.
  StartResult start(const std::string& tree_id, const std::vector<std::string>& params);

  /// Cancels goal `goal` with stop-and-recovery; a pending goal ends PREEMPTED at once. False
  /// when the goal is neither running nor pending.
  bool cancel(uint64_t goal, const std::string& reason);
  /// Cancels the running goal and drops the pending one.
  void cancelAll(const std::string& reason);
  /// Halts the running tree at once, without recovery (shutdown), and ends every goal
  /// PREEMPTED (ABORTED when `aborted`).
  void haltNow(const std::string& reason, bool aborted = false);

  /// One root tick of the running goal (tickOnce()); IDLE when no goal runs. Ends the goal when
  /// its root completes, or when its stop with recovery is done.
  NodeStatus tick();

  /// Goals that ended since the last call, in the order they ended.
  std::vector<GoalResult> takeEndedGoals();

  std::optional<uint64_t> activeGoal() const;
  std::optional<uint64_t> pendingGoal() const;
  /// The state of the running or pending goal `goal`; nullopt when it is neither.
  std::optional<GoalState> goalState(uint64_t goal) const;
  /// The tree ID of the running goal ("" when none).
  std::string activeTreeId() const;

  /// Per adaptive task of the running goal's tree, in tree order. Incremented revision on
  /// every change, so a wrapper publishes feedback only when something changed.
  const std::vector<AdaptiveTaskProgress>& progress() const { return progress_; }
  uint64_t progressRevision() const { return progress_revision_; }

  /// The running tree's node statuses by path after the last tick (TreeStateObserver), and a
  /// revision that changes when one of them did; empty when no goal runs.
  const std::vector<TreeStateObserver::NodeState>& treeState() const { return tree_state_; }
  uint64_t treeStateRevision() const { return tree_state_revision_; }

  void setEventListener(std::function<void(const RuntimeEvent&)> listener) { listener_ = std::move(listener); }

  AdaptiveRuntime& runtime() { return *runtime_; }
  const AdaptiveRuntime& runtime() const { return *runtime_; }

  /// The reserved parameter prefix for a known initial task state.
  static constexpr const char* kKnownStatePrefix = "known_state:";

private:
  struct Goal;
  struct Param
  {
    std::string key;
    std::string value;
  };

  /// Checks `params` (syntax, known-state tasks and values); "" or what is wrong.
  std::string parseParams(const std::vector<std::string>& params, std::vector<Param>& blackboard,
                          std::vector<std::pair<std::string, double>>& known_states) const;
  /// Builds the goal's tree and writes its parameters; "" or why it cannot start.
  std::string activate(Goal& goal);
  void activatePending();
  void onEvent(const RuntimeEvent& event);
  AdaptiveTaskProgress* progressOf(const std::string& task);
  void finish(GoalState state, const std::string& reason);
  /// ": node '…' (ID) at PATH failed: why; …" for each node that says why it failed
  /// (ReportsFailureReason) and failed in the last tick, each also a NODE_FAILED event; "" when
  /// none did.
  std::string explainFailedNodes();
  /// An event of the executor's own about `node` (no task), through onEvent().
  void emitExecutorEvent(RuntimeEvent::Type type, const std::string& node, const std::string& reason);
  void failClosed(const std::string& what);
  void takeTreeState();
  void endPendingGoal(const std::string& reason, GoalState state = GoalState::PREEMPTED);
  /// Reports a goal that never ran (replaced, cancelled while pending, could not start).
  void endUnstarted(const Goal& goal, GoalState state, const std::string& reason);

  std::shared_ptr<AdaptiveRuntime> runtime_;
  std::shared_ptr<NodeFactory> factory_;
  std::shared_ptr<const ResourceRegistry> resources_;
  std::vector<std::string> tree_ids_;
  std::string main_tree_id_;
  std::string document_name_;

  uint64_t next_goal_ = 1;
  std::unique_ptr<Goal> active_;
  std::unique_ptr<Goal> pending_;
  std::vector<GoalResult> ended_;

  std::vector<AdaptiveTaskProgress> progress_;
  uint64_t progress_revision_ = 0;
  std::vector<TreeStateObserver::NodeState> tree_state_;
  uint64_t tree_state_revision_ = 0;
  std::function<void(const RuntimeEvent&)> listener_;
};

}  // namespace adaptive_bt
