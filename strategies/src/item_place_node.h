#pragma once
// Private to the strategies library: the subtree of an ItemPlaceStrategy attempt.

#include <Eigen/Geometry>
#include <string>

#include "adaptive_bt/core/tree_node.h"
#include "gripper_settle.h"

namespace adaptive_bt::strategies
{
class ItemPlaceStrategy;

/// Carries the held item over the next drop point at the speed factor of its `speed_factor`
/// port (the selected parameter), lowers it, opens the gripper and retracts. FAILURE, with the
/// reason noted, when nothing is held, a plan fails or a motion does not arrive.
class ItemPlaceNode : public StatefulActionNode
{
public:
  ItemPlaceNode(const std::string& name, const NodeConfig& config, ItemPlaceStrategy* owner);
  static PortsList providedPorts();

protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override;

private:
  enum class Phase
  {
    PLANNING_TRANSFER,
    TRANSFERRING,
    PLANNING_LOWER,
    LOWERING,
    RELEASING,
    PLANNING_RETRACT,
    RETRACTING,
  };

  NodeStatus fail(const std::string& why);
  /// Starts the planner's result, or fails naming `what`.
  NodeStatus startPlanned(const std::string& what, Phase next);

  ItemPlaceStrategy* owner_;
  Phase phase_ = Phase::PLANNING_TRANSFER;
  double speed_factor_ = 0.0;
  Eigen::Isometry3d drop_pose_ = Eigen::Isometry3d::Identity();
  GripperSettle settle_;
};

}  // namespace adaptive_bt::strategies
