#pragma once

#include <Eigen/Geometry>
#include <string>

namespace adaptive_bt::planning
{
/// A convex primitive for collision checking, posed in the frame of what carries it (a link,
/// the arm's base, the world). A box is centred on its pose with full edge lengths `size_m`; a
/// cylinder is centred on its pose with its axis along the pose's z, as in a URDF.
struct CollisionShape
{
  enum class Type
  {
    BOX,
    CYLINDER,
    SPHERE,
  };
  std::string name;
  Type type = Type::BOX;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  ///< BOX
  double radius_m = 0.0;                             ///< CYLINDER, SPHERE
  double length_m = 0.0;                             ///< CYLINDER
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();

  static CollisionShape box(std::string name, const Eigen::Vector3d& size_m, const Eigen::Isometry3d& pose);
  static CollisionShape cylinder(std::string name, double radius_m, double length_m, const Eigen::Isometry3d& pose);
  static CollisionShape sphere(std::string name, double radius_m, const Eigen::Isometry3d& pose);

  /// Radius of the smallest sphere about the pose's origin that holds the shape: a cheap
  /// first test before the exact one.
  double boundingRadiusM() const;
};

}  // namespace adaptive_bt::planning
