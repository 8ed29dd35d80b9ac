#include "mark_task_done_node.h"

namespace adaptive_bt::runtime
{
MarkTaskDoneNode::MarkTaskDoneNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run)
    : SyncActionNode(name, config), run_(std::move(run))
{
}

PortsList MarkTaskDoneNode::providedPorts()
{
  return { InputPort<std::string>("task", "the adaptive task (written literally)") };
}

NodeStatus MarkTaskDoneNode::tick()
{
  run_->markDone();
  return NodeStatus::SUCCESS;
}

}  // namespace adaptive_bt::runtime
