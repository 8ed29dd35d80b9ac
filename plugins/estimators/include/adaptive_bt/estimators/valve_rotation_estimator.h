#pragma once

#include <memory>
#include <optional>

#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/task_state_estimator.h"

namespace adaptive_bt::estimators
{
/// Valve task state: the rotation away from tight, in rad (the paper's appendix).
///
/// Needs DeviceStateSource (rotation_rad, positive in the closing direction).
/// \code
///   mode: tighten | loosen
///   default_rotation_rad: 12.6   tighten: s while the required rotation is unknown
///   target_rotation_rad: 3.14    loosen: the requested angle (the goal)
/// \endcode
/// - tighten: s = s0 − (θ − θ0), goal 0, s0 the known initial rotation or the default. When
///   the valve is tight, the trial's raw states are shifted so the last one reads 0: the
///   estimator returns that offset (the state at completion) for the store to record.
/// - loosen: s = θ0 − θ (0 when tight), goal target_rotation_rad.
class ValveRotationEstimator : public TaskStateEstimator
{
protected:
  void onInitialize(const ParameterMap& params, const ResourceRegistry& resources) override;
  void onBeginTrial(const std::optional<double>& known_initial_state) override;
  TaskState onEstimate() const override;
  std::optional<double> onTaskCompleted() override;

private:
  std::shared_ptr<DeviceStateSource> device_;
  bool tighten_ = true;
  double default_rotation_rad_ = 12.6;
  double target_rotation_rad_ = 3.14;
  double initial_state_ = 0.0;
  bool known_ = false;
  double rotation_at_start_rad_ = 0.0;
};

}  // namespace adaptive_bt::estimators
