#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "adaptive_bt/perception/camera_intrinsics.h"
#include "adaptive_bt/perception/device_model.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::sim
{
/// A device as the wrist camera sees it and perception models it, from the scene.
///
/// The device frame (DeviceObservation's): origin at a valve's hub or the centre of an e-stop
/// head's top; +z along the valve's closing axis or out of the e-stop; +x where the handle
/// points at angle 0: the x axis of the device's first tag, projected onto the handle's plane
/// (the tag marks it), or, for a device without tags, the world's up (else world x) projected.
/// A valve's handle is drawn at its simulated angle (Valve::angle(), 0 fully open) about +z.
/// A grocery item's frame: origin at the item's centre where the scene places it, +z up (the
/// world's), +x its first tag's x projected; its tags stay where the scene puts them (on the
/// table), so perception finds an item where it was set down, not where it was carried.
struct SceneDevice
{
  enum class Kind
  {
    VALVE,
    ESTOP,
    ITEM,  ///< a grocery item: only its tags are drawn (the simulator models no item body)
  };
  std::string name;
  Kind kind = Kind::VALVE;
  Eigen::Isometry3d world_T_device = Eigen::Isometry3d::Identity();
  perception::HandleModel handle;  ///< Kind::NONE for an e-stop (its head is round)
  double head_radius_m = 0.0;      ///< an e-stop's head
  /// The body behind the handle: a rectangle of these half sizes, this far behind the hub.
  Eigen::Vector2d body_half_m = Eigen::Vector2d::Zero();
  double body_depth_m = 0.0;
  /// The wall the device is mounted on: the plane of its first tag (or body_depth_m + 0.03
  /// behind the hub), along −z of the device frame.
  double wall_depth_m = 0.0;
  std::vector<AprilTagSpec> tags;  ///< the tags attached to it (world poses)
};

/// Every valve, e-stop and grocery item of the scene.
std::vector<SceneDevice> sceneDevices(const SceneConfig& scene);

/// What perception is told about those devices: their tags in the device frame and handles.
std::vector<perception::DeviceModel> deviceModels(const std::vector<SceneDevice>& devices);

/// The camera's intrinsics from its field of view.
perception::CameraIntrinsics cameraIntrinsics(const WristCameraParams& camera);

/// The optical frame in the arm base frame (link00) by forward kinematics at `q`.
Eigen::Isometry3d cameraInArmBase(const ArmModel& arm, const WristCameraParams& camera, const Eigen::VectorXd& q);

/// An optical frame (z forward, x right, y down) at `eye` looking at `target`, its image's up
/// as near to `up` as the view allows (world frame). Throws std::invalid_argument when eye
/// and target coincide or the view is along `up`.
Eigen::Isometry3d opticalFrameLookingAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                                        const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

/// Everything an image depends on at one instant, copied out of the simulator so that a
/// renderer may draw it on another thread.
struct CameraSnapshot
{
  double time_s = 0.0;
  uint64_t frame_index = 0;  ///< which frame: the seed of its noise and lighting
  Eigen::Isometry3d world_T_camera = Eigen::Isometry3d::Identity();  ///< the optical frame, truly
  std::vector<SceneDevice> devices;
  std::vector<double> handle_angle_rad;  ///< per device: a valve's handle about +z
  std::vector<double> push_m;            ///< per device: how far an e-stop's head is pressed in
  std::vector<AprilTagSpec> loose_tags;  ///< tags attached to no device (on items, the scene)
};

/// The scene now, seen from the camera where it truly is (the arm on its deflected mount).
/// `devices` is sceneDevices(sim.config()), computed once by the caller.
CameraSnapshot takeSnapshot(Simulator& sim, const std::vector<SceneDevice>& devices, uint64_t frame_index);

}  // namespace adaptive_bt::sim
