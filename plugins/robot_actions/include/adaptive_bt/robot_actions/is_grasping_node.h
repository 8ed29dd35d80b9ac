#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::robot_actions
{
/// SUCCESS while the gripper holds something (GripperControl::isGrasping()), e.g. to skip an
/// approach in a setup when the device is still held after a strategy switch.
class IsGraspingNode : public ConditionNode
{
public:
  IsGraspingNode(const std::string& name, const NodeConfig& config, std::shared_ptr<GripperControl> gripper);
  static PortsList providedPorts() { return {}; }

protected:
  NodeStatus tick() override;

private:
  std::shared_ptr<GripperControl> gripper_;
};

}  // namespace adaptive_bt::robot_actions
