#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "node_binding.h"

namespace adaptive_bt::runtime
{
/// MarkTaskDone(task): latches that the task conditions succeeded during this attempt (read
/// by CheckTaskDone after the exit, when an effort signature may no longer hold). SUCCESS.
class MarkTaskDoneNode : public SyncActionNode
{
public:
  MarkTaskDoneNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run);
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;

private:
  std::shared_ptr<TaskRun> run_;
};

}  // namespace adaptive_bt::runtime
