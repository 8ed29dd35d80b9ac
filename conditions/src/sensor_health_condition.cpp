#include "adaptive_bt/conditions/sensor_health_condition.h"

#include <cmath>

namespace adaptive_bt::conditions
{
std::vector<double> SensorHealthCondition::perJoint(const ParameterMap& params, const std::string& name) const
{
  std::vector<double> values = params.get<std::vector<double>>(name, {});
  if (values.empty())
    return values;
  if (values.size() == 1)
    values.assign(joint_names_.size(), values.front());
  if (values.size() != joint_names_.size())
    throw RuntimeError(describe() + ": '" + name + "' has " + std::to_string(values.size()) + " values for " +
                       std::to_string(joint_names_.size()) + " joints; expected one per joint, or one for all");
  for (double v : values)
    if (std::isnan(v))
      throw RuntimeError(describe() + ": '" + name + "' has a value that is not a number");
  return values;
}

void SensorHealthCondition::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  joints_ = resources.getShared<JointStateSource>(describe());
  joint_names_ = params.require<std::vector<std::string>>("joints");
  if (joint_names_.empty())
    throw RuntimeError(describe() + ": 'joints' is empty; expected the joints to check, e.g. \"joint1;joint2\"");
  index_.setWanted(joint_names_);
  stale_after_s_ = params.get<double>("stale_after_s", stale_after_s_);
  if (!(stale_after_s_ > 0.0) || !std::isfinite(stale_after_s_))
    throw RuntimeError(describe() + ": stale_after_s must be a positive number of seconds");
  position_min_rad_ = perJoint(params, "position_min_rad");
  position_max_rad_ = perJoint(params, "position_max_rad");
  if (position_min_rad_.empty() != position_max_rad_.empty())
    throw RuntimeError(describe() + ": position_min_rad and position_max_rad go together; only one is given");
  for (size_t j = 0; j < position_min_rad_.size(); ++j)
    if (!(position_min_rad_[j] < position_max_rad_[j]))
      throw RuntimeError(describe() + ": joint '" + joint_names_[j] + "' has position_min_rad >= position_max_rad");
  position_margin_rad_ = params.get<double>("position_margin_rad", position_margin_rad_);
  if (!(position_margin_rad_ >= 0.0) || !std::isfinite(position_margin_rad_))
    throw RuntimeError(describe() + ": position_margin_rad must be a number >= 0");
  max_abs_velocity_rad_s_ = perJoint(params, "max_abs_velocity_rad_s");
  max_abs_effort_nm_ = perJoint(params, "max_abs_effort_nm");
  for (const auto* bounds : { &max_abs_velocity_rad_s_, &max_abs_effort_nm_ })
    for (double v : *bounds)
      if (!(v > 0.0))
        throw RuntimeError(describe() + ": max_abs_velocity_rad_s and max_abs_effort_nm must be positive");
}

ConditionResult SensorHealthCondition::onCheck(const ConditionContext& ctx)
{
  const JointStateReading& r = joints_->latest();
  const auto fault = [](std::string reason) { return ConditionResult { false, std::move(reason), true }; };
  if (!r.received())
    return fault("no joint state received yet");
  if (!std::isfinite(r.stamp_s) || ctx.now_s - r.stamp_s > stale_after_s_)
    return fault("joint state is stale: " + formatRounded(ctx.now_s - r.stamp_s) + " s old (limit " +
                 formatRounded(stale_after_s_) + " s)");
  const std::vector<int>& index = index_.indicesIn(r.names);
  for (size_t j = 0; j < joint_names_.size(); ++j)
  {
    const std::string& joint = joint_names_[j];
    if (index[j] < 0)
      return fault("joint '" + joint + "' is missing from the joint state");
    const double position = JointIndexMap::valueAt(r.position_rad, index[j]);
    const double velocity = JointIndexMap::valueAt(r.velocity_rad_s, index[j]);
    const double effort = JointIndexMap::valueAt(r.effort_nm, index[j]);
    if (!std::isfinite(position) || !std::isfinite(velocity) || !std::isfinite(effort))
      return fault("joint '" + joint + "' reports a value that is not a number (position " + formatRounded(position) +
                   " rad, velocity " + formatRounded(velocity) + " rad/s, effort " + formatRounded(effort) + " Nm)");
    if (!position_min_rad_.empty() && (position < position_min_rad_[j] - position_margin_rad_ ||
                                       position > position_max_rad_[j] + position_margin_rad_))
      return fault("joint '" + joint + "' position " + formatRounded(position) + " rad is out of its range [" +
                   formatRounded(position_min_rad_[j]) + ", " + formatRounded(position_max_rad_[j]) + "] rad (margin " +
                   formatRounded(position_margin_rad_) + " rad)");
    if (!max_abs_velocity_rad_s_.empty() && std::fabs(velocity) > max_abs_velocity_rad_s_[j])
      return fault("joint '" + joint + "' velocity " + formatRounded(velocity) + " rad/s is beyond the sensor's ±" +
                   formatRounded(max_abs_velocity_rad_s_[j]) + " rad/s");
    if (!max_abs_effort_nm_.empty() && std::fabs(effort) > max_abs_effort_nm_[j])
      return fault("joint '" + joint + "' effort " + formatRounded(effort) + " Nm is beyond the sensor's ±" +
                   formatRounded(max_abs_effort_nm_[j]) + " Nm");
  }
  return {};
}

}  // namespace adaptive_bt::conditions
