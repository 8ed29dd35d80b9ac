#include "task_recovery_node.h"

namespace adaptive_bt::runtime
{
TaskRecoveryNode::TaskRecoveryNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run)
    : DecoratorNode(name, config), run_(std::move(run))
{
}

PortsList TaskRecoveryNode::providedPorts()
{
  return { InputPort<std::string>("task", "the adaptive task (written literally)") };
}

NodeStatus TaskRecoveryNode::tick()
{
  setStatus(NodeStatus::RUNNING);
  return child_node_->executeTick();
}

}  // namespace adaptive_bt::runtime
