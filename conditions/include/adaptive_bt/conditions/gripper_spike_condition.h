#pragma once

#include <memory>
#include <string>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/joint_index_map.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::conditions
{
/// Strategy condition: a spike in gripper effort on a fragile item preempts the strategy before
/// the item is crushed. The item's limit is the running strategy's: its effortLimits() entry for
/// `joint` (ItemGraspStrategy puts the grasped item's grip-force limit there, through the jaw
/// lever). A strategy without a finite limit on `joint` handles nothing fragile: satisfied.
///
/// Fires when |effort| of `joint` exceeds `fraction` of that limit in `debounce_samples`
/// consecutive new readings (2 ms each on the Z1: the debounce is its latency); as a sensor
/// fault when no joint state has arrived, it is older than `stale_after_s`, or the gripper is
/// missing from it or reads a non-finite effort.
///
/// Needs JointStateSource.
/// \code
///   joint: jointGripper
///   fraction: 0.9
///   debounce_samples: 2
///   stale_after_s: 0.1
/// \endcode
class GripperSpikeCondition : public Condition
{
public:
  ConditionKind kind() const override { return ConditionKind::STRATEGY; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  ConditionResult onCheck(const ConditionContext& context) override;
  void onResetForAttempt() override
  {
    over_count_ = 0;
    last_stamp_s_ = -1.0;
  }

private:
  std::shared_ptr<JointStateSource> joints_;
  std::string joint_ = "jointGripper";
  double fraction_ = 0.9;
  int debounce_samples_ = 2;
  double stale_after_s_ = 0.1;
  int over_count_ = 0;
  double last_stamp_s_ = -1.0;
  JointIndexMap index_;
};

}  // namespace adaptive_bt::conditions
