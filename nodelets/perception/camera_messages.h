#pragma once

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <algorithm>
#include <memory>
#include <string>

#include "adaptive_bt/perception/camera_intrinsics.h"
#include "adaptive_bt/perception/gray_image.h"

namespace adaptive_bt::nodelets
{
/// The pinhole of a camera_info in perception's pixel convention: CameraInfo puts pixel centres
/// at integers, perception at +0.5 (camera_intrinsics.h), so the principal point moves by half a
/// pixel (left as it is, every pose came out 0.45 px off). "" or why it cannot be used.
inline std::string intrinsicsFromCameraInfo(const sensor_msgs::CameraInfo& info, perception::CameraIntrinsics& out)
{
  if (info.width == 0 || info.height == 0 || !(info.K[0] > 0.0) || !(info.K[4] > 0.0))
    return "camera_info of " + std::to_string(info.width) + " x " + std::to_string(info.height) + " px with fx " +
           std::to_string(info.K[0]) + ", fy " + std::to_string(info.K[4]) +
           "; expected a size and positive focal lengths";
  for (double d : info.D)
    if (d != 0.0)
      return "camera_info has distortion (" + info.distortion_model +
             "); perception expects a rectified image (a pinhole without distortion)";
  out.width = int(info.width);
  out.height = int(info.height);
  out.fx = info.K[0];
  out.fy = info.K[4];
  out.cx = info.K[2] + 0.5;
  out.cy = info.K[5] + 0.5;
  return "";
}

/// A mono8 image as a GrayImage. Without row padding (the hardware nodelet's images) the
/// GrayImage borrows the message's pixels, keeping the message alive: no copy. Padded rows are
/// copied without their padding. "" or why the image cannot be used.
inline std::string grayFromImage(const sensor_msgs::ImageConstPtr& image, perception::GrayImage& out)
{
  if (image->encoding != "mono8" && image->encoding != "8UC1")
    return "the image is " + image->encoding + "; perception reads mono8";
  if (image->step < image->width || image->data.size() < size_t(image->step) * image->height)
    return "the image's " + std::to_string(image->data.size()) + " bytes do not hold " + std::to_string(image->height) +
           " rows of " + std::to_string(image->step) + " bytes (" + std::to_string(image->width) + " px wide)";
  const double stamp_s = image->header.stamp.toSec();
  if (image->step == image->width)
  {
    // The deleter holds the message: the pixels live as long as any copy of the image.
    std::shared_ptr<const void> owner(image.get(), [keep = image](const void*) {});
    out = perception::GrayImage::borrow(int(image->width), int(image->height), image->data.data(), std::move(owner),
                                        stamp_s);
    return "";
  }
  out = perception::GrayImage(int(image->width), int(image->height));
  out.stamp_s = stamp_s;
  for (uint32_t row = 0; row < image->height; ++row)
    std::copy_n(image->data.begin() + long(size_t(row) * image->step), image->width,
                out.pixels.begin() + long(size_t(row) * image->width));
  return "";
}

}  // namespace adaptive_bt::nodelets
