#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "node_binding.h"

namespace adaptive_bt::runtime
{
/// CheckTaskDone(task): SUCCESS if the task conditions succeeded during this attempt (the
/// latch of MarkTaskDone, not a re-evaluation), or if the task has no task conditions (it is
/// complete when its strategy succeeds). FAILURE: the strategy finished its bounded motion
/// before the task was done, a re-attempt that does not count.
class CheckTaskDoneNode : public ConditionNode
{
public:
  CheckTaskDoneNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run);
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;

private:
  std::shared_ptr<TaskRun> run_;
};

}  // namespace adaptive_bt::runtime
