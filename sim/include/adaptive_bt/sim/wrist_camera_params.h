#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

namespace adaptive_bt::sim
{
/// The wrist camera: where it sits on the arm, its image, and how images vary from frame to
/// frame. The scene's `camera:` section (every key optional; the defaults are the Z1's wrist
/// RealSense of SIM_PARAMS.md §1.6):
/// \code
///   camera:
///     parent: link06             link00 (the arm base) ... link06
///     xyz: [0.175, 0, 0.05]      the lens in the parent link (mount 0.15, 0, 0.05 + lens 0.025 x)
///     rpy: [0, 0, 0]             the camera body (x forward) in the parent link; the optical
///                                frame (z forward, x right, y down) is rpy (-pi/2, 0, -pi/2) from it
///     width: 848
///     height: 480
///     h_fov_deg: 87
///     v_fov_deg: 58
///     rate_hz: 15                frames are exposed at multiples of 1/rate_hz
///     processing_s: 0.03         from exposure to the answer (detection on the robot's computer)
///     min_range_m: 0.105         nearer than this nothing is sharp: not drawn
///     noise_sigma_grey: [1, 4]   per frame, drawn uniformly from the range: sensor noise (std dev)
///     blur_sigma_px: [0.3, 1.0]  optical blur (Gaussian std dev)
///     gain: [0.7, 1.2]           exposure / lighting level
///     offset_grey: [-15, 15]     black level
///     gradient: [0, 0.25]        strength of an uneven light across the image (fraction of the level)
/// \endcode
struct WristCameraParams
{
  std::string parent = "link06";
  Eigen::Vector3d xyz_m { 0.175, 0.0, 0.05 };
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();
  int width_px = 848;
  int height_px = 480;
  double h_fov_rad = 87.0 * M_PI / 180.0;
  double v_fov_rad = 58.0 * M_PI / 180.0;
  double rate_hz = 15.0;
  double processing_s = 0.03;
  double min_range_m = 0.105;
  std::array<double, 2> noise_sigma_grey { 1.0, 4.0 };
  std::array<double, 2> blur_sigma_px { 0.3, 1.0 };
  std::array<double, 2> gain { 0.7, 1.2 };
  std::array<double, 2> offset_grey { -15.0, 15.0 };
  std::array<double, 2> gradient { 0.0, 0.25 };

  /// The arm frame the camera is fixed to: 0 = link00 (the base), i = link0i (joint i's frame).
  int parentFrameIndex() const { return parent.size() == 6 ? parent[5] - '0' : -1; }
  /// The optical frame in the parent link.
  Eigen::Isometry3d parentToOptical() const
  {
    const Eigen::Matrix3d body = (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
    Eigen::Matrix3d body_to_optical;  // columns: optical x, y, z in the body (x forward, y left, z up)
    body_to_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = body * body_to_optical;
    t.translation() = xyz_m;
    return t;
  }
};

}  // namespace adaptive_bt::sim
