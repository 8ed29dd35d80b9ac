#include "sim_camera_exposure.h"

namespace adaptive_bt::nodelets
{
CameraImage SimCameraExposure::develop()
{
  perception::GrayImage drawn = renderer_->render(snapshot_);
  CameraImage image;
  image.stamp_s = snapshot_.time_s;
  image.width_px = drawn.width;
  image.height_px = drawn.height;
  image.pixels = std::move(drawn.pixels);  // no copy: the nodelet moves it on into the message
  return image;
}

}  // namespace adaptive_bt::nodelets
