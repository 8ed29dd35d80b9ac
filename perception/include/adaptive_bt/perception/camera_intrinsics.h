#pragma once

#include <Eigen/Core>

namespace adaptive_bt::perception
{
/// A pinhole camera without distortion (the simulated wrist camera renders none).
///
/// Pixel convention: pixel (i, j) covers [i, i+1) × [j, j+1), so its centre is at
/// (i + 0.5, j + 0.5); (cx, cy) is the principal point in that convention. The camera's
/// optical frame has z forward, x right, y down.
struct CameraIntrinsics
{
  int width = 848;
  int height = 480;
  double fx = 0.0;  ///< focal length in pixels along x
  double fy = 0.0;
  double cx = 0.0;  ///< principal point, pixels
  double cy = 0.0;

  /// The intrinsics of a camera with this resolution and full field of view (the principal
  /// point at the image centre).
  static CameraIntrinsics fromFieldOfView(int width_px, int height_px, double h_fov_rad, double v_fov_rad);

  /// Where a point of the optical frame (z > 0) lands, in pixels.
  Eigen::Vector2d project(const Eigen::Vector3d& point_camera_m) const
  {
    return { fx * point_camera_m.x() / point_camera_m.z() + cx, fy * point_camera_m.y() / point_camera_m.z() + cy };
  }
  /// The ray through a pixel position, scaled to z = 1.
  Eigen::Vector3d ray(double u_px, double v_px) const { return { (u_px - cx) / fx, (v_px - cy) / fy, 1.0 }; }
  /// True when the pixel position lies at least `margin_px` inside the image.
  bool contains(const Eigen::Vector2d& uv_px, double margin_px = 0.0) const
  {
    return uv_px.x() >= margin_px && uv_px.y() >= margin_px && uv_px.x() <= width - margin_px &&
           uv_px.y() <= height - margin_px;
  }
};

}  // namespace adaptive_bt::perception
