#pragma once
// Private to the strategies library: tool poses of the groceries strategies.

#include <Eigen/Geometry>
#include <cmath>

namespace adaptive_bt::strategies
{
/// The tool at `position_base` (the arm's base frame) pointing down (along the base's −z), its
/// jaws closing along the horizontal line from the base's z axis to it (the tool's z), so that
/// neighbours beside that line stay clear of the jaws. A point on the base's axis has no such
/// line: +x is taken.
inline Eigen::Isometry3d topDownGraspPose(const Eigen::Vector3d& position_base)
{
  Eigen::Vector3d radial(position_base.x(), position_base.y(), 0.0);
  radial = radial.norm() > 1e-6 ? radial.normalized() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = down;
  pose.linear().col(1) = radial.cross(down);
  pose.linear().col(2) = radial;
  pose.translation() = position_base;
  return pose;
}

/// `pose` moved by `dz_m` along the base's z (up), orientation kept.
inline Eigen::Isometry3d raised(const Eigen::Isometry3d& pose, double dz_m)
{
  Eigen::Isometry3d out = pose;
  out.translation().z() += dz_m;
  return out;
}

}  // namespace adaptive_bt::strategies
