#pragma once

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "adaptive_bt/planning/collision_shape.h"

namespace adaptive_bt::planning
{
/// A rigid part of the robot: its shapes are posed in the frame of `frame` (an index into
/// ArmModel::frames(): joint i's frame is its child link's; -1 is the arm's base, link00).
struct RobotBody
{
  std::string name;
  int frame = -1;
  std::vector<CollisionShape> shapes;
  /// Whether this body may touch the device a request names as `allowed_contact` (the gripper
  /// touches the handle it grasps or the button it pushes; the elbow may not).
  bool may_touch_allowed_contact = false;
};

/// The robot's collision geometry and the body pairs never checked against each other.
struct RobotGeometry
{
  std::vector<RobotBody> bodies;
  std::vector<std::pair<std::string, std::string>> disabled_pairs;

  bool pairDisabled(const std::string& a, const std::string& b) const;
};

/// The Z1 (link cylinders of z1.urdf, a box for the gripper; SIM_PARAMS.md §1.5) on the
/// quadruped's body (a box [EST]), with the SRDF's disabled pairs plus every adjacent pair.
/// `arm_mount_m` is link00 in the base's body frame (BaseParams::arm_mount_m): the body box is
/// centred on the body frame, so in link00 it sits at −arm_mount_m.
RobotGeometry z1OnQuadrupedGeometry(const Eigen::Vector3d& arm_mount_m);

/// The quadruped body's box, edges in metres, centred on the base frame [EST]: 0.70 long,
/// 0.30 wide, 0.24 high (its top is at arm_mount_m.z = 0.12 in the shipped scenes).
Eigen::Vector3d quadrupedBodySizeM();

}  // namespace adaptive_bt::planning
