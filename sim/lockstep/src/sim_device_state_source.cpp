#include "adaptive_bt/lockstep/sim_device_state_source.h"

namespace adaptive_bt::lockstep
{
SimDeviceStateSource::SimDeviceStateSource(std::shared_ptr<sim::Simulator> sim, std::string device)
    : sim_(std::move(sim)), device_(std::move(device))
{
  for (const auto& v : sim_->config().valves)
    is_valve_ = is_valve_ || v.params.name == device_;
  if (!is_valve_)
    sim_->estop(device_);  // throws, naming the device, when the scene has neither
}

DeviceReading SimDeviceStateSource::latest() const
{
  DeviceReading d;
  d.stamp_s = sim_->now();
  if (is_valve_)
  {
    d.rotation_rad = sim_->valve(device_).angle();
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
