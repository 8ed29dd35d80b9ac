#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/motion_planner.h"
#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/strategy.h"

namespace adaptive_bt::strategies
{
/// Places a held grocery item in the basket at a speed factor `a` the selector chooses (the
/// groceries task's continuous set of place strategies, paper §VI and the appendix): a
/// collision-free move to `carry_height_m` above the drop point at `a` × `max_speed_factor` of
/// the joint velocity limits, a straight descent at `a` × `max_linear_speed_m_s`, the gripper
/// opened, and a straight retract up by `carry_height_m`. The selector's `a` is the subtree's
/// `parameter` (ParameterRange: `parameter_min` is a_L, `parameter_max` the largest).
///
/// It also brings the place task's weighing (its node `<name>.LiftAndWeigh`, for the task's
/// `<Setup>`): lift the held item straight up by `lift_m` at `lift_speed_m_s`, let the arm
/// settle, and record the `post_lift` snapshot (its ports: `grasp_position`, `item`) of the arm's efforts, which
/// ObjectWeightEstimator compares with the grasp's `pre_lift` one before the selector picks `a`.
///
/// Drop points: `place_position_base` (the arm's base frame; the basket is not perceived: the
/// scenes give it no tag), then for each item placed one `slot_step_base` further, up to `slots`
/// of them, then from the first again. The tool points down there, as in the grasp.
///
/// Needs ArmMotion, GripperControl, JointStateSource, MotionPlanner and EffortSnapshots.
/// \code
///   item: "{@item}"              the held item's name (the planner lets the gripper touch it)
///   place_position_base: "0.3;-0.4;0.1"   x;y;z of the first drop point (tool centre), m
///   slot_step_base: "0;0;0"      dx;dy;dz from one drop point to the next, m
///   slots: 1
///   carry_height_m: 0.12
///   max_speed_factor: 0.6        joint-velocity fraction at a = 1
///   max_linear_speed_m_s: 0.15   straight-line speed at a = 1
///   retract_m: carry_height_m
///   lift_m: 0.05
///   lift_speed_m_s: 0.03
///   post_lift_snapshot: post_lift
///   snapshot_readings: 10
///   settle_s: 0.2                 still time after the lift before weighing
///   (plus the standard Strategy parameters, and parameter_min/parameter_max)
/// \endcode
class ItemPlaceStrategy : public Strategy
{
public:
  std::string subtreeXml() const override;

  ArmMotion& arm() const { return *arm_; }
  GripperControl& gripper() const { return *gripper_; }
  const JointStateSource& joints() const { return *joints_; }
  MotionPlanner& planner() const { return *planner_; }
  EffortSnapshots& snapshots() const { return *snapshots_; }

  /// Where the next item goes, and a placement done (the next slot).
  Eigen::Vector3d nextDropPointBase() const;
  void notePlaced() { ++placed_; }
  double carryHeightM() const { return carry_height_m_; }
  double retractM() const { return retract_m_; }
  double maxSpeedFactor() const { return max_speed_factor_; }
  double maxLinearSpeedMS() const { return max_linear_speed_m_s_; }
  double liftM() const { return lift_m_; }
  double liftSpeedMS() const { return lift_speed_m_s_; }
  const std::string& postLiftSnapshot() const { return post_lift_snapshot_; }
  int snapshotReadings() const { return snapshot_readings_; }
  double settleS() const { return settle_s_; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  void onRegisterNodes(NodeFactory& factory) override;

private:
  std::shared_ptr<ArmMotion> arm_;
  std::shared_ptr<GripperControl> gripper_;
  std::shared_ptr<JointStateSource> joints_;
  std::shared_ptr<MotionPlanner> planner_;
  std::shared_ptr<EffortSnapshots> snapshots_;
  std::string item_port_ = "{@item}";
  Eigen::Vector3d place_position_base_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d slot_step_base_ = Eigen::Vector3d::Zero();
  int slots_ = 1;
  int placed_ = 0;
  double carry_height_m_ = 0.12;
  double retract_m_ = 0.12;
  double max_speed_factor_ = 0.6;
  double max_linear_speed_m_s_ = 0.15;
  double lift_m_ = 0.05;
  double lift_speed_m_s_ = 0.03;
  std::string post_lift_snapshot_ = "post_lift";
  int snapshot_readings_ = 10;
  double settle_s_ = 0.2;
};

}  // namespace adaptive_bt::strategies
