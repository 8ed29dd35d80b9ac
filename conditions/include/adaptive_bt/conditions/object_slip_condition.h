#pragma once

#include <memory>
#include <string>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/joint_index_map.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::conditions
{
/// Strategy condition of a place: the held object is slipping, judged from what the robot
/// measures of its gripper, never from the simulator's truth. While an object is held the jaw
/// stands still on it and the gripper pushes closed with its commanded effort; when it slips out
/// the jaw moves on towards closed and the effort falls to what moving the jaw costs. So it
/// fires when, in `debounce_samples` consecutive new readings, either
/// - the jaw has closed more than `closing_tolerance_rad` past where it stood at the attempt's
///   first reading, or it stands above `closed_position_rad` (closed on nothing); or
/// - the effort pushes closed (positive) but by less than `min_hold_effort_nm`.
/// Opening the jaw (releasing the object in the basket) moves it the other way and pushes open
/// (a negative effort): neither counts. Sensor faults: no reading, a reading older than
/// `stale_after_s`, the gripper missing from it, or its position or effort not a number.
///
/// Needs JointStateSource.
/// \code
///   joint: jointGripper
///   closing_tolerance_rad: 0.05
///   closed_position_rad: -0.05
///   min_hold_effort_nm: 0.3
///   debounce_samples: 3
///   stale_after_s: 0.1
/// \endcode
class ObjectSlipCondition : public Condition
{
public:
  ConditionKind kind() const override { return ConditionKind::STRATEGY; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  ConditionResult onCheck(const ConditionContext& context) override;
  void onResetForAttempt() override
  {
    held_position_rad_ = NAN;
    over_count_ = 0;
    last_stamp_s_ = -1.0;
  }

private:
  std::shared_ptr<JointStateSource> joints_;
  std::string joint_ = "jointGripper";
  double closing_tolerance_rad_ = 0.05;
  double closed_position_rad_ = -0.05;
  double min_hold_effort_nm_ = 0.3;
  int debounce_samples_ = 3;
  double stale_after_s_ = 0.1;
  double held_position_rad_ = NAN;
  int over_count_ = 0;
  double last_stamp_s_ = -1.0;
  std::string why_;
  JointIndexMap index_;
};

}  // namespace adaptive_bt::conditions
