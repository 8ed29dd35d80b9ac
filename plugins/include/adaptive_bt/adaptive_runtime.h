#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/experience/experience_store.h"
#include "adaptive_bt/plugin_catalog.h"
#include "adaptive_bt/resource_registry.h"
#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/runtime_event.h"
#include "adaptive_bt/strategy.h"
#include "adaptive_bt/strategy_selector.h"
#include "adaptive_bt/task_state_estimator.h"

namespace adaptive_bt
{
/// Scope of the records written, and what the selector may see.
struct RuntimeOptions
{
  std::string run = "default";
  std::string ablation;
  std::string device_instance = "default";
  uint64_t seed = 0;
  int trial_index = 0;
  /// false: the selector sees only the current trial's data (ablations A and B, "reset
  /// between trials"); true: everything recorded up to now (ablation C, normal operation).
  bool include_earlier_trials = true;
};

/// The outcome of one run (trial) of an adaptive task.
struct TaskReport
{
  std::string task;
  int64_t trial_id = 0;
  bool running = false;
  bool success = false;
  /// Ended by requestStop(): the strategy was halted and the recovery ran.
  bool stopped = false;
  int counted_attempts = 0;
  std::string exit_reason;  ///< why it failed ("" on success)
  double start_s = 0.0;
  double end_s = 0.0;
  /// Largest |effort| / safe limit of the active strategy seen on any joint while it ran.
  double max_effort_ratio = 0.0;
  std::vector<AttemptReport> attempts;
};

/// How close one joint is to the running strategy's safe limit, from the latest reading.
struct JointHeadroom
{
  std::string joint;
  double effort_nm = 0.0;    ///< NaN when the reading lacks the joint
  double limit_nm = 0.0;     ///< the active strategy's safe limit
  double headroom_nm = 0.0;  ///< limit − |effort| (negative: over the limit)
  double ratio = 0.0;        ///< |effort| / limit
};

/// The adaptive-BT layer: holds plugin instances, expands `<AdaptiveTask>` elements into
/// engine nodes (ARCHITECTURE §4), and runs the attempt accounting and recording.
///
/// Loading an `<AdaptiveTask>` goes through a pipeline whose stages are public and tested on
/// their own: parse (runtime/adaptive_task_spec.h), validate (adaptive_task_validation.h),
/// instantiate its plugins all or nothing (a failed load registers nothing, so a corrected
/// reload with the same names works), expand (adaptive_task_expansion.h, a pure function).
/// While it runs, the attempt accounting is an AttemptLedger (runtime/attempt_ledger.h) and
/// every attempt is written to the store in one transaction with its accounting (and, when it
/// ends the trial, the trial's result and state offset).
///
/// The `<AdaptiveTask>` element (usable anywhere a node is, so a task can sit inside a larger
/// tree):
/// \code
///   <AdaptiveTask name="tighten" max_attempts="5" state_window="-0.3;0.3" state_bin_width="0.05">
///     <Selector name="selector" type="adaptive_bt/CostMinimizingSelector"/>
///     <Estimator name="rotation" type="adaptive_bt/ValveRotationEstimator" mode="tighten"/>
///     <Strategy name="low_torque" type="my_pkg/ValveTwist" .../>   <!-- attributes: parameters -->
///     <Strategy name="high_torque" .../>
///     <TaskCondition name="valve_tight" type="..."/>
///     <StrategyCondition name="effort_limit" type="adaptive_bt/EffortLimitCondition"/>
///     <Setup> one node </Setup> <Exit> one node </Exit> <Recovery> one node </Recovery>
///   </AdaptiveTask>
/// \endcode
/// A plugin element without `type` refers to an instance already added in code
/// (addStrategy() ...). `selector="NAME"` / `estimator="NAME"` attributes do the same for the
/// selector and estimator. Setup, Exit and Recovery are optional.
///
/// Node types it registers (a BT.CPP user registers them like any custom node): AttemptLoop,
/// SelectStrategy, CheckCondition, RecordAttemptSample, MarkTaskDone, CheckTaskDone,
/// StrategyGuard, TaskRecovery. Each is bound to its task when the tree is built.
///
/// Plugins that throw never take the process down: the runtime catches the exception where it
/// calls the plugin, emits a PLUGIN_ERROR event naming the plugin and its message, and fails
/// closed (docs/adaptive.md, "When a plugin throws").
///
/// Threading: everything runs on the thread that builds and ticks the trees, including
/// requestStop().
class AdaptiveRuntime
{
public:
  AdaptiveRuntime(std::shared_ptr<const ResourceRegistry> resources, std::shared_ptr<const PluginCatalog> catalog,
                  std::shared_ptr<ExperienceStore> store);
  ~AdaptiveRuntime();
  AdaptiveRuntime(const AdaptiveRuntime&) = delete;
  AdaptiveRuntime& operator=(const AdaptiveRuntime&) = delete;

  /// Registers the expander and the node types into `factory`. Strategies register their
  /// node types into it when a task that uses them loads; the factory must not outlive the
  /// runtime's plugin instances' libraries (keep the runtime alive longer).
  void install(NodeFactory& factory);

  /// Scope and visibility for the trials that start from now on.
  void setOptions(const RuntimeOptions& options);
  const RuntimeOptions& options() const;
  /// An accurate initial task state for the next trial of `task` (e.g. the known rotation
  /// until tight); std::nullopt to clear.
  void setKnownInitialState(const std::string& task, std::optional<double> state);
  void setEventSink(std::function<void(const RuntimeEvent&)> sink);

  /// Plugin instances created in code (an XML element without `type` refers to them).
  void addStrategy(const std::string& name, std::shared_ptr<Strategy> strategy, const std::string& type,
                   const ParameterMap& params);
  void addCondition(const std::string& name, std::shared_ptr<Condition> condition, const std::string& type,
                    const ParameterMap& params);
  void addSelector(const std::string& name, std::shared_ptr<StrategySelector> selector, const std::string& type,
                   const ParameterMap& params);
  void addEstimator(const std::string& name, std::shared_ptr<TaskStateEstimator> estimator, const std::string& type,
                    const ParameterMap& params);

  /// Stops a running task with recovery: in its next tick the running strategy (or the
  /// setup) is halted, so the arm stops; the recovery subtree then runs to completion on the
  /// following ticks; the task ends failed and stopped, the attempt in flight recorded as
  /// halted and not counted. A recovery already running (after a failed attempt) finishes
  /// first. Returns false when the task is not running. A plain halt() of the tree keeps
  /// BehaviorTree.CPP's meaning (everything stops at once, no recovery).
  bool requestStop(const std::string& task, const std::string& reason);
  /// requestStop() on every running task; returns how many were running.
  int requestStopAll(const std::string& reason);

  /// Per-joint headroom of the running strategy of `task` against its safe limits, from the
  /// latest joint reading; empty when no strategy runs or the host has no JointStateSource.
  std::vector<JointHeadroom> headroom(const std::string& task) const;

  /// The report of the latest (or running) trial of `task`, or nullptr if it never ran.
  const TaskReport* report(const std::string& task) const;
  /// Names of the tasks loaded, sorted.
  std::vector<std::string> taskNames() const;
  ExperienceStore* store() const;

private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace adaptive_bt
