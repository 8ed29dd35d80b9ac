#pragma once

#include <string>
#include <vector>

#include "adaptive_bt/condition.h"

namespace adaptive_bt::conditions
{
/// Task condition: the task's estimated state has reached its goal (the paper's "valve
/// loosened to the requested angle": ValveRotationEstimator mode="loosen" with
/// target_rotation_rad). Not satisfied while the task has no estimator, its estimate is
/// unavailable, or its state is a default rather than known (nobody can tell the task is done).
/// \code
///   reached_when: at_least   at_least: value >= goal - tolerance; at_most: value <= goal + tolerance
///   tolerance: 0             in the state's unit
///   strategies: ""           ';'-separated; empty: any
/// \endcode
class TaskGoalReachedCondition : public Condition
{
public:
  ConditionKind kind() const override { return ConditionKind::TASK; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  ConditionResult onCheck(const ConditionContext& context) override;

private:
  bool at_least_ = true;
  double tolerance_ = 0.0;
  std::vector<std::string> strategies_;
};

}  // namespace adaptive_bt::conditions
