#pragma once

#include <memory>
#include <string>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/joint_index_map.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::conditions
{
/// Task condition of a grasp (the groceries task's "firmly grasped", by gripper effort):
/// satisfied when the gripper's effort is at least the firm effort with the jaw stopped short
/// of closed (its position below `closed_position_rad`: something is between the jaws) in
/// `samples` consecutive new joint-state readings. A reading without the gripper, or with a
/// position or effort that is not a number, is not firm (and restarts the count): the task is
/// never judged done on data it cannot read.
///
/// The firm effort is `firm_effort_nm`, or `limit_fraction` of the running strategy's limit on
/// `joint` (ItemGraspStrategy's: the item's grip limit) when that is larger: a grasp whose
/// effort rises towards the item's safe grip is judged firm near it, not on the way up.
///
/// Needs JointStateSource.
/// \code
///   joint: jointGripper
///   firm_effort_nm: 0.6
///   limit_fraction: 0.45
///   closed_position_rad: -0.05   the jaw's angle above which it has closed on nothing
///   samples: 5
/// \endcode
class GripperFirmCondition : public Condition
{
public:
  ConditionKind kind() const override { return ConditionKind::TASK; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  ConditionResult onCheck(const ConditionContext& context) override;
  void onResetForAttempt() override
  {
    count_ = 0;
    last_stamp_s_ = -1.0;
  }

private:
  std::shared_ptr<JointStateSource> joints_;
  std::string joint_ = "jointGripper";
  double firm_effort_nm_ = 0.6;
  double limit_fraction_ = 0.45;
  double closed_position_rad_ = -0.05;
  int samples_ = 5;
  int count_ = 0;
  double last_stamp_s_ = -1.0;
  JointIndexMap index_;
};

}  // namespace adaptive_bt::conditions
