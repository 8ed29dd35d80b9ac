#include "wrist_device_state_source.h"

#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt::nodelets
{
WristDeviceStateSource::WristDeviceStateSource(std::shared_ptr<const JointStateSource> joint_states,
                                               std::shared_ptr<const GripperControl> gripper,
                                               std::vector<std::string> joint_names, sim::WristValveTracker tracker)
    : joint_states_(std::move(joint_states)),
      gripper_(std::move(gripper)),
      joint_names_(std::move(joint_names)),
      tracker_(std::move(tracker)),
      q_rad_(Eigen::VectorXd::Zero(Eigen::Index(joint_names_.size())))
{
}

DeviceReading WristDeviceStateSource::latest() const
{
  const JointStateReading& r = joint_states_->latest();
  if (r.received() && r.stamp_s != tracker_.stampS())
  {
    for (size_t i = 0; i < joint_names_.size(); ++i)
    {
      size_t k = 0;
      while (k < r.names.size() && r.names[k] != joint_names_[i])
        ++k;
      if (k == r.names.size() || k >= r.position_rad.size())
        throw RuntimeError("DeviceStateSource (wrist): the joint state has no position of " + joint_names_[i] +
                           "; expected every arm joint to measure the valve's rotation through the wrist");
      q_rad_[Eigen::Index(i)] = r.position_rad[k];
    }
    tracker_.update(r.stamp_s, q_rad_, gripper_->isGrasping());
  }
  DeviceReading d;
  d.stamp_s = tracker_.stampS();
  d.rotation_rad = tracker_.rotationRad();
  return d;
}

}  // namespace adaptive_bt::nodelets
