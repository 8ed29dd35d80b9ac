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
    return { false, "no joint state received yet" };
  if (ctx.now_s - r.stamp_s > stale_after_s_)
    return { false, "joint state is stale: " + formatRounded(ctx.now_s - r.stamp_s) + " s old (limit " +
                        formatRounded(stale_after_s_) + " s)" };
  const auto& limits = ctx.active_strategy->effortLimits();
  if (cached_strategy_ != ctx.active_strategy || cached_names_ != r.names)
  {
    cached_strategy_ = ctx.active_strategy;
    cached_names_ = r.names;
    cached_index_.clear();
    for (const auto& lim : limits)
    {
      auto it = std::find(r.names.begin(), r.names.end(), lim.joint);
      cached_index_.push_back(it == r.names.end() ? -1 : int(it - r.names.begin()));
    }
  }
  for (size_t k = 0; k < limits.size(); ++k)
  {
    const int idx = cached_index_[k];
    if (idx < 0 || size_t(idx) >= r.effort_nm.size())
      return { false, "joint '" + limits[k].joint + "' is missing from the joint state" };
    const double effort = r.effort_nm[size_t(idx)];
    if (!std::isfinite(effort))
      return { false, "joint '" + limits[k].joint + "' reports a non-finite effort" };
    if (std::fabs(effort) > limits[k].limit_nm)
    {
      if (++over_count_ >= debounce_samples_)
        return { false, limits[k].joint + " effort " + formatRounded(std::fabs(effort)) + " Nm > safe limit " +
                            formatRounded(limits[k].limit_nm) + " Nm of " + ctx.active_strategy->name() };
      return {};
    }
  }
  over_count_ = 0;
  return {};
}

}  // namespace adaptive_bt::conditions
