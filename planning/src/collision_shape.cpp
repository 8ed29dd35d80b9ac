#include "adaptive_bt/planning/collision_shape.h"

#include <cmath>
#include <stdexcept>

namespace adaptive_bt::planning
{
namespace
{
CollisionShape shape(std::string name, CollisionShape::Type type, bool dimensions_positive, const char* what,
                     const Eigen::Isometry3d& pose)
{
  if (!dimensions_positive)
    throw std::invalid_argument("CollisionShape '" + name + "': " + what + " must be positive");
  CollisionShape s;
  s.name = std::move(name);
  s.type = type;
  s.pose = pose;
  return s;
}

}  // namespace

CollisionShape CollisionShape::box(std::string name, const Eigen::Vector3d& size_m, const Eigen::Isometry3d& pose)
{
  CollisionShape s = shape(std::move(name), Type::BOX, size_m.minCoeff() > 0.0, "every edge of a box", pose);
  s.size_m = size_m;
  return s;
}

CollisionShape CollisionShape::cylinder(std::string name, double radius_m, double length_m,
                                        const Eigen::Isometry3d& pose)
{
  CollisionShape s = shape(std::move(name), Type::CYLINDER, radius_m > 0.0 && length_m > 0.0,
                           "the radius and the length of a cylinder", pose);
  s.radius_m = radius_m;
  s.length_m = length_m;
  return s;
}

CollisionShape CollisionShape::sphere(std::string name, double radius_m, const Eigen::Isometry3d& pose)
{
  CollisionShape s = shape(std::move(name), Type::SPHERE, radius_m > 0.0, "the radius of a sphere", pose);
  s.radius_m = radius_m;
  return s;
}

double CollisionShape::boundingRadiusM() const
{
  switch (type)
  {
    case Type::BOX:
      return 0.5 * size_m.norm();
    case Type::CYLINDER:
      return std::hypot(radius_m, 0.5 * length_m);
    case Type::SPHERE:
      return radius_m;
  }
  return 0.0;
}

}  // namespace adaptive_bt::planning
