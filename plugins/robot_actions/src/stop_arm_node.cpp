#include "adaptive_bt/robot_actions/stop_arm_node.h"

namespace adaptive_bt::robot_actions
{
StopArmNode::StopArmNode(const std::string& name, const NodeConfig& config, std::shared_ptr<ArmMotion> arm)
    : SyncActionNode(name, config), arm_(std::move(arm))
{
}

NodeStatus StopArmNode::tick()
{
  arm_->cancel();
  return NodeStatus::SUCCESS;
}

}  // namespace adaptive_bt::robot_actions
