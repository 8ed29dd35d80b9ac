#include "adaptive_bt/lockstep/sim_device_state_source.h"

#include <stdexcept>

namespace adaptive_bt::lockstep
{
SimDeviceStateSource::SimDeviceStateSource(std::shared_ptr<sim::Simulator> sim, std::string device)
    : sim_(std::move(sim)), device_(std::move(device))
{
  std::string known;
  for (const auto& v : sim_->config().valves)
  {
    known += (known.empty() ? "" : ", ") + v.params.name;
    if (v.params.name == device_)
      tracker_.emplace(sim_->arm(), sim_->armBaseWorld().linear().transpose() * v.axis_world);
  }
  bool is_estop = false;
  for (const auto& e : sim_->config().estops)
  {
    known += (known.empty() ? "" : ", ") + e.params.name;
    is_estop = is_estop || e.params.name == device_;
  }
  if (!tracker_ && !is_estop)
    throw std::invalid_argument("the scene has no valve or e-stop named '" + device_ + "'" +
                                (known.empty() ? std::string(" (it has none)") : "; it has: " + known));
}

DeviceReading SimDeviceStateSource::latest() const
{
  DeviceReading d;
  d.stamp_s = sim_->now();
  if (tracker_)
  {
    const sim::Simulator::JointReading& r = sim_->reading();
    const bool holding = (sim_->graspKind() == sim::Simulator::GraspKind::VALVE_HEAD_ON ||
                          sim_->graspKind() == sim::Simulator::GraspKind::VALVE_SIDE) &&
                         sim_->graspedName() == device_;
    tracker_->update(r.stamp_s, r.position_rad, holding);
    d.rotation_rad = tracker_->rotationRad();
  }
  else
  {
    const sim::EStop& e = sim_->estop(device_);
    d.stroke_m = e.stroke();
    d.engaged = e.isLatched();
  }
  return d;
}

}  // namespace adaptive_bt::lockstep
