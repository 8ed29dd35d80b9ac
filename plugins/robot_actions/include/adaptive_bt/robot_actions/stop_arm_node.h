#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::robot_actions
{
/// Stops whatever the arm is doing (ArmMotion::cancel()) and returns SUCCESS: the first step
/// of a recovery that must not wait for a motion it did not start.
class StopArmNode : public SyncActionNode
{
public:
  StopArmNode(const std::string& name, const NodeConfig& config, std::shared_ptr<ArmMotion> arm);
  static PortsList providedPorts() { return {}; }

protected:
  NodeStatus tick() override;

private:
  std::shared_ptr<ArmMotion> arm_;
};

}  // namespace adaptive_bt::robot_actions
