#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "node_binding.h"

namespace adaptive_bt::runtime
{
/// RecordAttemptSample(task): the first check of the strategy conditions. Records one sample
/// of the running attempt (joint efforts and task state) per new joint reading. SUCCESS,
/// except when the attempt must end at once (a task condition threw, so nobody can tell
/// whether the task is done): FAILURE, which halts the strategy in the same tick.
class RecordAttemptSampleNode : public ConditionNode
{
public:
  RecordAttemptSampleNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run);
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;

private:
  std::shared_ptr<TaskRun> run_;
};

}  // namespace adaptive_bt::runtime
