#pragma once

#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/joint_index_map.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::conditions
{
/// Task condition from an effort signature (the paper's "valve is tight"): satisfied when
/// |effort| of `joint` stays at or above `threshold_nm` for `samples` consecutive checks while
/// one of `strategies` runs (any strategy when empty).
///
/// Needs JointStateSource.
/// \code
///   joint: joint6
///   threshold_nm: 3.2
///   samples: 5
///   strategies: "strong"        ';'-separated; empty: any
/// \endcode
class EffortSignatureCondition : public Condition
{
public:
  ConditionKind kind() const override { return ConditionKind::TASK; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  ConditionResult onCheck(const ConditionContext& context) override;
  void onResetForAttempt() override { count_ = 0; }

private:
  std::shared_ptr<JointStateSource> joints_;
  std::string joint_;
  double threshold_nm_ = 1.0;
  int samples_ = 5;
  std::vector<std::string> strategies_;
  int count_ = 0;
  double last_stamp_s_ = -1.0;
  JointIndexMap index_;
};

}  // namespace adaptive_bt::conditions
