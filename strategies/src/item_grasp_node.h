#pragma once
// Private to the strategies library: the subtree of an ItemGraspStrategy attempt.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "adaptive_bt/core/tree_node.h"
#include "effort_averager.h"
#include "gripper_settle.h"

namespace adaptive_bt::strategies
{
class ItemGraspStrategy;

/// Moves to the strategy's viewing pose, perceives the item named by the `item` port, plans the approach and the
/// straight grasp, records the `pre_lift` snapshot with the gripper open, closes with a rising effort up to the item's
/// safe grip, then holds (RUNNING) for the task's firm-grip condition. FAILURE, with its reason noted
/// (Strategy::noteFailure), when the item is unknown or not found, no approach is planned, a motion does not arrive,
/// the jaws close on nothing, or the grip is not judged firm within the hold timeout.
class ItemGraspNode : public StatefulActionNode
{
public:
  ItemGraspNode(const std::string& name, const NodeConfig& config, ItemGraspStrategy* owner);
  static PortsList providedPorts();

protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override;

private:
  enum class Phase
  {
    OPENING,
    PLANNING_VIEW,
    MOVING_TO_VIEW,
    PERCEIVING,
    PLANNING_APPROACH,
    APPROACHING,
    SETTLING,
    WEIGHING_EMPTY,
    PLANNING_GRASP,
    GRASPING,
    CLOSING,
    HOLDING,
  };

  NodeStatus fail(const std::string& why);
  NodeStatus startHolding();
  /// RUNNING while the motion runs, SUCCESS when it arrived, FAILURE (noted) otherwise.
  NodeStatus followMotion(const std::string& what);

  ItemGraspStrategy* owner_;
  Phase phase_ = Phase::OPENING;
  Eigen::Isometry3d grasp_pose_ = Eigen::Isometry3d::Identity();
  EffortAverager averager_;
  GripperSettle settle_;
  double phase_start_s_ = 0.0;
  double commanded_effort_nm_ = 0.0;
};

}  // namespace adaptive_bt::strategies
