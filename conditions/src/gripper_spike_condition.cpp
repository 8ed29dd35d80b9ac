#include "adaptive_bt/conditions/gripper_spike_condition.h"

#include <cmath>

#include "adaptive_bt/strategy.h"

namespace adaptive_bt::conditions
{
void GripperSpikeCondition::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  joints_ = resources.getShared<JointStateSource>(describe());
  joint_ = params.get<std::string>("joint", joint_);
  fraction_ = params.get<double>("fraction", fraction_);
  debounce_samples_ = params.get<int>("debounce_samples", debounce_samples_);
  stale_after_s_ = params.get<double>("stale_after_s", stale_after_s_);
  if (!(fraction_ > 0.0) || fraction_ > 1.0 || debounce_samples_ < 1 || !(stale_after_s_ > 0.0))
    throw RuntimeError(describe() +
                       ": fraction must be in (0, 1], debounce_samples at least 1, stale_after_s positive");
  index_.setWanted({ joint_ });
}

ConditionResult GripperSpikeCondition::onCheck(const ConditionContext& ctx)
{
  if (!ctx.active_strategy)
    return {};
  double limit_nm = INFINITY;
  for (const auto& lim : ctx.active_strategy->effortLimits())
    if (lim.joint == joint_)
      limit_nm = lim.limit_nm;
  if (!std::isfinite(limit_nm))
    return {};  // nothing fragile held
  const JointStateReading& r = joints_->latest();
  if (!r.received())
    return { false, "no joint state received yet", true };
  if (ctx.now_s - r.stamp_s > stale_after_s_)
    return { false,
             "joint state is stale: " + formatRounded(ctx.now_s - r.stamp_s) + " s old (limit " +
                 formatRounded(stale_after_s_) + " s)",
             true };
  const int i = index_.indicesIn(r.names)[0];
  if (i < 0)
    return { false, "joint '" + joint_ + "' is missing from the joint state", true };
  const double effort = JointIndexMap::valueAt(r.effort_nm, i);
  if (!std::isfinite(effort))
    return { false, "joint '" + joint_ + "' reports a non-finite effort", true };
  const double threshold_nm = fraction_ * limit_nm;
  if (r.stamp_s != last_stamp_s_)
  {
    last_stamp_s_ = r.stamp_s;
    over_count_ = std::fabs(effort) > threshold_nm ? over_count_ + 1 : 0;
  }
  if (over_count_ < debounce_samples_)
    return {};
  return { false, "gripper effort spike on a fragile item: " + joint_ + " effort " + formatRounded(std::fabs(effort)) +
                      " N·m > " + formatRounded(threshold_nm) + " N·m (" + formatRounded(100.0 * fraction_) +
                      " % of the item's grip limit, " + formatRounded(limit_nm) + " N·m, under " +
                      ctx.active_strategy->name() + ")" };
}

}  // namespace adaptive_bt::conditions
