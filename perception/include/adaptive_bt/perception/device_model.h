#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "adaptive_bt/perception/handle_model.h"

namespace adaptive_bt::perception
{
/// What perception knows of a device before it looks: which tags mark it and where, and its
/// handle. The device frame is DeviceObservation's (origin at the hub, +z the device axis,
/// +x the handle at angle 0).
struct DeviceModel
{
  struct Tag
  {
    int id = -1;
    double size_m = 0.0;                                             ///< edge of the black square
    Eigen::Isometry3d device_T_tag = Eigen::Isometry3d::Identity();  ///< the tag's frame in the device frame
  };
  std::string name;
  std::vector<Tag> tags;
  HandleModel handle;
};

}  // namespace adaptive_bt::perception
