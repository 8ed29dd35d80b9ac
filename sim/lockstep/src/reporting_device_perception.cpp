#include "adaptive_bt/lockstep/reporting_device_perception.h"

#include <cstdio>

namespace adaptive_bt::lockstep
{
ReportingDevicePerception::ReportingDevicePerception(std::shared_ptr<DevicePerception> inner,
                                                     std::function<void(const std::string&)> report)
    : inner_(std::move(inner)), report_(std::move(report))
{
}

std::string ReportingDevicePerception::request(const std::string& device)
{
  const std::string why = inner_->request(device);
  reported_ = !why.empty();
  return why;
}

DevicePerception::State ReportingDevicePerception::state() const
{
  reportOnce();
  return inner_->state();
}

const DeviceObservation& ReportingDevicePerception::result() const
{
  reportOnce();
  return inner_->result();
}

void ReportingDevicePerception::reportOnce() const
{
  if (reported_ || !report_)
    return;
  const State s = inner_->state();
  if (s == State::PENDING || s == State::IDLE)
    return;
  reported_ = true;
  const DeviceObservation& o = inner_->result();
  char line[320];
  if (s == State::SUCCEEDED)
    std::snprintf(
        line, sizeof line,
        "perceived %s: handle angle %.3f rad (modulo %.3f), quality %.2f, %zu tag(s), %.3f m from the arm base",
        o.device.c_str(), o.handle_angle_rad, o.handle_symmetry_rad, o.quality, o.tags.size(),
        o.pose_base.translation().norm());
  else
    std::snprintf(line, sizeof line, "perception %s: %s", toStr(s), o.message.c_str());
  report_(line);
}

}  // namespace adaptive_bt::lockstep
