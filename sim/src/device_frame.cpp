#include "adaptive_bt/sim/device_frame.h"

#include <cmath>

namespace adaptive_bt::sim
{
namespace
{
/// A unit vector perpendicular to `z`, as near to `preferred` as possible; false when the
/// two are (nearly) parallel.
bool perpendicularTowards(const Eigen::Vector3d& z, const Eigen::Vector3d& preferred, Eigen::Vector3d& out)
{
  const Eigen::Vector3d p = preferred - preferred.dot(z) * z;
  if (p.norm() < 1e-6)
    return false;
  out = p.normalized();
  return true;
}
}  // namespace

Eigen::Isometry3d deviceFrameWorld(const Eigen::Vector3d& origin, const Eigen::Vector3d& axis,
                                   const std::vector<AprilTagSpec>& tags)
{
  const Eigen::Vector3d z = axis.normalized();
  Eigen::Vector3d x;
  bool ok = !tags.empty() && perpendicularTowards(z, tags.front().pose_world.linear().col(0), x);
  if (!ok)
    ok = perpendicularTowards(z, Eigen::Vector3d::UnitZ(), x);
  if (!ok)
    perpendicularTowards(z, Eigen::Vector3d::UnitX(), x);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = z.cross(x);
  t.linear().col(2) = z;
  t.translation() = origin;
  return t;
}

std::vector<AprilTagSpec> tagsAttachedTo(const SceneConfig& scene, const std::string& device)
{
  std::vector<AprilTagSpec> out;
  for (const auto& tag : scene.tags)
    if (tag.attached_to == device)
      out.push_back(tag);
  return out;
}

Eigen::Vector3d handleDirectionWorld(const Eigen::Isometry3d& world_T_device, double angle_rad)
{
  return world_T_device.linear() * Eigen::Vector3d(std::cos(angle_rad), std::sin(angle_rad), 0.0);
}

}  // namespace adaptive_bt::sim
