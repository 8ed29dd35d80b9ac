#include "tf_device_state_source.h"

#include <cmath>

namespace adaptive_bt::nodelets
{
namespace
{
/// tf frame ids may carry a leading '/' (tf1 style).
std::string bare(const std::string& frame)
{
  return !frame.empty() && frame.front() == '/' ? frame.substr(1) : frame;
}
}  // namespace

TfDeviceStateSource::TfDeviceStateSource(std::string parent_frame, std::string child_frame,
                                         const Eigen::Vector3d& axis_parent)
    : parent_(bare(parent_frame)), child_(bare(child_frame)), axis_(axis_parent.normalized())
{
}

void TfDeviceStateSource::update(const tf2_msgs::TFMessage::ConstPtr& message)
{
  for (const auto& t : message->transforms)
  {
    if (bare(t.child_frame_id) != child_ || bare(t.header.frame_id) != parent_)
      continue;
    const auto& q = t.transform.rotation;
    // For a rotation by θ about the unit axis a, the quaternion is (cos θ/2, a sin θ/2).
    const double along = q.x * axis_.x() + q.y * axis_.y() + q.z * axis_.z();
    const double wrapped = 2.0 * std::atan2(along, q.w);
    if (!have_angle_)
    {
      reading_.rotation_rad = wrapped;
      have_angle_ = true;
    }
    else
    {
      // The handle turns far less than half a turn between two frames (100 Hz).
      reading_.rotation_rad += std::remainder(wrapped - last_wrapped_rad_, 2.0 * M_PI);
    }
    last_wrapped_rad_ = wrapped;
    reading_.stamp_s = t.header.stamp.toSec();
  }
}

}  // namespace adaptive_bt::nodelets
