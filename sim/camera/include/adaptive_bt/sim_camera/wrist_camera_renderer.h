#pragma once

#include <cstdint>
#include <memory>

#include "adaptive_bt/perception/camera_intrinsics.h"
#include "adaptive_bt/perception/gray_image.h"
#include "adaptive_bt/sim/wrist_camera_params.h"
#include "adaptive_bt/sim_camera/camera_scene.h"

namespace adaptive_bt::sim
{
/// The synthetic wrist camera: draws a CameraSnapshot as the camera would see it (OpenCV and
/// apriltag stay private to it).
///
/// What it draws, each flat shape at its true pose, nearest last, each pixel from 3 × 3
/// samples (so edges are antialiased as a lens would):
/// - behind everything a dim, smoothly shaded backdrop;
/// - each device's wall (the plane of its first tag), with printed clutter: rectangles drawn
///   once per scene seed, so they stay put from frame to frame;
/// - the device's body (a dark rectangle) and handle (bright): a needle valve's T-bar at its
///   angle, a globe valve's wheel (rim, spokes, hub), an e-stop's round head, pressed in by its
///   stroke;
/// - every tag, tag36h11 from the apriltag library's own codes (a white margin of one cell
///   around the black-bordered 8 × 8 cells; seen from behind, a tag shows blank);
/// then the frame's lighting and sensor: a gain, a black-level offset and a light gradient
/// across the image, a Gaussian blur, Gaussian noise, all drawn from the scene seed and the
/// frame index within the ranges of WristCameraParams. Nothing nearer than min_range_m is drawn.
///
/// Threading: render() is const and keeps no state; a nodelet may call it on a thread of its
/// own with a snapshot taken on the simulator's thread.
class WristCameraRenderer
{
public:
  WristCameraRenderer(const WristCameraParams& params, uint64_t scene_seed);
  ~WristCameraRenderer();
  WristCameraRenderer(const WristCameraRenderer&) = delete;
  WristCameraRenderer& operator=(const WristCameraRenderer&) = delete;

  const perception::CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const WristCameraParams& params() const { return params_; }

  /// The image of `snapshot`, stamped with its time.
  perception::GrayImage render(const CameraSnapshot& snapshot) const;
  /// The same without lighting changes, blur or noise (for tests of the geometry).
  perception::GrayImage renderClean(const CameraSnapshot& snapshot) const;

private:
  struct Family;
  perception::GrayImage draw(const CameraSnapshot& snapshot, bool effects) const;

  WristCameraParams params_;
  perception::CameraIntrinsics intrinsics_;
  uint64_t scene_seed_;
  std::unique_ptr<Family> family_;
};

}  // namespace adaptive_bt::sim
