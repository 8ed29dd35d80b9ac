#include "adaptive_bt/conditions/effort_signature_condition.h"

#include <algorithm>
#include <cmath>

#include "adaptive_bt/strategy.h"

namespace adaptive_bt::conditions
{
void EffortSignatureCondition::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  joints_ = resources.getShared<JointStateSource>(describe());
  joint_ = params.require<std::string>("joint");
  index_.setWanted({ joint_ });
  threshold_nm_ = params.require<double>("threshold_nm");
  samples_ = params.get<int>("samples", samples_);
  strategies_ = params.get<std::vector<std::string>>("strategies", {});
  if (!(threshold_nm_ > 0.0) || samples_ < 1)
    throw RuntimeError(describe() + ": threshold_nm must be positive and samples at least 1");
}

ConditionResult EffortSignatureCondition::onCheck(const ConditionContext& ctx)
{
  if (!ctx.active_strategy || (!strategies_.empty() && std::find(strategies_.begin(), strategies_.end(),
                                                                 ctx.active_strategy->name()) == strategies_.end()))
    return { false, "" };
  const JointStateReading& r = joints_->latest();
  if (!r.received() || r.stamp_s == last_stamp_s_)
    return { count_ >= samples_, "" };  // count each reading once
  last_stamp_s_ = r.stamp_s;
  const double effort = JointIndexMap::valueAt(r.effort_nm, index_.indicesIn(r.names)[0]);
  count_ = std::isfinite(effort) && std::fabs(effort) >= threshold_nm_ ? count_ + 1 : 0;
  if (count_ >= samples_)
    return { true, joint_ + " effort " + formatRounded(std::fabs(effort)) + " N·m held at or above " +
                       formatRounded(threshold_nm_) + " N·m for " + std::to_string(samples_) + " readings" };
  return { false, "" };
}

}  // namespace adaptive_bt::conditions
