#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "adaptive_bt/reports_failure_reason.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::robot_actions
{
/// Walks the legged base to a planar pose in the world frame (BaseMotion). Says why it failed
/// (ReportsFailureReason).
/// - onStart: starts the walk; a refused goal (not a finite pose, under ROS the base action not
///   connected) throws with the reason.
/// - onRunning: SUCCESS on arrival, FAILURE when the walk failed (the reason carries the base's
///   message: under ROS the action's goal status and text) or was cancelled elsewhere.
/// - onHalted: stops the base where it is.
class WalkBaseNode : public StatefulActionNode, public ReportsFailureReason
{
public:
  WalkBaseNode(const std::string& name, const NodeConfig& config, std::shared_ptr<BaseMotion> base);
  static PortsList providedPorts();

protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override;

private:
  std::shared_ptr<BaseMotion> base_;
};

}  // namespace adaptive_bt::robot_actions
