#pragma once

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/perception.h"
#include "adaptive_bt/perception/april_tag_detector.h"
#include "adaptive_bt/perception/camera_intrinsics.h"
#include "adaptive_bt/perception/device_model.h"
#include "adaptive_bt/perception/gray_image.h"
#include "adaptive_bt/perception/handle_angle_estimator.h"

namespace adaptive_bt::perception
{
struct DevicePerceiverOptions
{
  AprilTagDetectorOptions detector;  ///< the first pass (decimation 2: fast)
  /// When none of the wanted device's tags is found, the image is searched again at this
  /// decimation (0: never). At 2, tags of 4 cm are lost beyond about 0.6 m when seen
  /// obliquely (25 px across); at 1.5 every one in perception_eval's views is found.
  double fallback_quad_decimate = 1.5;
  HandleAngleOptions handle;
};

/// One image to a DeviceObservation: tags, then the device's pose from its tags, then the
/// handle's angle on the view the pose rectifies.
///
/// - The device pose in the camera comes from each of its tags seen (camera_T_tag ·
///   device_T_tag⁻¹), averaged with the tags' decision margins as weights; the pose in the
///   arm base frame is base_T_camera times that, with base_T_camera from forward kinematics
///   at the image's time.
/// - The handle angle is measured when the device has a handle and its ring lies in the image.
/// - The handle's match also finds the hub within a few centimetres of where the tags put it
///   (HandleAngleEstimator); the device's position is corrected to it.
/// - quality = the best tag's decision margin / 100 (capped at 1), times the angle match's
///   score when an angle was measured.
/// - Tags are searched for at decimation 2, and again at the fallback decimation when none
///   of the wanted device's tags was found (slower: see docs/perception.md).
///
/// Two steps, so a caller can act between them (the lockstep host injects wrong detections):
/// detectTags() then observe(); perceive() does both.
///
/// Threading: detectTags() and perceive() one thread at a time per instance (the detector's
/// state); observe() is const.
class DevicePerceiver
{
public:
  /// Throws std::invalid_argument when two devices share a name, or a tag id appears twice.
  DevicePerceiver(std::vector<DeviceModel> devices, const CameraIntrinsics& intrinsics,
                  const DevicePerceiverOptions& options = {});

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const std::vector<DeviceModel>& devices() const { return devices_; }
  /// The device of that name, or null.
  const DeviceModel* find(const std::string& device) const;
  /// "a, b and c": the known devices, for error messages.
  std::string deviceNames() const;

  /// Every tag of a known id in the image (a tag must have a size to have a pose). When
  /// `wanted_device` names a device none of whose tags the first pass found, the fallback
  /// pass's tags.
  std::vector<TagObservation> detectTags(const GrayImage& image, const std::string& wanted_device = "");

  /// The device from tags already detected in `image`. found == false with the reason in
  /// message when the device is unknown or none of its tags is among `tags`.
  DeviceObservation observe(const std::string& device, const std::vector<TagObservation>& tags, const GrayImage& image,
                            const Eigen::Isometry3d& base_T_camera) const;

  DeviceObservation perceive(const std::string& device, const GrayImage& image, const Eigen::Isometry3d& base_T_camera)
  {
    return observe(device, detectTags(image, device), image, base_T_camera);
  }

private:
  std::vector<DeviceModel> devices_;
  CameraIntrinsics intrinsics_;
  AprilTagDetector detector_;
  std::unique_ptr<AprilTagDetector> fallback_detector_;  ///< null: no second pass
  std::map<int, double> tag_size_m_;
  std::vector<std::unique_ptr<HandleAngleEstimator>> estimators_;  ///< per device; null without a handle
};

}  // namespace adaptive_bt::perception
