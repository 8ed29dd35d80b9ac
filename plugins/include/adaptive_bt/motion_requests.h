#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "adaptive_bt/motion_planner.h"

namespace adaptive_bt
{
/// Tool poses relative to a handle, and the MotionPlanRequests a strategy builds from them.
///
/// Poses are in the arm's base frame, as DeviceObservation::pose_base. The device frame has +z
/// along the device axis (a valve closes by a right-handed turn about +z) and +x along the
/// handle at angle 0. The tool frame (the grasp centre) approaches along its +x, and its jaws
/// close along its z, so a bar between them lies along the tool's y.
namespace motion_requests
{
/// The tool at the hub, approaching along the device's −z, its jaws across a handle turned by
/// `handle_angle_rad` about +z.
inline Eigen::Isometry3d headOnGraspPose(const Eigen::Isometry3d& device_pose_base, double handle_angle_rad)
{
  const Eigen::Matrix3d r = device_pose_base.linear();
  const Eigen::Vector3d approach = -r.col(2);
  const Eigen::Vector3d bar =
      r * Eigen::AngleAxisd(handle_angle_rad, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX();
  Eigen::Matrix3d tool;
  tool.col(0) = approach;
  tool.col(1) = bar;
  tool.col(2) = approach.cross(bar);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = device_pose_base.translation();
  pose.linear() = tool;
  return pose;
}

/// Where the wrist camera sees a device again after the tool held it (too close to see it): the
/// tool on the device's axis, `distance_m` in front of it, pointing at it, its y along the
/// device's −x (upright for a device whose +x is the robot's right).
inline Eigen::Isometry3d viewPose(const Eigen::Isometry3d& device_pose_base, double distance_m)
{
  Eigen::Isometry3d pose = headOnGraspPose(device_pose_base, M_PI);
  pose.translation() -= distance_m * pose.linear().col(0);
  return pose;
}

/// The tool holding the handle `radius_m` out from the hub along it (a T-bar's end, a
/// handwheel's rim), approaching along the device's −z, its jaws across the bar.
inline Eigen::Isometry3d sideGraspPose(const Eigen::Isometry3d& device_pose_base, double handle_angle_rad,
                                       double radius_m)
{
  Eigen::Isometry3d pose = headOnGraspPose(device_pose_base, handle_angle_rad);
  pose.translation() += radius_m * pose.linear().col(1);
  return pose;
}

/// A side grasp that also carries a moment: the tool at `radius_m` out along the handle, its jaws
/// closing across the bar (along the tangent of the turn), its approach tilted by `tilt_rad` from
/// the device's −z towards the hub, so the wrist sits outside the handle's end and the wrist roll
/// stands across the stem instead of along it (docs/tasks.md, "The high-torque side grasp").
inline Eigen::Isometry3d tiltedSideGraspPose(const Eigen::Isometry3d& device_pose_base, double handle_angle_rad,
                                             double radius_m, double tilt_rad)
{
  Eigen::Isometry3d pose = sideGraspPose(device_pose_base, handle_angle_rad, radius_m);
  pose.linear() = pose.linear() * Eigen::AngleAxisd(-tilt_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

/// A handwheel held at its rim, `radius_m` out along the direction `angle_rad` about +z: the rim
/// between the jaws (along the tool's y, the tangent of the wheel there), so the jaws close across
/// the rim, from its inside to its outside; the approach tilted by `tilt_rad` from the device's −z
/// towards the hub, as tiltedSideGraspPose.
inline Eigen::Isometry3d rimGraspPose(const Eigen::Isometry3d& device_pose_base, double angle_rad, double radius_m,
                                      double tilt_rad)
{
  const Eigen::Matrix3d r = device_pose_base.linear();
  const Eigen::Vector3d out = r * Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d axis = r.col(2);
  Eigen::Matrix3d tool;
  tool.col(0) = -std::cos(tilt_rad) * axis - std::sin(tilt_rad) * out;
  tool.col(1) = axis.cross(out);
  tool.col(2) = tool.col(0).cross(tool.col(1));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = device_pose_base.translation() + radius_m * out;
  pose.linear() = tool;
  return pose;
}

/// `tool_pose` moved back against its approach direction by `distance_m`.
inline Eigen::Isometry3d backedOff(const Eigen::Isometry3d& tool_pose, double distance_m)
{
  Eigen::Isometry3d pose = tool_pose;
  pose.translation() -= distance_m * tool_pose.linear().col(0);
  return pose;
}

/// Where an approach starts: `standoff_m` back from the grasp along the approach direction.
inline Eigen::Isometry3d preGraspPose(const Eigen::Isometry3d& grasp_pose, double standoff_m = 0.10)
{
  return backedOff(grasp_pose, standoff_m);
}

/// Tool poses turning `tool_pose` by `angle_rad` about the axis through `axis_point_base` along
/// `axis_base` (right-handed), at most `step_rad` apart, so that the straight lines between them
/// stay within r·(1 − cos(step/2)) of the circle (0.009 mm at r = 27.5 mm and a 3° step). The first
/// pose is one step on; the last is the full turn.
inline std::vector<Eigen::Isometry3d> twistWaypoints(const Eigen::Isometry3d& tool_pose,
                                                     const Eigen::Vector3d& axis_point_base,
                                                     const Eigen::Vector3d& axis_base, double angle_rad,
                                                     double step_rad = 0.05)
{
  std::vector<Eigen::Isometry3d> out;
  const int steps = std::max(1, int(std::ceil(std::fabs(angle_rad) / step_rad)));
  const Eigen::Vector3d axis = axis_base.normalized();
  for (int k = 1; k <= steps; ++k)
  {
    const Eigen::Isometry3d turn = Eigen::Translation3d(axis_point_base) *
                                   Eigen::AngleAxisd(angle_rad * k / steps, axis) *
                                   Eigen::Translation3d(-axis_point_base);
    out.push_back(turn * tool_pose);
  }
  return out;
}

/// The tool pushed `distance_m` along `direction_base` (a button), orientation kept.
inline std::vector<Eigen::Isometry3d> pushWaypoints(const Eigen::Isometry3d& tool_pose,
                                                    const Eigen::Vector3d& direction_base, double distance_m)
{
  Eigen::Isometry3d pose = tool_pose;
  pose.translation() += distance_m * direction_base.normalized();
  return { pose };
}

/// The tool drawn back `distance_m` against its approach direction.
inline std::vector<Eigen::Isometry3d> retractWaypoints(const Eigen::Isometry3d& tool_pose, double distance_m = 0.10)
{
  return { backedOff(tool_pose, distance_m) };
}

/// A held object carried from `pick_pose` to `place_pose`: up by `lift_m` (base +z), across at
/// that height, and down.
inline std::vector<Eigen::Isometry3d> moveObjectWaypoints(const Eigen::Isometry3d& pick_pose,
                                                          const Eigen::Isometry3d& place_pose, double lift_m = 0.10)
{
  Eigen::Isometry3d up = pick_pose, over = place_pose;
  up.translation().z() += lift_m;
  over.translation().z() += lift_m;
  return { up, over, place_pose };
}

/// A collision-free joint-space motion to a tool pose (e.g. the pre-grasp pose).
inline MotionPlanRequest toToolPose(const Eigen::Isometry3d& pose, double speed_factor = 1.0)
{
  MotionPlanRequest r;
  r.kind = MotionPlanRequest::Kind::TO_TOOL_POSE;
  r.goal_tool_pose = pose;
  r.speed_factor = speed_factor;
  return r;
}

/// The tool through `waypoints` in straight lines and slerps, touching at most `allowed_contact`.
inline MotionPlanRequest cartesian(std::vector<Eigen::Isometry3d> waypoints, std::string allowed_contact = {},
                                   double speed_factor = 1.0, double linear_speed_m_s = 0.1,
                                   double angular_speed_rad_s = 0.5)
{
  MotionPlanRequest r;
  r.kind = MotionPlanRequest::Kind::CARTESIAN;
  r.waypoints = std::move(waypoints);
  r.allowed_contact = std::move(allowed_contact);
  r.speed_factor = speed_factor;
  r.linear_speed_m_s = linear_speed_m_s;
  r.angular_speed_rad_s = angular_speed_rad_s;
  return r;
}

}  // namespace motion_requests
}  // namespace adaptive_bt
