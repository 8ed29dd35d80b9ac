#include "check_task_done_node.h"

namespace adaptive_bt::runtime
{
CheckTaskDoneNode::CheckTaskDoneNode(const std::string& name, const NodeConfig& config,
                                     std::shared_ptr<TaskRun> run)
    : ConditionNode(name, config), run_(std::move(run))
{
}

PortsList CheckTaskDoneNode::providedPorts()
{
  return { InputPort<std::string>("task", "the adaptive task (written literally)") };
}

NodeStatus CheckTaskDoneNode::tick()
{
  return run_->checkDone() ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

}  // namespace adaptive_bt::runtime
