#include "select_strategy_node.h"

namespace adaptive_bt::runtime
{
SelectStrategyNode::SelectStrategyNode(const std::string& name, const NodeConfig& config,
                                       std::shared_ptr<TaskRun> run)
    : SyncActionNode(name, config), run_(std::move(run))
{
}

PortsList SelectStrategyNode::providedPorts()
{
  return { InputPort<std::string>("task", "the adaptive task (written literally)"),
           OutputPort<std::string>("strategy", "name of the selected strategy"),
           OutputPort<double>("parameter", "its continuous parameter (0 if none)") };
}

NodeStatus SelectStrategyNode::tick()
{
  std::string strategy;
  double parameter = 0.0;
  if (run_->select(secondsOf(*this), strategy, parameter) != TaskRun::Selected::STRATEGY)
    return NodeStatus::FAILURE;
  if (auto r = setOutput("strategy", strategy); !r)
    throw RuntimeError(r.error());
  if (auto r = setOutput("parameter", parameter); !r)
    throw RuntimeError(r.error());
  return NodeStatus::SUCCESS;
}

}  // namespace adaptive_bt::runtime
