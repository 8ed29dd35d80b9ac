#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "node_binding.h"

namespace adaptive_bt::runtime
{
/// TaskRecovery(task): the recovery subtree of an adaptive task. Ticks its child and returns
/// its status (under the expansion's ForceFailure). It marks the recovery so the task's
/// AttemptLoop can also run it after a stop request, outside the normal attempt.
class TaskRecoveryNode : public DecoratorNode
{
public:
  TaskRecoveryNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run);
  static PortsList providedPorts();
  const TaskRun* taskRun() const { return run_.get(); }

protected:
  NodeStatus tick() override;

private:
  std::shared_ptr<TaskRun> run_;
};

}  // namespace adaptive_bt::runtime
