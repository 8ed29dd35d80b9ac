#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/motion_planner.h"
#include "adaptive_bt/perception.h"
#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/strategy.h"

namespace adaptive_bt::strategies
{
/// The paper's "high-torque" strategy: grasps a valve's handle from the side and turns it with
/// the whole arm, the tool travelling round the stem, so the valve's torque is carried by the
/// arm as a wrench instead of by the wrist roll alone (docs/tasks.md, "The high-torque side
/// grasp"). A T-bar is held at its end, a handwheel at its rim.
///
/// Each attempt: unless the gripper holds a side grasp this strategy made and the arm can still
/// turn it by `min_twist_rad`, let go (a grasp of another strategy, or no room left: the
/// regrasp), step back to view the device where it was last perceived, perceive the handle, plan an approach to each
/// place the handle can be held (both ends of a T-bar; `rim_candidates` places round a rim), the straight grasp and the
/// turn from there, and take the place that allows the longest turn; approach, grasp, close. Then turn the handle about
/// the stem by up to `twist_rad` (a Cartesian plan, `twist_rad` halved down to `min_twist_rad` until the arm can follow
/// it), at `twist_speed_rad_s`. Finishing the turn before the task is done is a "strategy finished" re-attempt (not
/// counted). Every failure notes its reason (Strategy::noteFailure).
///
/// Needs ArmMotion, GripperControl, DevicePerception and MotionPlanner.
/// \code
///   device: needle_valve    the device to perceive and grasp (required)
///   direction: 1            +1 turns right-handed about the device's +z (closes a valve), -1 opens
///   twist_rad: 1.5          the longest turn of one attempt
///   min_twist_rad: 0.3      a shorter turn than this asks for a regrasp
///   twist_speed_rad_s: 0.12 the handle's angular speed while turning
///   grasp_radius_m: 0.0275  where the handle is held, from the stem (a T-bar's end, a wheel's rim)
///   tilt_rad: 0.785         the approach tilted from along the stem towards the hub
///   rim_candidates: 0       > 0: a rim, held at this many places evenly round it with the rim
///                           between the jaws (motion_requests::rimGraspPose); else the handle's
///                           ends, from its measured symmetry, across the bar
///   grip_effort_nm: 10
///   approach_offset_m: 0.08 pre-grasp distance back along the approach
///   approach_speed_factor: 0.2   of the joint velocity limits
///   grasp_speed_m_s: 0.03   the straight move onto the handle
///   min_perception_quality: 0.2
///   view_distance_m: 0.25   letting go, the tool first steps back to this far in front of the
///                           hub, along the stem, to perceive (motion_requests::viewPose)
///   (plus the standard Strategy parameters: joints, effort_limits_nm, nominal_*)
/// \endcode
class SideGraspTwistStrategy : public Strategy
{
public:
  std::string subtreeXml() const override;

  ArmMotion& arm() const { return *arm_; }
  GripperControl& gripper() const { return *gripper_; }
  DevicePerception& perception() const { return *perception_; }
  MotionPlanner& planner() const { return *planner_; }
  const std::string& device() const { return device_; }
  double direction() const { return direction_; }
  double twistRad() const { return twist_rad_; }
  double minTwistRad() const { return min_twist_rad_; }
  double twistSpeedRadS() const { return twist_speed_rad_s_; }
  double graspRadiusM() const { return grasp_radius_m_; }
  double tiltRad() const { return tilt_rad_; }
  int rimCandidates() const { return rim_candidates_; }
  double gripEffortNm() const { return grip_effort_nm_; }
  double approachOffsetM() const { return approach_offset_m_; }
  double approachSpeedFactor() const { return approach_speed_factor_; }
  double graspSpeedMS() const { return grasp_speed_m_s_; }
  double minPerceptionQuality() const { return min_perception_quality_; }
  double viewDistanceM() const { return view_distance_m_; }

  /// The Cartesian turn by `angle_rad` in the strategy's direction, from `tool_pose_base`, about
  /// the +z of the device at `device_pose_base`, starting at `start_q` (empty: now).
  MotionPlanRequest twistRequest(const Eigen::Isometry3d& device_pose_base, const Eigen::Isometry3d& tool_pose_base,
                                 double angle_rad, const std::vector<double>& start_q) const;

  /// What the strategy holds: the device's frame as perceived, and the tool's pose now (the grasp
  /// pose, turned by every turn since). Valid while holdsOwnGrasp().
  struct Hold
  {
    bool valid = false;
    Eigen::Isometry3d device_pose_base = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d tool_pose_base = Eigen::Isometry3d::Identity();
  };
  Hold& hold() { return hold_; }
  bool holdsOwnGrasp() const;
  void noteOwnGrasp();
  /// The turn planned for this attempt by the grasp node, for the twist node.
  MotionPlan& plannedTwist() { return planned_twist_; }
  double& plannedTwistRad() { return planned_twist_rad_; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  void onRegisterNodes(NodeFactory& factory) override;

private:
  std::shared_ptr<ArmMotion> arm_;
  std::shared_ptr<GripperControl> gripper_;
  std::shared_ptr<DevicePerception> perception_;
  std::shared_ptr<MotionPlanner> planner_;
  std::string device_;
  double direction_ = 1.0;
  double twist_rad_ = 1.5;
  double min_twist_rad_ = 0.3;
  double twist_speed_rad_s_ = 0.12;
  double grasp_radius_m_ = 0.0275;
  double tilt_rad_ = 0.785;
  int rim_candidates_ = 0;
  double grip_effort_nm_ = 10.0;
  double approach_offset_m_ = 0.08;
  double approach_speed_factor_ = 0.2;
  double grasp_speed_m_s_ = 0.03;
  double min_perception_quality_ = 0.2;
  double view_distance_m_ = 0.25;
  Hold hold_;
  MotionPlan planned_twist_;
  double planned_twist_rad_ = 0.0;
};

}  // namespace adaptive_bt::strategies
