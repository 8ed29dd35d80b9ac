#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "node_binding.h"

namespace adaptive_bt::runtime
{
/// CheckCondition(task, condition): checks one condition instance, bound when the tree is
/// built. Task conditions: SUCCESS = the task is done. Strategy conditions: SUCCESS = no
/// violation, FAILURE = violated (the monitor halts the strategy in the same tick). A
/// condition that throws fails closed (TaskRun::check).
class CheckConditionNode : public ConditionNode
{
public:
  CheckConditionNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run,
                     NamedCondition condition);
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;

private:
  std::shared_ptr<TaskRun> run_;
  NamedCondition condition_;
};

}  // namespace adaptive_bt::runtime
