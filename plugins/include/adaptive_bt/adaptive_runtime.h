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

/// One attempt as reported (the record without its samples, plus its accounting).
struct AttemptReport
{
  AttemptRecord record;  ///< samples are not kept here; they are in the store
  size_t sample_count = 0;
  /// Counted against max_attempts; decided when the attempt ends, or for a STRATEGY_SWITCH
  /// cause when the next strategy is selected (or the task ends).
  bool counted = false;
  bool counted_decided = false;
};

/// The outcome of one run (trial) of an adaptive task.
struct TaskReport
{
  std::string task;
  int64_t trial_id = 0;
  bool running = false;
  bool success = false;
  int counted_attempts = 0;
  std::string exit_reason;  ///< why it failed ("" on success)
  double start_s = 0.0;
  double end_s = 0.0;
  /// Largest |effort| / safe limit of the active strategy seen on any joint while it ran.
  double max_effort_ratio = 0.0;
  std::vector<AttemptReport> attempts;
};

/// What the runtime tells an operator (logged, published by the executor).
struct RuntimeEvent
{
  enum class Type
  {
    TASK_STARTED,
    STRATEGY_SELECTED,
    SELECTION_FAILED,
    ATTEMPT_ENDED,
    TASK_ENDED,
  };
  Type type = Type::TASK_STARTED;
  std::string task;
  double time_s = 0.0;
  int attempt_index = 0;
  int counted_attempts = 0;
  Selection selection;    ///< STRATEGY_SELECTED, SELECTION_FAILED
  AttemptReport attempt;  ///< ATTEMPT_ENDED
  bool success = false;   ///< TASK_ENDED
  std::string reason;

  /// One line of JSON.
  std::string toJson() const;
};

const char* toStr(RuntimeEvent::Type type);

/// The adaptive-BT layer: holds plugin instances, expands `<AdaptiveTask>` elements into
/// engine nodes (ARCHITECTURE §4), and runs the attempt accounting and recording.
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
/// Node types it registers (a BT.CPP user registers them like any custom node):
/// AttemptLoop, SelectStrategy, CheckCondition, RecordAttemptSample, MarkTaskDone,
/// CheckTaskDone.
///
/// Threading: everything runs on the thread that builds and ticks the trees.
class AdaptiveRuntime
{
public:
  AdaptiveRuntime(std::shared_ptr<const ResourceRegistry> resources, std::shared_ptr<const PluginCatalog> catalog,
                  std::shared_ptr<ExperienceStore> store);
  ~AdaptiveRuntime();
  AdaptiveRuntime(const AdaptiveRuntime&) = delete;
  AdaptiveRuntime& operator=(const AdaptiveRuntime&) = delete;

  /// Registers the expander and the node types into `factory`, which must outlive nothing
  /// more than this runtime's trees (strategies register their nodes into it at load).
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

  /// The report of the latest (or running) trial of `task`, or nullptr if it never ran.
  const TaskReport* report(const std::string& task) const;
  std::vector<std::string> taskNames() const;
  ExperienceStore* store() const;

  struct Impl;

private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace adaptive_bt
