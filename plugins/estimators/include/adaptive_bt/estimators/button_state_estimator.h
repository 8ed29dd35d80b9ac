#pragma once

#include <memory>
#include <optional>
#include <string>

#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/task_state_estimator.h"

namespace adaptive_bt::estimators
{
/// Button task state: 1 when latched down, 0 when released (a known binary state).
/// \code
///   mode: press | release        the goal: 1 for press, 0 for release
/// \endcode
/// Needs DeviceStateSource (engaged).
class ButtonStateEstimator : public TaskStateEstimator
{
protected:
  void onInitialize(const ParameterMap& params, const ResourceRegistry& resources) override;
  void onBeginTrial(const std::optional<double>&) override {}
  TaskState onEstimate() const override;

private:
  std::shared_ptr<DeviceStateSource> device_;
  bool press_ = true;
};

}  // namespace adaptive_bt::estimators
