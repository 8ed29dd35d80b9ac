#pragma once

#include <Eigen/Geometry>

namespace adaptive_bt::sim
{
/// The quadruped base the arm is mounted on. Its controller does not know about the arm, so
/// a wrench the arm passes to its mount tilts and shifts the base (a linear compliance at the
/// mount), and the end effector deviates from the plan by the shift plus the tilt times the
/// reach: deviation grows with the wrench and with how far the arm is stretched out.
/// \code
///   linear_compliance_m_per_n: 1.5e-4      base shift per newton at the mount
///   angular_compliance_rad_per_nm: 8.0e-4  base tilt per newton-metre at the mount
///   walk_speed_m_s: 0.3
///   turn_rate_rad_s: 0.5
///   arm_mount_m: [0.25, 0, 0.12]           the arm's base (link00) in the base frame
/// \endcode
struct BaseParams
{
  double linear_compliance_m_per_n = 1.5e-4;
  double angular_compliance_rad_per_nm = 8.0e-4;
  double walk_speed_m_s = 0.3;
  double turn_rate_rad_s = 0.5;
  Eigen::Vector3d arm_mount_m { 0.25, 0.0, 0.12 };
};

class CompliantBase
{
public:
  CompliantBase(const BaseParams& params, const Eigen::Isometry3d& pose_world);
  const BaseParams& params() const { return p_; }

  /// The planned pose (where the base controller holds it) and the arm mount in the world.
  const Eigen::Isometry3d& nominalPose() const { return pose_; }
  Eigen::Isometry3d nominalMount() const;
  /// The mount displaced by the wrench the arm passes to it (world frame, [force; moment] about
  /// the mount) plus any external push.
  Eigen::Isometry3d deflectedMount(const Eigen::Matrix<double, 6, 1>& wrench_at_mount_world) const;

  /// Starts walking to `goal` (planar: x, y, yaw); returns the duration in seconds.
  double walkTo(const Eigen::Isometry3d& goal);
  bool isWalking() const { return walking_; }
  /// Ends a walk where the base is now (the gait's own stopping distance is not modelled).
  void stopWalking() { walking_ = false; }
  /// Advances a walk by dt.
  void step(double dt_s);

  /// An external push (world wrench at the mount) that lasts `duration_s`.
  void push(const Eigen::Matrix<double, 6, 1>& wrench, double duration_s);
  const Eigen::Matrix<double, 6, 1>& activePush() const { return push_; }

private:
  BaseParams p_;
  Eigen::Isometry3d pose_;
  bool walking_ = false;
  Eigen::Vector3d walk_from_, walk_to_;  // x, y, yaw
  double walk_elapsed_s_ = 0.0, walk_duration_s_ = 0.0;
  Eigen::Matrix<double, 6, 1> push_ = Eigen::Matrix<double, 6, 1>::Zero();
  double push_left_s_ = 0.0;
};

}  // namespace adaptive_bt::sim
