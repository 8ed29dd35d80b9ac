#include "adaptive_bt/estimators/valve_rotation_estimator.h"

#include <cmath>

namespace adaptive_bt::estimators
{
void ValveRotationEstimator::onInitialize(const ParameterMap& params, const ResourceRegistry& resources)
{
  const std::string mode = params.get<std::string>("mode", "tighten");
  if (mode != "tighten" && mode != "loosen")
    throw RuntimeError(describe() + ": mode must be 'tighten' or 'loosen', got '" + mode + "'");
  tighten_ = mode == "tighten";
  default_rotation_rad_ = params.get<double>("default_rotation_rad", default_rotation_rad_);
  target_rotation_rad_ = params.get<double>("target_rotation_rad", target_rotation_rad_);
  if (!(default_rotation_rad_ > 0.0) || !(target_rotation_rad_ > 0.0))
    throw RuntimeError(describe() + ": default_rotation_rad and target_rotation_rad must be positive");
  device_ = resources.getShared<DeviceStateSource>(describe());
}

void ValveRotationEstimator::onBeginTrial(const std::optional<double>& known)
{
  rotation_at_start_rad_ = device_->latest().rotation_rad;
  known_ = !tighten_ || known.has_value();
  initial_state_ = tighten_ ? (known ? *known : default_rotation_rad_) : 0.0;
}

TaskState ValveRotationEstimator::onEstimate() const
{
  TaskState s;
  const double turned_closed_rad = device_->latest().rotation_rad - rotation_at_start_rad_;
  s.known = known_;
  if (tighten_)
  {
    s.value = initial_state_ - turned_closed_rad;
    s.goal = 0.0;
  }
  else
  {
    s.value = -turned_closed_rad;
    s.goal = target_rotation_rad_;
  }
  return s;
}

std::optional<double> ValveRotationEstimator::onTaskCompleted()
{
  if (!tighten_)
    return std::nullopt;
  // Tight now: this trial's raw states read (raw − offset), so the last one is 0.
  return onEstimate().value;
}

}  // namespace adaptive_bt::estimators
