#include "adaptive_bt/conditions/effort_limit_condition.h"

#include <algorithm>
#include <cmath>

#include "adaptive_bt/strategy.h"

namespace adaptive_bt::conditions
{
void EffortLimitCondition::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  stale_after_s_ = params.get<double>("stale_after_s", stale_after_s_);
  debounce_samples_ = params.get<int>("debounce_samples", debounce_samples_);
  if (!(stale_after_s_ > 0.0) || debounce_samples_ < 1)
    throw RuntimeError(describe() + ": stale_after_s must be positive and debounce_samples at least 1");
  joints_ = resources.getShared<JointStateSource>(describe());
}

ConditionResult EffortLimitCondition::onCheck(const ConditionContext& ctx)
{
  if (!ctx.active_strategy)
    return {};
  const JointStateReading& r = joints_->latest();
  if (!r.received())
    return { false, "no joint state received yet", true };
  if (ctx.now_s - r.stamp_s > stale_after_s_)
    return { false,
             "joint state is stale: " + formatRounded(ctx.now_s - r.stamp_s) + " s old (limit " +
                 formatRounded(stale_after_s_) + " s)",
             true };
  const auto& limits = ctx.active_strategy->effortLimits();
  if (indexed_strategy_ != ctx.active_strategy)
  {
    std::vector<std::string> joints;
    for (const auto& lim : limits)
      joints.push_back(lim.joint);
    index_.setWanted(std::move(joints));
    indexed_strategy_ = ctx.active_strategy;
  }
  const std::vector<int>& index = index_.indicesIn(r.names);
  // The debounce counts readings, not checks: a tick that sees the same reading again
  // neither adds to the count nor clears it.
  const bool new_reading = r.stamp_s != last_counted_stamp_s_;
  for (size_t k = 0; k < limits.size(); ++k)
  {
    if (index[k] < 0)
      return { false, "joint '" + limits[k].joint + "' is missing from the joint state", true };
    const double effort = JointIndexMap::valueAt(r.effort_nm, index[k]);
    if (!std::isfinite(effort))
      return { false, "joint '" + limits[k].joint + "' reports a non-finite effort", true };
    if (std::fabs(effort) > limits[k].limit_nm)
    {
      if (new_reading)
      {
        ++over_count_;
        last_counted_stamp_s_ = r.stamp_s;
      }
      if (over_count_ >= debounce_samples_)
        return { false, limits[k].joint + " effort " + formatRounded(std::fabs(effort)) + " Nm > safe limit " +
                            formatRounded(limits[k].limit_nm) + " Nm of " + ctx.active_strategy->name() };
      return {};
    }
  }
  if (new_reading)
  {
    over_count_ = 0;
    last_counted_stamp_s_ = r.stamp_s;
  }
  return {};
}

}  // namespace adaptive_bt::conditions
