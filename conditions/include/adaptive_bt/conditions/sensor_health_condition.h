#pragma once

#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/joint_index_map.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::conditions
{
/// Strategy condition, fail-safe: the joint-state stream is usable. Fires when no reading has
/// arrived, when the latest is older than `stale_after_s`, when a checked joint is missing
/// from it, when any of its position, velocity or effort is not a number, or when it is out of
/// the range the sensor can report (`position_min_rad`/`position_max_rad` widened by
/// `position_margin_rad`, `max_abs_velocity_rad_s`, `max_abs_effort_nm`). Every firing is a
/// sensor fault (ConditionResult::sensor_fault): the strategy is halted in that tick, the
/// attempt is not counted, and the next one waits until the stream is usable again
/// (docs/adaptive.md, "When a sensor fails"). The reason names the joint, the value and the
/// bound.
///
/// Needs JointStateSource. The range bounds are optional; a list has one value per joint of
/// `joints`, or one value for all of them.
/// \code
///   joints: "joint1;joint2;..."          the joints checked (required)
///   stale_after_s: 0.1
///   position_min_rad: "-2.6;0;..."       with position_max_rad; absent: not checked
///   position_max_rad: "2.6;2.9;..."
///   position_margin_rad: 0.05            how far past a limit a reading may be (encoder, overshoot)
///   max_abs_velocity_rad_s: "3.1"        absent: not checked
///   max_abs_effort_nm: "33;66;..."       the sensor's range; absent: not checked
/// \endcode
class SensorHealthCondition : public Condition
{
public:
  ConditionKind kind() const override { return ConditionKind::STRATEGY; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  ConditionResult onCheck(const ConditionContext& context) override;

private:
  /// `name`'s list, one value per joint (a single value repeats); empty when absent.
  std::vector<double> perJoint(const ParameterMap& params, const std::string& name) const;

  std::shared_ptr<JointStateSource> joints_;
  std::vector<std::string> joint_names_;
  double stale_after_s_ = 0.1;
  std::vector<double> position_min_rad_, position_max_rad_;
  double position_margin_rad_ = 0.05;
  std::vector<double> max_abs_velocity_rad_s_;
  std::vector<double> max_abs_effort_nm_;
  JointIndexMap index_;
};

}  // namespace adaptive_bt::conditions
