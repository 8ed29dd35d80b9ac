#pragma once

#include <memory>
#include <optional>
#include <string>

#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/task_state_estimator.h"

namespace adaptive_bt::estimators
{
/// Object task state for packing: the effort change from lifting, T_obj − T_pre per joint,
/// from the EffortSnapshots a grasp strategy takes right before and after lifting. `value`
/// is Σ|ΔT| (a load index that grows with the object's weight); one unit of progress places it.
/// \code
///   pre_snapshot: pre_lift
///   post_snapshot: post_lift
/// \endcode
class ObjectWeightEstimator : public TaskStateEstimator
{
protected:
  void onInitialize(const ParameterMap& params, const ResourceRegistry& resources) override;
  void onBeginTrial(const std::optional<double>&) override {}
  TaskState onEstimate() const override;

private:
  std::shared_ptr<EffortSnapshots> snapshots_;
  std::string pre_;
  std::string post_;
};

}  // namespace adaptive_bt::estimators
