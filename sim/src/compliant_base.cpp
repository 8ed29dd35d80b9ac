#include "adaptive_bt/sim/compliant_base.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace adaptive_bt::sim
{
namespace
{
Eigen::Vector3d planar(const Eigen::Isometry3d& p)
{
  const Eigen::Matrix3d r = p.linear();
  return { p.translation().x(), p.translation().y(), std::atan2(r(1, 0), r(0, 0)) };
}
double wrapAngle(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}
}  // namespace

CompliantBase::CompliantBase(const BaseParams& params, const Eigen::Isometry3d& pose) : p_(params), pose_(pose)
{
  if (p_.linear_compliance_m_per_n < 0 || p_.angular_compliance_rad_per_nm < 0 || !(p_.walk_speed_m_s > 0) ||
      !(p_.turn_rate_rad_s > 0))
    throw std::invalid_argument("base: compliances must not be negative, walk speed and turn rate must be positive");
}

Eigen::Isometry3d CompliantBase::nominalMount() const
{
  return pose_ * Eigen::Translation3d(p_.arm_mount_m);
}

Eigen::Isometry3d CompliantBase::deflectedMount(const Eigen::Matrix<double, 6, 1>& wrench) const
{
  const Eigen::Matrix<double, 6, 1> w = wrench + push_;
  const Eigen::Vector3d shift = p_.linear_compliance_m_per_n * w.head<3>();
  const Eigen::Vector3d tilt = p_.angular_compliance_rad_per_nm * w.tail<3>();
  Eigen::Isometry3d mount = nominalMount();
  Eigen::Isometry3d deflected = Eigen::Isometry3d::Identity();
  deflected.translate(mount.translation() + shift);
  if (tilt.norm() > 1e-15)
    deflected.rotate(Eigen::AngleAxisd(tilt.norm(), tilt.normalized()));
  deflected.rotate(mount.linear());
  return deflected;
}

double CompliantBase::walkTo(const Eigen::Isometry3d& goal)
{
  walk_from_ = planar(pose_);
  walk_to_ = planar(goal);
  const double distance = (walk_to_.head<2>() - walk_from_.head<2>()).norm();
  const double turn = std::fabs(wrapAngle(walk_to_.z() - walk_from_.z()));
  walk_duration_s_ = distance / p_.walk_speed_m_s + turn / p_.turn_rate_rad_s;
  walk_elapsed_s_ = 0.0;
  walking_ = walk_duration_s_ > 0.0;
  if (!walking_)
    pose_ = goal;
  return walk_duration_s_;
}

void CompliantBase::step(double dt)
{
  if (push_left_s_ > 0.0)
  {
    push_left_s_ -= dt;
    if (push_left_s_ <= 0.0)
      push_.setZero();
  }
  if (!walking_)
    return;
  walk_elapsed_s_ = std::min(walk_duration_s_, walk_elapsed_s_ + dt);
  const double f = walk_elapsed_s_ / walk_duration_s_;
  const double yaw = walk_from_.z() + f * wrapAngle(walk_to_.z() - walk_from_.z());
  const Eigen::Vector2d xy = walk_from_.head<2>() + f * (walk_to_.head<2>() - walk_from_.head<2>());
  const double z = pose_.translation().z();
  pose_ = Eigen::Translation3d(xy.x(), xy.y(), z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  if (walk_elapsed_s_ >= walk_duration_s_)
    walking_ = false;
}

void CompliantBase::push(const Eigen::Matrix<double, 6, 1>& wrench, double duration_s)
{
  push_ = wrench;
  push_left_s_ = duration_s;
}

}  // namespace adaptive_bt::sim
