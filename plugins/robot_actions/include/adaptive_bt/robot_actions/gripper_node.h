#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "adaptive_bt/reports_failure_reason.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::robot_actions
{
/// Opens or closes the gripper (GripperControl), registered as `adaptive_bt.OpenGripper` and
/// `adaptive_bt.CloseGripper`. Says why it failed (ReportsFailureReason).
/// - onStart: commands the gripper with `max_effort_nm`; FAILURE at once when the command is
///   not taken (under ROS: "the gripper refused the command: the gripper action NAME is not
///   connected ...").
/// - onRunning: FAILURE with the hardware's words when it ended the command otherwise than
///   succeeded (GripperControl::lastCommandFailure()). The jaws count as settled once their
///   position has not moved for `settle_s` of the tree's clock (0.1 s covers the hardware
///   nodelet's 25 still periods after which its action reports whether something is held).
///   Then SUCCESS, or FAILURE when closing with `expect_grasp` and nothing is held. FAILURE
///   when the jaws have not settled after `timeout_s`.
/// - onHalted: nothing to stop (the gripper has no stop); the last command completes.
class GripperNode : public StatefulActionNode, public ReportsFailureReason
{
public:
  GripperNode(const std::string& name, const NodeConfig& config, std::shared_ptr<GripperControl> gripper, bool close);
  static PortsList providedPorts(bool close);

protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override {}

private:
  double nowS() const;

  std::shared_ptr<GripperControl> gripper_;
  bool close_;
  bool expect_grasp_ = true;
  double settle_s_ = 0.1;
  double started_s_ = 0.0;
  double timeout_s_ = 3.0;
  double last_position_rad_ = 0.0;
  double still_since_s_ = 0.0;
};

}  // namespace adaptive_bt::robot_actions
