#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace adaptive_bt::perception
{
/// An 8-bit grey image, row-major with no padding (stride = width): what the wrist camera
/// renders and what the detectors read.
///
/// It owns its pixels (`pixels`), or borrows them (borrow()): a ROS nodelet reads a mono8
/// sensor_msgs/Image received as ConstPtr in place, the message kept alive by the image. The
/// detectors read data() and size(), which work for both. A borrowed image's `pixels` is empty:
/// the writing at() first copies the pixels in (own()), so writing never touches the owner's;
/// code that writes `pixels` directly calls own() first.
struct GrayImage
{
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< width × height grey levels, row by row (owned images)
  double stamp_s = -1.0;             ///< exposure time on the host's clock; < 0: unknown

  GrayImage() = default;
  GrayImage(int width_px, int height_px, std::uint8_t fill = 0)
      : width(width_px), height(height_px), pixels(std::size_t(width_px) * std::size_t(height_px), fill)
  {
  }
  /// An image over `width_px × height_px` pixels at `data` (no padding) that `owner` keeps
  /// alive: nothing is copied, and every copy of the image holds `owner`.
  static GrayImage borrow(int width_px, int height_px, const std::uint8_t* data, std::shared_ptr<const void> owner,
                          double stamp_s)
  {
    GrayImage image;
    image.width = width_px;
    image.height = height_px;
    image.stamp_s = stamp_s;
    image.borrowed_ = data;
    image.owner_ = std::move(owner);
    return image;
  }

  bool empty() const { return width <= 0 || height <= 0; }
  /// The first pixel, owned or borrowed.
  const std::uint8_t* data() const { return borrowed_ ? borrowed_ : pixels.data(); }
  /// How many pixels there are (width × height when the image is well formed).
  std::size_t size() const { return borrowed_ ? std::size_t(width) * std::size_t(height) : pixels.size(); }
  std::uint8_t at(int x, int y) const { return data()[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  std::uint8_t& at(int x, int y)
  {
    own();
    return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)];
  }
  bool isBorrowed() const { return borrowed_ != nullptr; }
  /// Makes a borrowed image own a copy of its pixels (and let go of the owner); else nothing.
  void own()
  {
    if (!borrowed_)
      return;
    pixels.assign(borrowed_, borrowed_ + size());
    borrowed_ = nullptr;
    owner_.reset();
  }

private:
  const std::uint8_t* borrowed_ = nullptr;
  std::shared_ptr<const void> owner_;
};

}  // namespace adaptive_bt::perception
