#include "ros_joint_state_source.h"

namespace adaptive_bt::nodelets
{
const JointStateReading& RosJointStateSource::latest() const
{
  if (message_ && message_ != converted_)
  {
    converted_ = message_;
    const sensor_msgs::JointState& m = *message_;
    cached_.stamp_s = m.header.stamp.toSec();
    cached_.names = m.name;
    cached_.position_rad = m.position;
    cached_.velocity_rad_s = m.velocity;
    cached_.effort_nm = m.effort;
  }
  return cached_;
}

}  // namespace adaptive_bt::nodelets
