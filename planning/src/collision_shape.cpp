#include "adaptive_bt/planning/collision_shape.h"

#include <cmath>
#include <stdexcept>

namespace adaptive_bt::planning
{
CollisionShape CollisionShape::box(std::string name, const Eigen::Vector3d& size_m, const Eigen::Isometry3d& pose)
{
  if (!(size_m.minCoeff() > 0.0))
    throw std::invalid_argument("CollisionShape::box '" + name + "': every edge must be positive");
  CollisionShape s;
  s.name = std::move(name);
  s.type = Type::BOX;
  s.size_m = size_m;
  s.pose = pose;
  return s;
}

CollisionShape CollisionShape::cylinder(std::string name, double radius_m, double length_m,
                                        const Eigen::Isometry3d& pose)
{
  if (!(radius_m > 0.0) || !(length_m > 0.0))
    throw std::invalid_argument("CollisionShape::cylinder '" + name + "': radius and length must be positive");
  CollisionShape s;
  s.name = std::move(name);
  s.type = Type::CYLINDER;
  s.radius_m = radius_m;
  s.length_m = length_m;
  s.pose = pose;
  return s;
}

CollisionShape CollisionShape::sphere(std::string name, double radius_m, const Eigen::Isometry3d& pose)
{
  if (!(radius_m > 0.0))
    throw std::invalid_argument("CollisionShape::sphere '" + name + "': the radius must be positive");
  CollisionShape s;
  s.name = std::move(name);
  s.type = Type::SPHERE;
  s.radius_m = radius_m;
  s.pose = pose;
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
