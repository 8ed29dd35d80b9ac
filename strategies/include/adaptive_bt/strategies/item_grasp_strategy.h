#pragma once

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/motion_planner.h"
#include "adaptive_bt/perception.h"
#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/strategy.h"

namespace adaptive_bt::strategies
{
/// Grasps a grocery item (the groceries task's grasp, paper §VI): perceives the item by its
/// tags, plans the approach to a pre-grasp pose `approach_offset_m` short of it and the straight
/// grasp, records the arm's efforts with the gripper still open (the `pre_lift` snapshot the
/// ObjectWeightEstimator compares with the one after lifting), then closes the gripper with an
/// effort rising at `grip_ramp_nm_s` up to the item's safe grip: its grip-force limit divided by
/// `grip_safety_factor`, through the jaw lever. It then holds until the task's firm-grip
/// condition (GripperFirmCondition) completes the task, or fails after `hold_timeout_s`.
///
/// The item is read from the `item` port of the subtree (`item`, default `{@item}`: the root
/// blackboard's `item`, which the groceries tree sets for each item of the user's order). Its
/// grip-force limit comes from `grip_limits_n`, the robot's catalogue of the items it packs; an
/// item not in it is not grasped (the attempt fails naming the known ones). Where it grasped
/// the item (the tool centre in the arm's base frame, x;y;z) goes to the `grasp_position` port
/// (default `{@grasp_position}`), from which the place task's LiftAndWeigh lifts.
///
/// Each attempt first moves the arm to `view_q` (planned, at `approach_speed_factor`), a pose
/// from which the wrist camera sees the items' tags, then perceives the item. The grasp is from
/// above, the jaws closing along the horizontal line from the arm's base to the item: its
/// neighbours on the table stand beside the jaws, not between them. When the gripper already holds something (the tree
/// returned to the grasp after a preempted place), the grip is re-asserted at the item's safe effort and nothing moves.
///
/// effortLimits() are the `joints`/`effort_limits_nm` of the tree plus, for the item being
/// grasped, `gripper_joint` at the item's grip-force limit (not the safe grip) through the
/// lever, while the grasp runs: GripperSpikeCondition reads it to tell a spike that would crush
/// a fragile item. The gripper's entry is always there (EffortLimitCondition indexes a
/// strategy's joints once) and infinite between attempts: the grip is per item, so the selector
/// must not rule the grasp of a delicate item out by the grip recorded on a robust one.
///
/// Needs ArmMotion, GripperControl, JointStateSource, DevicePerception, MotionPlanner and
/// EffortSnapshots.
/// \code
///   item: "{@item}"              the item's name (a blackboard reference or a literal)
///   grasp_position: "{@grasp_position}"   output: where the tool grasped it
///   view_q: "q1;...;q6"          required: where the camera sees the items (ArmMotion order)
///   grip_limits_n: "orange:30;juice_box:80"   item:limit (N) pairs, ';'-separated
///   grip_safety_factor: 2        the safe grip is the limit / this factor
///   jaw_lever_m: 0.055           gripper torque -> fingertip force (the Z1 gripper's)
///   grip_ramp_nm_s: 2.0          how fast the closing effort rises
///   grip_ramp_start_nm: 0.1      the closing effort it starts from
///   gripper_joint: jointGripper  the gripper's name in the joint state
///   approach_offset_m: 0.08
///   approach_speed_factor: 0.2   of the joint velocity limits
///   grasp_speed_m_s: 0.03
///   min_perception_quality: 0.2
///   pre_lift_snapshot: pre_lift
///   snapshot_readings: 10        readings averaged into a snapshot
///   settle_s: 0.2                still time at the pre-grasp pose before weighing
///   hold_timeout_s: 2.0
///   (plus the standard Strategy parameters: joints, effort_limits_nm, nominal_*)
/// \endcode
class ItemGraspStrategy : public Strategy
{
public:
  std::string subtreeXml() const override;
  const std::vector<JointEffortLimit>& effortLimits() const override { return current_limits_; }

  /// Sets the item being grasped (its grip limit enters effortLimits()); false when the
  /// catalogue does not know it.
  bool selectItem(const std::string& item);
  /// Ends the item's grip limit (the attempt is over).
  void clearItemLimit() { current_limits_.back().limit_nm = std::numeric_limits<double>::infinity(); }
  const std::string& item() const { return item_; }
  /// The item's grip-force limit (N) and the effort the grasp closes with (N·m).
  double gripLimitN() const { return grip_limit_n_; }
  double safeGripEffortNm() const { return grip_limit_n_ / grip_safety_factor_ * jaw_lever_m_; }
  std::string knownItems() const;

  ArmMotion& arm() const { return *arm_; }
  GripperControl& gripper() const { return *gripper_; }
  const JointStateSource& joints() const { return *joints_; }
  DevicePerception& perception() const { return *perception_; }
  MotionPlanner& planner() const { return *planner_; }
  EffortSnapshots& snapshots() const { return *snapshots_; }

  double gripRampNmS() const { return grip_ramp_nm_s_; }
  double gripRampStartNm() const { return grip_ramp_start_nm_; }
  double approachOffsetM() const { return approach_offset_m_; }
  double approachSpeedFactor() const { return approach_speed_factor_; }
  double graspSpeedMS() const { return grasp_speed_m_s_; }
  double minPerceptionQuality() const { return min_perception_quality_; }
  const std::string& preLiftSnapshot() const { return pre_lift_snapshot_; }
  int snapshotReadings() const { return snapshot_readings_; }
  double holdTimeoutS() const { return hold_timeout_s_; }
  double settleS() const { return settle_s_; }
  const std::vector<double>& viewQ() const { return view_q_; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  void onRegisterNodes(NodeFactory& factory) override;

private:
  std::shared_ptr<ArmMotion> arm_;
  std::shared_ptr<GripperControl> gripper_;
  std::shared_ptr<JointStateSource> joints_;
  std::shared_ptr<DevicePerception> perception_;
  std::shared_ptr<MotionPlanner> planner_;
  std::shared_ptr<EffortSnapshots> snapshots_;
  std::map<std::string, double> grip_limits_n_;
  std::vector<JointEffortLimit> current_limits_;
  std::string item_port_ = "{@item}";
  std::string grasp_position_port_ = "{@grasp_position}";
  std::string item_;
  std::vector<double> view_q_;
  std::string gripper_joint_ = "jointGripper";
  double grip_limit_n_ = 0.0;
  double grip_safety_factor_ = 2.0;
  double jaw_lever_m_ = 0.055;
  double grip_ramp_nm_s_ = 2.0;
  double grip_ramp_start_nm_ = 0.1;
  double approach_offset_m_ = 0.08;
  double approach_speed_factor_ = 0.2;
  double grasp_speed_m_s_ = 0.03;
  double min_perception_quality_ = 0.2;
  std::string pre_lift_snapshot_ = "pre_lift";
  int snapshot_readings_ = 10;
  double hold_timeout_s_ = 2.0;
  double settle_s_ = 0.2;
};

}  // namespace adaptive_bt::strategies
