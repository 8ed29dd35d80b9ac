#pragma once

// Private to the runtime: what one adaptive task is (its definition, resolved to plugin
// instances) and its run state, which the task's nodes are bound to when they are built.

#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/joint_index_map.h"
#include "adaptive_bt/runtime/adaptive_task_spec.h"
#include "adaptive_bt/runtime/attempt_ledger.h"

namespace adaptive_bt::runtime
{
/// What every task of one runtime shares.
struct RuntimeContext
{
  std::shared_ptr<const ResourceRegistry> resources;
  std::shared_ptr<const PluginCatalog> catalog;
  std::shared_ptr<ExperienceStore> store;
  RuntimeOptions options;
  std::function<void(const RuntimeEvent&)> sink;
  std::map<std::string, std::optional<double>> known_initial;
  /// Looked up once: the sensors sampling reads and the arm a failing strategy is stopped on.
  const JointStateSource* joints = nullptr;
  ArmMotion* arm = nullptr;

  /// Hands an event to the host's sink. A sink that throws (a publisher at shutdown, say)
  /// must not leave a task half-updated or escape the tick: the event is dropped, with a
  /// line on stderr (there is nobody else to tell).
  void emit(const RuntimeEvent& event) const noexcept
  {
    if (!sink)
      return;
    try
    {
      sink(event);
    }
    catch (const std::exception& ex)
    {
      std::fprintf(stderr, "adaptive_bt: the runtime event sink threw on a %s event of task '%s': %s\n",
                   toStr(event.type), event.task.c_str(), ex.what());
    }
    catch (...)
    {
      std::fprintf(stderr, "adaptive_bt: the runtime event sink threw on a %s event of task '%s'\n", toStr(event.type),
                   event.task.c_str());
    }
  }
};

struct NamedCondition
{
  std::string name;
  std::shared_ptr<Condition> condition;
  /// condition->kind(), asked once when the node is built (not on every check).
  ConditionKind kind = ConditionKind::STRATEGY;
};

/// A task resolved to its plugin instances (the result of loading an <AdaptiveTask>).
struct TaskDefinition
{
  AdaptiveTaskSpec spec;
  std::vector<std::string> strategy_names;
  std::vector<std::shared_ptr<Strategy>> strategies;
  std::string selector_name;
  std::shared_ptr<StrategySelector> selector;
  std::string estimator_name;
  std::shared_ptr<TaskStateEstimator> estimator;  ///< may be null: the task is one unit of work
  /// The joints whose efforts are recorded: every joint a strategy limits, first-seen order.
  std::vector<std::string> joint_names;

  int strategyIndex(const std::string& name) const;
};

/// The run state of one task, shared by its nodes (bound when built) and the runtime facade.
/// All of it runs on the tick thread. Every call into a plugin is guarded: an exception (or a
/// non-finite estimate) becomes a PLUGIN_ERROR event and the documented fail-closed outcome.
class TaskRun
{
public:
  TaskRun(std::string name, std::shared_ptr<RuntimeContext> context);

  const std::string& name() const { return name_; }
  void define(std::shared_ptr<const TaskDefinition> definition) { definition_ = std::move(definition); }
  bool isDefined() const { return definition_ != nullptr; }
  const TaskDefinition& definition() const { return *definition_; }
  /// The definition itself (null when not defined), to restore it when a reload is undone.
  const std::shared_ptr<const TaskDefinition>& sharedDefinition() const { return definition_; }
  const TaskReport& report() const { return report_; }
  bool running() const { return report_.running; }
  /// A trial of this task began at least once (the report means something).
  bool hasStarted() const { return started_; }

  /// A condition node of this task was built: the condition is reset at each attempt start.
  void bindCondition(const NamedCondition& condition);

  //---------------------------------------------------------------------------- AttemptLoop
  void beginTrial(double now_s, int max_attempts);
  /// The loop's child completed. Returns true when the loop must stop (the task ended).
  bool endAttempt(double now_s, bool child_succeeded);
  /// The loop was halted from outside: the attempt in flight is recorded as halted.
  void halted(double now_s);
  bool requestStop(const std::string& reason, double now_s);
  /// Cancels the arm's motion (an exception from cancel() becomes a PLUGIN_ERROR event).
  void stopArm(double now_s);
  bool stopRequested() const { return stop_requested_; }
  /// The loop halted the attempt for a stop: the attempt in flight ends as halted, not counted
  /// (it is written together with the trial's result by endStopped()).
  void attemptHaltedForStop(double now_s);
  /// The recovery after a stop completed (or there was none): the task ends stopped.
  void endStopped(double now_s, bool recovery_succeeded);

  //------------------------------------------------------------- after a sensor fault
  enum class SensorGate
  {
    READY,      ///< no sensor fault pending, or the condition can judge again: attempt on
    WAITING,    ///< the condition that fired still cannot judge: no attempt yet
    TIMED_OUT,  ///< it could not judge for the task's sensor_timeout_s: the task ends failed
  };
  /// Between attempts: after an attempt ended sensor_fault, re-checks the condition that fired
  /// (with the strategy it fired on) until it can judge again (docs/adaptive.md).
  SensorGate awaitSensors(double now_s);
  /// The sensors did not recover in time: the trial ends failed, with no attempt in flight.
  void endSensorTimeout(double now_s);
  /// Forgets a pending sensor wait (the loop was halted or stopped while waiting).
  void clearSensorWait() { sensor_wait_.reset(); }

  //------------------------------------------------------------------------- SelectStrategy
  enum class Selected
  {
    STRATEGY,        ///< an attempt starts with `strategy`
    TASK_ENDS,       ///< nothing feasible or the attempts are used up: the task exits failed
    ATTEMPT_FAILED,  ///< the selector threw: the attempt ends as a counted failure
  };
  Selected select(double now_s, std::string& strategy, double& parameter);

  //---------------------------------------------------------------------------- the monitor
  /// Records a sample when a new joint reading arrived since the last one.
  void sample(double now_s);
  /// True when the attempt must end in this tick: a task condition threw (nobody can tell
  /// whether the task is done) or the strategy's limits could not be read.
  bool mustEndAttempt() const { return end_now_; }
  /// Checks a condition; returns the node's success (task: done; strategy: not violated).
  bool check(const NamedCondition& condition, double now_s);
  void markDone() { task_done_ = true; }
  bool checkDone();
  /// A node of the running strategy threw (or threw while being halted).
  void strategyThrew(const std::string& strategy, const std::string& what, double now_s);

  std::vector<JointHeadroom> headroom() const;

private:
  struct PendingEnd
  {
    bool ends = false;
    bool success = false;
    std::string reason;
  };

  TaskState estimate(double now_s);
  void pluginError(const std::string& plugin, const std::string& what, double now_s);
  void startAttempt(double now_s, int strategy_index, double parameter, const TaskState& state);
  /// Closes the attempt in flight (end state, duration) and its accounting; returns it.
  AttemptReport closeAttempt(double now_s);
  /// Writes an attempt (if any) with every decision not yet written and, when the trial ends,
  /// its result and state offset, in one commit; then updates the report and emits events.
  void commit(double now_s, std::optional<AttemptReport> attempt, const PendingEnd& end);
  void queueDecisions(const std::vector<AttemptLedger::Decision>& decisions);
  ReattemptCause causeOf(const NamedCondition& condition);

  /// What the next attempt waits for after a sensor fault.
  struct SensorWait
  {
    NamedCondition condition;            ///< the condition that fired
    const Strategy* strategy = nullptr;  ///< the strategy it fired on
    double since_s = 0.0;
    std::string reason;  ///< the latest reason it could not judge
  };

  std::string name_;
  std::shared_ptr<RuntimeContext> context_;
  std::shared_ptr<const TaskDefinition> definition_;
  std::vector<NamedCondition> bound_conditions_;

  // The trial.
  bool started_ = false;
  TaskReport report_;
  AttemptLedger ledger_;
  std::vector<AttemptSummary> summaries_;
  std::vector<int64_t> attempt_ids_;  ///< store id per attempt index (0: not stored)
  /// Decided but not written yet: they go with the next commit.
  std::vector<AttemptLedger::Decision> unwritten_decisions_;
  bool aborted_ = false;
  bool stop_requested_ = false;
  std::string stop_reason_;
  std::optional<AttemptReport> stopped_attempt_;
  std::optional<SensorWait> sensor_wait_;
  std::optional<SensorWait> sensor_fault_in_attempt_;  ///< set when a condition fired sensor_fault

  // The attempt in flight.
  bool in_flight_ = false;
  AttemptRecord current_;
  Strategy* current_strategy_ = nullptr;
  double setup_end_s_ = std::numeric_limits<double>::quiet_NaN();  ///< when the strategy's setup ended
  std::vector<JointEffortLimit> current_limits_;
  std::vector<int> current_limit_slots_;  ///< index of each limit's joint in joint_names
  double attempt_start_s_ = 0.0;
  bool task_done_ = false;
  bool condition_fired_ = false;  ///< the outcome is decided (a condition or a plugin error)
  bool strategy_finished_ = false;
  bool end_now_ = false;
  std::set<std::string> conditions_failed_to_reset_;
  bool estimator_error_reported_ = false;
  double last_sample_stamp_s_ = -std::numeric_limits<double>::infinity();
  JointIndexMap sample_index_;
  mutable JointIndexMap headroom_index_;
};

}  // namespace adaptive_bt::runtime
