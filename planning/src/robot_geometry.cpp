#include "adaptive_bt/planning/robot_geometry.h"

#include <cmath>

namespace adaptive_bt::planning
{
namespace
{
Eigen::Isometry3d at(double x, double y, double z, double roll = 0.0, double pitch = 0.0)
{
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(x, y, z));
  t.rotate(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  return t;
}

}  // namespace

bool RobotGeometry::pairDisabled(const std::string& a, const std::string& b) const
{
  for (const auto& [first, second] : disabled_pairs)
    if ((first == a && second == b) || (first == b && second == a))
      return true;
  return false;
}

Eigen::Vector3d quadrupedBodySizeM()
{
  return { 0.70, 0.30, 0.24 };
}

RobotGeometry z1OnQuadrupedGeometry(const Eigen::Vector3d& arm_mount_m)
{
  const double half_pi = M_PI / 2;
  RobotGeometry g;
  // Frames: -1 link00, 0 link01, 1 link02, 2 link03, 3 link04, 4 link05, 5 link06.
  g.bodies.push_back({ "base_body",
                       -1,
                       { CollisionShape::box("base_body", quadrupedBodySizeM(),
                                             at(-arm_mount_m.x(), -arm_mount_m.y(), -arm_mount_m.z())) },
                       false });
  g.bodies.push_back({ "link00", -1, { CollisionShape::cylinder("link00", 0.0325, 0.051, at(0, 0, 0.0255)) }, false });
  g.bodies.push_back({ "link02",
                       1,
                       { CollisionShape::cylinder("link02_shoulder", 0.0325, 0.102, at(0, 0, 0, half_pi)),
                         CollisionShape::cylinder("link02_tube", 0.0225, 0.235, at(-0.1625, 0, 0, 0, half_pi)),
                         CollisionShape::cylinder("link02_elbow", 0.0325, 0.051, at(-0.35, 0, 0, half_pi)) },
                       false });
  g.bodies.push_back({ "link03",
                       2,
                       { CollisionShape::cylinder("link03_tube", 0.02, 0.116, at(0.128, 0, 0.055, 0, half_pi)),
                         CollisionShape::cylinder("link03_wrist", 0.0325, 0.059, at(0.2205, 0, 0.055, 0, half_pi)) },
                       false });
  g.bodies.push_back(
      { "link04", 3, { CollisionShape::cylinder("link04", 0.0325, 0.073, at(0.0472, 0, 0, half_pi)) }, false });
  g.bodies.push_back(
      { "link06", 5, { CollisionShape::cylinder("link06", 0.0325, 0.051, at(0.0255, 0, 0, 0, half_pi)) }, false });
  // The gripper's meshes as one box from the flange (link06 +0.051 x) to 4 mm short of the
  // grasp centre (SIM_PARAMS §1.5 [EST]); it alone may touch what it grasps or pushes.
  g.bodies.push_back({ "gripper", 5, { CollisionShape::box("gripper", { 0.10, 0.06, 0.06 }, at(0.101, 0, 0)) }, true });
  // The RealSense on its mount point (link06 +0.15 x, +0.05 z; SIM_PARAMS §1.6), a D435-sized box.
  g.bodies.push_back(
      { "wrist_camera", 5, { CollisionShape::box("wrist_camera", { 0.025, 0.09, 0.025 }, at(0.15, 0, 0.05)) }, false });

  // The SRDF's disabled pairs (z1_moveit_config/config/z1_description.srdf; the gripper box stands
  // for gripperStator and gripperMover), then every adjacent or rigidly joined pair.
  g.disabled_pairs = {
    { "gripper", "link03" },
    { "gripper", "link04" },
    { "gripper", "link06" },
    { "link00", "link02" },
    { "link00", "link03" },
    { "link00", "link04" },
    { "link02", "link03" },
    { "link03", "link04" },
    { "link03", "link06" },
    { "link04", "link06" },
    { "base_body", "link00" },
    { "wrist_camera", "link06" },
    { "wrist_camera", "gripper" },
    // The URDF's cylinders of the shoulder and the flange overlap by 8 mm at q = 0, the Z1's
    // folded rest pose: a "default" pair, as MoveIt's setup assistant disables them.
    { "link02", "link06" },
  };
  return g;
}

}  // namespace adaptive_bt::planning
