#pragma once

#include <string>
#include <vector>

#include "adaptive_bt/experience/attempt_record.h"
#include "adaptive_bt/strategy_selector.h"

namespace adaptive_bt
{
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
    PLUGIN_ERROR,    ///< a plugin threw (or an estimator gave a non-finite state): `plugin`, `reason`
    STOP_REQUESTED,  ///< requestStop(): the strategy is halted, the recovery runs
    /// The TaskExecutor's: a node that says why it failed (ReportsFailureReason) failed in the
    /// tick that ended the goal: `plugin` names the node, `reason` is why.
    NODE_FAILED,
  };
  Type type = Type::TASK_STARTED;
  std::string task;
  double time_s = 0.0;
  int attempt_index = 0;
  int counted_attempts = 0;
  Selection selection;    ///< STRATEGY_SELECTED, SELECTION_FAILED
  AttemptReport attempt;  ///< ATTEMPT_ENDED
  bool success = false;   ///< TASK_ENDED
  std::string plugin;     ///< PLUGIN_ERROR: "strategy 'low_torque' (pkg/Type)"; NODE_FAILED: the node
  std::string reason;

  /// One line of JSON (runtime_event_json.cpp).
  std::string toJson() const;
};

const char* toStr(RuntimeEvent::Type type);

}  // namespace adaptive_bt
