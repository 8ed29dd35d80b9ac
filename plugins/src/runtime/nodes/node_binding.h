#pragma once

// Private to the runtime: what the adaptive task's nodes share — reading the clock and finding,
// once at build time, the task a node belongs to.

#include <memory>
#include <string>

#include "adaptive_bt/core/tree_node.h"
#include "../task_run.h"

namespace adaptive_bt::runtime
{
/// The tree clock's time in seconds (0 outside a tree).
double secondsOf(const TreeNode& node);

/// The literal value of `port` as written in the node's XML. Throws RuntimeError, naming the
/// node, when it is missing or a blackboard reference: the adaptive task's nodes are bound to
/// their task when built, so the task's name cannot change at run time.
std::string literalPort(const NodeConfig& config, const std::string& node_id, const std::string& port);

/// Finds the run of the task named by the node's `task` port (created by loading its
/// <AdaptiveTask>). Throws RuntimeError when no such task was loaded.
using TaskLookup = std::function<std::shared_ptr<TaskRun>(const std::string& task)>;

}  // namespace adaptive_bt::runtime
