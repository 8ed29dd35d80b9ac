#pragma once

#include <cstdint>
#include <vector>

namespace adaptive_bt::perception
{
/// An 8-bit grey image, row-major with no padding (stride = width): what the wrist camera
/// renders and what the detectors read. A ROS nodelet fills one from a mono8 sensor_msgs/Image.
struct GrayImage
{
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< width × height grey levels, row by row
  double stamp_s = -1.0;             ///< exposure time on the host's clock; < 0: unknown

  GrayImage() = default;
  GrayImage(int width_px, int height_px, std::uint8_t fill = 0)
      : width(width_px), height(height_px), pixels(std::size_t(width_px) * std::size_t(height_px), fill)
  {
  }
  bool empty() const { return width <= 0 || height <= 0; }
  std::uint8_t at(int x, int y) const { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  std::uint8_t& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

}  // namespace adaptive_bt::perception
