#include "adaptive_bt/estimators/button_state_estimator.h"

namespace adaptive_bt::estimators
{
void ButtonStateEstimator::onInitialize(const ParameterMap& params, const ResourceRegistry& resources)
{
  const std::string mode = params.get<std::string>("mode", "press");
  if (mode != "press" && mode != "release")
    throw RuntimeError(describe() + ": mode must be 'press' or 'release', got '" + mode + "'");
  press_ = mode == "press";
  device_ = resources.getShared<DeviceStateSource>(describe());
}

TaskState ButtonStateEstimator::onEstimate() const
{
  TaskState s;
  s.value = device_->latest().engaged ? 1.0 : 0.0;
  s.goal = press_ ? 1.0 : 0.0;
  return s;
}

}  // namespace adaptive_bt::estimators
