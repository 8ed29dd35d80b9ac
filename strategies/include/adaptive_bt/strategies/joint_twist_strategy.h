#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/motion_planner.h"
#include "adaptive_bt/perception.h"
#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/strategy.h"

namespace adaptive_bt::strategies
{
/// Grasps a valve's T-bar head-on and twists it by turning one arm joint through a bounded
/// angle at a set speed — the wrist roll, whose axis is the tool's and so the valve's stem.
///
/// Setup (when `device` is given): perception finds the device and its handle angle, the
/// planner plans the approach to a pre-grasp pose `approach_offset_m` in front of the hub and
/// the straight grasp onto it, and the gripper closes with the bar between the jaws
/// (HeadOnGraspNode). It is skipped while the gripper holds the handle (later attempts).
/// Without `device` the host must have grasped the handle (e.g. LockstepHost::graspValveHubHeadOn).
///
/// Finishing the angle before the task is done is a "strategy finished" re-attempt (not
/// counted). When the joint has no room left for a full twist, the attempt first regrasps:
/// it opens the gripper, turns the joint back by a whole number of the handle's symmetry (half
/// a turn for a T-bar: where the jaws meet the bar again, from the handle angle measured
/// through the wrist since the grasp) as far as the joint's range allows, planned through the
/// planner when the host has one and `device` is given, and closes again. A regrasp that does not grasp fails the
/// attempt; every failure notes its reason (Strategy::noteFailure).
///
/// Needs ArmMotion and GripperControl; with `device` also DevicePerception and MotionPlanner.
/// \code
///   joint: joint6           the joint to turn
///   direction: -1           +1 or -1: the sign of the closing (or opening) motion
///   twist_rad: 0.5          bounded angle of one attempt
///   speed_rad_s: 0.6
///   wind_speed_rad_s: speed_rad_s   turning back with the gripper open (its damping and
///                                   friction count against the effort limit too)
///   limit_margin_rad: 0.1   kept from the joint limits
///   grip_effort_nm: 10
///   device: ""              the device to perceive and grasp (empty: no setup)
///   approach_offset_m: 0.08 pre-grasp distance in front of the hub, along the stem
///   approach_speed_factor: 0.2   of the joint velocity limits (the strategy's effort limits
///                                hold during the approach too)
///   grasp_speed_m_s: 0.03   the straight move onto the hub
///   min_perception_quality: 0.2
///   view_distance_m: 0.25   letting go of another strategy's grasp, the tool first steps back to
///                           this far in front of the hub, along the stem, to perceive
///   handle_symmetry_rad: 3.14159  until perception has measured it
///   handle: bar             bar: perception must measure the handle's angle (a T-bar);
///                           round: the jaws grip the head at any angle (an e-stop's), so
///                           none is needed and the regrasp turns by handle_symmetry_rad
///   (plus the standard Strategy parameters: joints, effort_limits_nm, nominal_*)
/// \endcode
class JointTwistStrategy : public Strategy
{
public:
  std::string subtreeXml() const override;

  const std::string& joint() const { return joint_; }
  size_t jointIndex() const { return joint_index_; }
  double direction() const { return direction_; }
  double twistRad() const { return twist_rad_; }
  double speedRadS() const { return speed_rad_s_; }
  ArmMotion& arm() const { return *arm_; }
  GripperControl& gripper() const { return *gripper_; }
  double windSpeedRadS() const { return wind_speed_rad_s_; }
  double limitMarginRad() const { return limit_margin_rad_; }
  double gripEffortNm() const { return grip_effort_nm_; }

  // Setup (HeadOnGraspNode).
  bool hasSetup() const { return !device_.empty(); }
  const std::string& device() const { return device_; }
  DevicePerception& perception() const { return *perception_; }
  MotionPlanner& planner() const { return *planner_; }
  bool hasPlanner() const { return planner_ != nullptr; }
  double approachOffsetM() const { return approach_offset_m_; }
  double approachSpeedFactor() const { return approach_speed_factor_; }
  double graspSpeedMS() const { return grasp_speed_m_s_; }
  double minPerceptionQuality() const { return min_perception_quality_; }
  double viewDistanceM() const { return view_distance_m_; }
  /// The last perception of the device (its handle's symmetry sets the regrasp's turn).
  void rememberObservation(const DeviceObservation& observation)
  {
    handle_symmetry_rad_ = observation.handle_symmetry_rad;
  }
  double handleSymmetryRad() const { return handle_symmetry_rad_; }
  /// `handle: round`: the head is gripped at any angle, no handle angle is needed.
  bool roundHead() const { return round_head_; }

  /// How far the twisting joint can still turn in the twisting direction from `q`, within the
  /// margin (negative when it is already past it).
  double roomToTwist(const std::vector<double>& q) const;

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  void onRegisterNodes(NodeFactory& factory) override;

private:
  std::shared_ptr<ArmMotion> arm_;
  std::shared_ptr<GripperControl> gripper_;
  std::shared_ptr<DevicePerception> perception_;
  std::shared_ptr<MotionPlanner> planner_;
  std::string device_;
  double approach_offset_m_ = 0.08;
  double approach_speed_factor_ = 0.2;
  double grasp_speed_m_s_ = 0.03;
  double min_perception_quality_ = 0.2;
  double view_distance_m_ = 0.25;
  double handle_symmetry_rad_ = M_PI;
  bool round_head_ = false;
  double wind_speed_rad_s_ = 1.5;
  double limit_margin_rad_ = 0.1;
  double grip_effort_nm_ = 10.0;
  std::string joint_;
  size_t joint_index_ = 0;
  double direction_ = 1.0;
  double twist_rad_ = 0.5;
  double speed_rad_s_ = 0.5;
};

}  // namespace adaptive_bt::strategies
