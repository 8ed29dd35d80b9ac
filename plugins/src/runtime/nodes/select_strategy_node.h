#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "node_binding.h"

namespace adaptive_bt::runtime
{
/// SelectStrategy(task, strategy, parameter): asks the task's selector for the next attempt's
/// strategy and writes its name and parameter. SUCCESS: an attempt starts. FAILURE: nothing
/// is feasible or the counted attempts are used up (the task exits failed), or the selector
/// threw (the attempt ends as a counted failure and the loop goes on).
class SelectStrategyNode : public SyncActionNode
{
public:
  SelectStrategyNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run);
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;

private:
  std::shared_ptr<TaskRun> run_;
};

}  // namespace adaptive_bt::runtime
