#pragma once

#include <memory>
#include <string>

#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/strategy.h"

namespace adaptive_bt::strategies
{
/// Twists a grasped device by turning one arm joint through a bounded angle at a set speed —
/// the wrist roll for a head-on valve grasp. Finishing the angle before the task is done is a
/// "strategy finished" re-attempt (not counted). When the joint has no room left for a full
/// twist, the attempt first regrasps: opens the gripper, winds the joint back to the far end
/// of its range (less a margin) and closes again, as the paper's robot regrasps a valve in a
/// more favourable configuration. A regrasp that does not grasp fails the attempt.
///
/// Needs ArmMotion and GripperControl.
/// \code
///   joint: joint6           the joint to turn
///   direction: -1           +1 or -1: the sign of the closing (or opening) motion
///   twist_rad: 0.5          bounded angle of one attempt
///   speed_rad_s: 0.6
///   wind_speed_rad_s: speed_rad_s   turning back with the gripper open (its damping and
///                                   friction count against the effort limit too)
///   limit_margin_rad: 0.1   kept from the joint limits
///   grip_effort_nm: 10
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

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  void onRegisterNodes(NodeFactory& factory) override;

private:
  std::shared_ptr<ArmMotion> arm_;
  std::shared_ptr<GripperControl> gripper_;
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
