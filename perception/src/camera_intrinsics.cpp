#include "adaptive_bt/perception/camera_intrinsics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace adaptive_bt::perception
{
CameraIntrinsics CameraIntrinsics::fromFieldOfView(int width_px, int height_px, double h_fov_rad, double v_fov_rad)
{
  if (width_px <= 0 || height_px <= 0)
    throw std::invalid_argument("camera intrinsics: the image size must be positive, got " + std::to_string(width_px) +
                                " x " + std::to_string(height_px));
  if (!(h_fov_rad > 0.0 && h_fov_rad < M_PI) || !(v_fov_rad > 0.0 && v_fov_rad < M_PI))
    throw std::invalid_argument("camera intrinsics: the field of view must be in (0, pi) rad, got " +
                                std::to_string(h_fov_rad) + " x " + std::to_string(v_fov_rad));
  CameraIntrinsics k;
  k.width = width_px;
  k.height = height_px;
  k.fx = 0.5 * width_px / std::tan(0.5 * h_fov_rad);
  k.fy = 0.5 * height_px / std::tan(0.5 * v_fov_rad);
  k.cx = 0.5 * width_px;
  k.cy = 0.5 * height_px;
  return k;
}

}  // namespace adaptive_bt::perception
