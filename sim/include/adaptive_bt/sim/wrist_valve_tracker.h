#pragma once

#include <Eigen/Geometry>
#include <string>

#include "adaptive_bt/sim/arm_model.h"
#include "adaptive_bt/sim/scene.h"

namespace adaptive_bt::sim
{
/// A valve's unwrapped rotation measured the way the robot can: through the grasped wrist.
///
/// While the gripper holds the handle, the handle turns with the tool, so the tool's rotation
/// about the valve's axis between two joint readings (forward kinematics of the *measured*
/// joint angles, noise included) is the handle's. While the gripper does not hold, the
/// rotation stays where it was: a camera tells the handle's angle only modulo its symmetry,
/// so it cannot unwrap it. The count starts at 0 at construction.
///
/// Used by the lockstep DeviceStateSource (lockstep::SimDeviceStateSource) and the one under
/// ROS (nodelets::WristDeviceStateSource), so both measure the same thing from the same inputs.
/// Not thread-safe: one caller (the tick thread).
class WristValveTracker
{
public:
  /// `valve_axis_base`: the valve's closing axis (right-handed about it is closing) in the
  /// arm's base frame; it is normalized. Throws std::invalid_argument when it is zero or not
  /// finite.
  WristValveTracker(ArmModel arm, const Eigen::Vector3d& valve_axis_base);

  /// One joint reading: `stamp_s` its time, `q_rad` the arm's joints in the model's order
  /// (dof() values; a longer vector's extra entries, e.g. the gripper, are ignored),
  /// `holding` whether the gripper holds the handle at that reading. A reading whose stamp
  /// was already seen is ignored (callers pass every tick's latest reading). Throws
  /// std::invalid_argument when `q_rad` has fewer than dof() values.
  void update(double stamp_s, const Eigen::VectorXd& q_rad, bool holding);

  /// Closing positive, unwrapped, since construction (rad).
  double rotationRad() const { return rotation_rad_; }
  /// The stamp of the last reading taken (< 0 before the first).
  double stampS() const { return stamp_s_; }
  const Eigen::Vector3d& axisBase() const { return axis_base_; }

private:
  ArmModel arm_;
  Eigen::Vector3d axis_base_;
  double stamp_s_ = -1.0;
  bool holding_ = false;
  Eigen::Quaterniond last_tool_ = Eigen::Quaterniond::Identity();
  double rotation_rad_ = 0.0;
};

/// The closing axis of the scene's valve `valve` in the arm's base frame, with the base at its
/// nominal pose (where the simulator mounts the arm). Throws std::invalid_argument naming the
/// scene's valves when it has none of that name.
Eigen::Vector3d valveAxisInArmBase(const SceneConfig& scene, const std::string& valve);

}  // namespace adaptive_bt::sim
