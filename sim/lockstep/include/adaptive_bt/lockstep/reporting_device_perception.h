#pragma once

#include <functional>
#include <memory>
#include <string>

#include "adaptive_bt/perception.h"

namespace adaptive_bt::lockstep
{
/// A DevicePerception that tells `report` one line about each answer (the device, its handle
/// angle modulo its symmetry, the quality and the distance, or why it was not found) the first
/// time a caller sees it, and otherwise passes everything to `inner`. For tools that show what
/// the robot saw (sim_demo). Threading: the tick thread, like `inner`.
class ReportingDevicePerception : public DevicePerception
{
public:
  ReportingDevicePerception(std::shared_ptr<DevicePerception> inner, std::function<void(const std::string&)> report);

  std::string request(const std::string& device) override;
  State state() const override;
  const DeviceObservation& result() const override;
  void cancel() override { inner_->cancel(); }

private:
  void reportOnce() const;

  std::shared_ptr<DevicePerception> inner_;
  std::function<void(const std::string&)> report_;
  mutable bool reported_ = true;
};

}  // namespace adaptive_bt::lockstep
