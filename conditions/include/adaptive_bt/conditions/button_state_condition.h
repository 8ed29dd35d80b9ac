#pragma once

#include <memory>
#include <string>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::conditions
{
/// Task condition: a latching button (an e-stop) is pressed (latched down) or released, as the
/// DeviceStateSource measures it (`DeviceReading::engaged`: in lockstep and on the robot the
/// latch tracked from the tool's position along the button's axis, never the simulator's truth).
///
/// Satisfied when the latch has read `state` in `samples` consecutive new readings. It fails
/// closed: with no reading yet, a reading older than `stale_after_s`, or a non-finite stroke,
/// the task is not done (ConditionResult::sensor_fault is set and the reason says which; the
/// runtime reads a task condition's fault as "not done").
///
/// Needs DeviceStateSource.
/// \code
///   state: pressed               pressed | released: the latch that completes the task
///   samples: 1                   consecutive readings of it
///   stale_after_s: 0.25          older device readings cannot judge
/// \endcode
class ButtonStateCondition : public Condition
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
  std::shared_ptr<DeviceStateSource> device_;
  bool want_pressed_ = true;
  int samples_ = 1;
  double stale_after_s_ = 0.25;
  int count_ = 0;
  double last_stamp_s_ = -1.0;
};

}  // namespace adaptive_bt::conditions
