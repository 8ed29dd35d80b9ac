#include "check_condition_node.h"

namespace adaptive_bt::runtime
{
CheckConditionNode::CheckConditionNode(const std::string& name, const NodeConfig& config,
                                       std::shared_ptr<TaskRun> run, NamedCondition condition)
    : ConditionNode(name, config), run_(std::move(run)), condition_(std::move(condition))
{
}

PortsList CheckConditionNode::providedPorts()
{
  return { InputPort<std::string>("task", "the adaptive task checking it (written literally)"),
           InputPort<std::string>("condition", "condition instance name (written literally)") };
}

NodeStatus CheckConditionNode::tick()
{
  return run_->check(condition_, secondsOf(*this)) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

}  // namespace adaptive_bt::runtime
