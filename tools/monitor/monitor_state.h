#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace adaptive_bt::monitor
{
/// One node of the running tree (from ~tree_state): its path (parents before children, parts
/// separated by '/') and its status name (IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED).
struct MonitorNode
{
  std::string path;
  std::string status;
};

/// One limited joint of the running strategy (from ~status).
struct MonitorHeadroom
{
  std::string joint;
  double effort_nm = 0.0;  ///< NaN when the reading lacks the joint
  double limit_nm = 0.0;
};

/// One adaptive task of the running goal (from ~status).
struct MonitorTask
{
  std::string task;
  bool running = false;
  int attempt = 0;  ///< 1-based; 0 before the first
  int counted_attempts = 0;
  std::string strategy;
  std::string explanation;
  std::string ended_by;       ///< the condition that ended the last attempt
  std::string ended_outcome;  ///< how the last attempt ended
  std::vector<MonitorHeadroom> headroom;
};

/// One ended attempt (from ~events, attempt_ended).
struct MonitorAttempt
{
  std::string task;
  int attempt = 0;  ///< 1-based
  std::string strategy;
  std::string outcome;
  std::string ended_by;
  double duration_s = 0.0;
  std::string counted;  ///< "yes", "no" or "undecided"
};

/// Everything bt_monitor shows: what the executor's topics said last.
struct MonitorState
{
  std::string executor;  ///< the executor's namespace, e.g. /executor
  std::string tree;
  std::string goal_id;
  bool has_tree_state = false;
  bool has_status = false;
  std::vector<MonitorNode> nodes;
  std::vector<MonitorTask> tasks;
  /// Oldest first, bounded by kMaxAttempts; only those that ended while bt_monitor listened
  /// (events are not latched: the store and the report have them all).
  std::deque<MonitorAttempt> attempts;
  std::string last_event;  ///< the latest event in words (a task's end, a plugin error)
  static constexpr size_t kMaxAttempts = 200;
};

}  // namespace adaptive_bt::monitor
