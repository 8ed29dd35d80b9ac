#include "adaptive_bt/robot_actions/is_grasping_node.h"

namespace adaptive_bt::robot_actions
{
IsGraspingNode::IsGraspingNode(const std::string& name, const NodeConfig& config,
                               std::shared_ptr<GripperControl> gripper)
    : ConditionNode(name, config), gripper_(std::move(gripper))
{
}

NodeStatus IsGraspingNode::tick()
{
  return gripper_->isGrasping() ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

}  // namespace adaptive_bt::robot_actions
