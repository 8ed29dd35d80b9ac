#pragma once
// Private to the strategies library: the setup of a JointTwistStrategy attempt.

#include <string>
#include <vector>

#include "adaptive_bt/core/tree_node.h"
#include "adaptive_bt/motion_planner.h"
#include "adaptive_bt/perception.h"
#include "gripper_settle.h"

namespace adaptive_bt::strategies
{
class JointTwistStrategy;

/// Finds the device's handle with perception, plans the approach to a pre-grasp pose in
/// front of the hub and the straight grasp onto it with the planner, moves, and closes the
/// gripper with the handle's bar between the jaws. SUCCESS at once when the gripper already
/// holds something (a later attempt of the same trial, or a host that grasped for it).
///
/// The tool points along the device's −z (into the valve), the bar along the tool's y (the
/// jaws close along its z). Both ways round grip a T-bar; both approaches are planned and the
/// one that leaves the twisting joint the most room is taken. FAILURE (the attempt fails)
/// when the device is not found well enough, no approach is found, or the gripper closes on
/// nothing; each failure notes its reason (Strategy::noteFailure).
class HeadOnGraspNode : public StatefulActionNode
{
public:
  HeadOnGraspNode(const std::string& name, const NodeConfig& config, JointTwistStrategy* owner);
  static PortsList providedPorts() { return {}; }

protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override;

private:
  enum class Phase
  {
    OPENING,
    PLANNING_VIEW,
    VIEWING,
    PERCEIVING,
    PLANNING_APPROACH,
    APPROACHING,
    PLANNING_GRASP,
    GRASPING,
    CLOSING,
  };
  struct Candidate
  {
    double bar_sign;  ///< +1: tool y along the perceived bar direction, −1: against it
    MotionPlan plan;
    double room_rad = -1.0;  ///< room left for the twisting joint at the pre-grasp pose
  };

  NodeStatus fail(const std::string& why);
  NodeStatus startPerceiving();
  NodeStatus requestApproachPlan();
  NodeStatus startBestApproach();
  Eigen::Isometry3d graspPose(double bar_sign) const;

  JointTwistStrategy* owner_;
  Phase phase_ = Phase::OPENING;
  DeviceObservation observation_;
  std::vector<Candidate> candidates_;
  size_t planning_ = 0;  ///< index into candidates_ being planned
  std::string plan_failures_;
  GripperSettle settle_;
  bool leaving_grasp_ = false;  ///< this attempt let go of another strategy's grasp first
};

}  // namespace adaptive_bt::strategies
