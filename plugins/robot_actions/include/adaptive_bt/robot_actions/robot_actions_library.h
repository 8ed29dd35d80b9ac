#pragma once

#include "adaptive_bt/node_library.h"

namespace adaptive_bt::robot_actions
{
/// Generic robot actions on the robot interfaces, for the setup, exit and recovery subtrees of
/// adaptive tasks and for whole task trees (`adaptive_bt/RobotActionsLibrary`). They run the
/// same in lockstep and under the ROS executor: they see only ArmMotion, GripperControl and
/// BaseMotion from the host's ResourceRegistry.
///
/// | node | kind | ports |
/// |---|---|---|
/// | `adaptive_bt.MoveArmToJoints` | action (halting cancels the motion) | `positions` (rad, `a;b;...` in
/// ArmMotion::jointNames() order), `duration_s` or `speed_rad_s` (default 0.5: the largest joint move at that speed, at
/// least 0.2 s) | | `adaptive_bt.OpenGripper`, `adaptive_bt.CloseGripper` | action | `max_effort_nm` (10), `settle_s`
/// (0.1), `timeout_s` (3); Close: `expect_grasp` (true: FAILURE when nothing is held) | | `adaptive_bt.WalkBaseTo` |
/// action (halting stops the base) | `x_m`, `y_m`, `yaw_rad` in the world frame | | `adaptive_bt.StopArm` | synchronous
/// action | — (cancels the arm's motion; always SUCCESS) | | `adaptive_bt.IsGrasping` | condition | — |
///
/// A node whose interface the host does not provide is still registered, so a tree that does
/// not use it loads; a tree that does fails at load, naming the node and the missing type. A
/// malformed goal (positions of the wrong length, a motion the arm refuses) throws with the
/// reason (the engine adds the node's path); a motion the robot stops (an overload, a lost heartbeat) is FAILURE.
class RobotActionsLibrary : public NodeLibrary
{
protected:
  void onRegisterNodes(NodeFactory& factory, const ResourceRegistry& resources) override;
};

}  // namespace adaptive_bt::robot_actions
