#pragma once

#include <memory>
#include <string>

#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::lockstep
{
/// One device of the simulator as a DeviceStateSource: a valve's handle rotation (closing
/// positive) or an e-stop's stroke and latch, stamped with the simulated time. Throws
/// std::out_of_range naming the device when the scene has no valve or e-stop of that name.
class SimDeviceStateSource : public DeviceStateSource
{
public:
  SimDeviceStateSource(std::shared_ptr<sim::Simulator> sim, std::string device);
  DeviceReading latest() const override;

private:
  std::shared_ptr<sim::Simulator> sim_;
  std::string device_;
  bool is_valve_ = false;
};

}  // namespace adaptive_bt::lockstep
