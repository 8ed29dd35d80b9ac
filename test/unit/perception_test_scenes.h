#pragma once

// Scenes for the perception tests: tags and devices placed in front of a camera, drawn with
// the synthetic wrist camera.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/sim_camera/camera_scene.h"
#include "adaptive_bt/sim_camera/wrist_camera_renderer.h"

namespace adaptive_bt::test
{
/// A tag on a plane facing the camera at the origin: at `position` (camera optical frame),
/// turned by `yaw_rad` about the camera's y axis and `roll_rad` about its own normal.
inline sim::AprilTagSpec tagFacingCamera(int id, double size_m, const Eigen::Vector3d& position, double yaw_rad,
                                         double roll_rad = 0.0)
{
  sim::AprilTagSpec tag;
  tag.id = id;
  tag.size_m = size_m;
  tag.pose_world = Eigen::Translation3d(position) * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ());
  return tag;
}

/// A snapshot of loose tags seen from a camera at the world origin (the world is the
/// camera's optical frame).
/// The scene's devices seen from `eye` looking at `target` (world frame), every valve's
/// handle at `handle_angle_rad`.
inline sim::CameraSnapshot deviceSnapshot(const std::vector<sim::SceneDevice>& devices, const Eigen::Vector3d& eye,
                                          const Eigen::Vector3d& target, double handle_angle_rad, uint64_t frame = 0)
{
  sim::CameraSnapshot s;
  s.frame_index = frame;
  s.world_T_camera = sim::opticalFrameLookingAt(eye, target);
  s.devices = devices;
  s.handle_angle_rad.assign(devices.size(), handle_angle_rad);
  s.push_m.assign(devices.size(), 0.0);
  return s;
}

inline sim::CameraSnapshot tagsOnlySnapshot(const std::vector<sim::AprilTagSpec>& tags, uint64_t frame = 0)
{
  sim::CameraSnapshot s;
  s.frame_index = frame;
  s.loose_tags = tags;
  return s;
}

/// A shipped scene, config/scenes/<file>.
inline sim::SceneConfig shippedScene(const std::string& file)
{
  return sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/" + file);
}

}  // namespace adaptive_bt::test
