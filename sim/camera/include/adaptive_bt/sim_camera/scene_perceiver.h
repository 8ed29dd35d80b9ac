#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "adaptive_bt/perception.h"
#include "adaptive_bt/perception/camera_intrinsics.h"
#include "adaptive_bt/perception/device_perceiver.h"
#include "adaptive_bt/perception/gray_image.h"
#include "adaptive_bt/sim_camera/camera_scene.h"

namespace adaptive_bt::sim
{
/// What an image of the scene's camera tells of a device, with the scene's perception faults:
/// the one implementation of those faults, shared by lockstep (lockstep::SimDevicePerception,
/// which asks the simulator whether a fault is active) and the perception nodelet (which reads
/// the scene's fault schedule at the image's stamp).
///
/// - perception_dropout: the image is lost; dropout() is the answer.
/// - wrong_detection: perceive() reports one tag of the requested device wrongly, alternating
///   from one faulty image to the next between a wrong pose (moved 10 cm along the tag's x,
///   beyond the handle's hub search, and turned 0.35 rad about its z) and a wrong id (another
///   device's tag, else an id no device uses: the device is then not found).
///
/// Threading: one thread at a time (the detector keeps state).
class ScenePerceiver
{
public:
  /// Throws std::invalid_argument when the devices cannot be modelled (a tag id twice).
  ScenePerceiver(const std::vector<SceneDevice>& devices, const perception::CameraIntrinsics& intrinsics,
                 uint64_t scene_seed);

  /// "" for a device of the scene, else why not, naming the known ones (unknownDeviceMessage()).
  std::string checkDevice(const std::string& device) const;
  std::vector<std::string> deviceNames() const;
  const perception::DevicePerceiver& perceiver() const { return perceiver_; }

  /// The answer for an image of `stamp_s` that a perception dropout lost.
  static DeviceObservation dropout(const std::string& device, double stamp_s);

  /// `device` in `image` (exposed at image.stamp_s), with the camera's optical frame at
  /// `base_T_camera` in the arm's base frame; with `wrong_detection`, one of its tags wrong.
  DeviceObservation perceive(const std::string& device, const perception::GrayImage& image,
                             const Eigen::Isometry3d& base_T_camera, bool wrong_detection);

private:
  void corrupt(std::vector<TagObservation>& tags, const perception::DeviceModel& model);

  perception::DevicePerceiver perceiver_;
  std::mt19937_64 rng_;
  uint64_t wrong_detections_ = 0;
};

}  // namespace adaptive_bt::sim
