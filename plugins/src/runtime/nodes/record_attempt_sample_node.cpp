#include "record_attempt_sample_node.h"

namespace adaptive_bt::runtime
{
RecordAttemptSampleNode::RecordAttemptSampleNode(const std::string& name, const NodeConfig& config,
                                                 std::shared_ptr<TaskRun> run)
    : ConditionNode(name, config), run_(std::move(run))
{
}

PortsList RecordAttemptSampleNode::providedPorts()
{
  return { InputPort<std::string>("task", "the adaptive task (written literally)") };
}

NodeStatus RecordAttemptSampleNode::tick()
{
  run_->sample(secondsOf(*this));
  return run_->mustEndAttempt() ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
}

}  // namespace adaptive_bt::runtime
