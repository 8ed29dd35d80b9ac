#pragma once

#include <Eigen/Geometry>
#include <string>

namespace adaptive_bt::sim
{
/// A fixed solid of the scene that the arm must not touch: a device's mount (its body, stem,
/// the wall or panel it is on), a table. The simulator does not collide with it; the motion
/// planner does. Devices' handles and the basket get their geometry from their own specs.
///
/// \code
///   obstacles:
///     - {name: wall, shape: box, size_m: [0.05, 1.2, 1.2], position: [0.975, 0, 0.95], rpy: [0, 0, 0]}
///     - {name: stem, shape: cylinder, radius_m: 0.005, length_m: 0.04, position: [0.87, 0, 0.95], rpy: [0, 1.5708, 0]}
///     - {name: knob, shape: sphere, radius_m: 0.02, position: [0.5, 0.3, 0.8]}
/// \endcode
/// A box is centred on its pose with edges `size_m`; a cylinder is centred on its pose with its
/// axis along the pose's z (as in a URDF); rpy rotates about fixed x, then y, then z.
struct ObstacleSpec
{
  enum class Shape
  {
    BOX,
    CYLINDER,
    SPHERE,
  };
  std::string name;
  Shape shape = Shape::BOX;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  ///< BOX: full edge lengths
  double radius_m = 0.0;                             ///< CYLINDER, SPHERE
  double length_m = 0.0;                             ///< CYLINDER
  Eigen::Isometry3d pose_world = Eigen::Isometry3d::Identity();
};

}  // namespace adaptive_bt::sim
