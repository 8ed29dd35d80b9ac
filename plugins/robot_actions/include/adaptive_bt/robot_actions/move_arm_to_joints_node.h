#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "adaptive_bt/reports_failure_reason.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::robot_actions
{
/// Moves the arm to a joint configuration in one segment (ArmMotion). Says why it failed
/// (ReportsFailureReason).
/// - onStart: checks the target (one position per arm joint, finite) and starts the motion;
///   the arm's refusal throws with the reason (the engine names the node).
/// - onRunning: SUCCESS when the motion succeeded; FAILURE when the robot stopped it (the
///   reason carries its message: under ROS the arm action's error_string, or its goal status
///   and text) or it was cancelled elsewhere; RUNNING while it moves.
/// - onHalted: cancels the motion (the arm stops where it is).
class MoveArmToJointsNode : public StatefulActionNode, public ReportsFailureReason
{
public:
  MoveArmToJointsNode(const std::string& name, const NodeConfig& config, std::shared_ptr<ArmMotion> arm);
  static PortsList providedPorts();

protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override;

private:
  std::shared_ptr<ArmMotion> arm_;
};

}  // namespace adaptive_bt::robot_actions
