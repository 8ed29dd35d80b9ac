#include "adaptive_bt/conditions/gripper_firm_condition.h"

#include <algorithm>
#include <cmath>

#include "adaptive_bt/strategy.h"

namespace adaptive_bt::conditions
{
void GripperFirmCondition::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  joints_ = resources.getShared<JointStateSource>(describe());
  joint_ = params.get<std::string>("joint", joint_);
  firm_effort_nm_ = params.get<double>("firm_effort_nm", firm_effort_nm_);
  limit_fraction_ = params.get<double>("limit_fraction", limit_fraction_);
  closed_position_rad_ = params.get<double>("closed_position_rad", closed_position_rad_);
  samples_ = params.get<int>("samples", samples_);
  if (!(firm_effort_nm_ > 0.0) || limit_fraction_ < 0.0 || limit_fraction_ > 1.0 ||
      !std::isfinite(closed_position_rad_) || samples_ < 1)
    throw RuntimeError(describe() +
                       ": firm_effort_nm must be positive, limit_fraction in [0, 1], closed_position_rad finite, "
                       "samples at least 1");
  index_.setWanted({ joint_ });
}

ConditionResult GripperFirmCondition::onCheck(const ConditionContext& ctx)
{
  double firm_nm = firm_effort_nm_;
  if (ctx.active_strategy)
    for (const auto& lim : ctx.active_strategy->effortLimits())
      if (lim.joint == joint_ && std::isfinite(lim.limit_nm))
        firm_nm = std::max(firm_nm, limit_fraction_ * lim.limit_nm);
  const JointStateReading& r = joints_->latest();
  if (!r.received() || r.stamp_s == last_stamp_s_)
    return { false, "" };  // each reading counts once
  last_stamp_s_ = r.stamp_s;
  const int i = index_.indicesIn(r.names)[0];
  const double effort = JointIndexMap::valueAt(r.effort_nm, i);
  const double position = JointIndexMap::valueAt(r.position_rad, i);
  const bool firm =
      std::isfinite(effort) && std::isfinite(position) && effort >= firm_nm && position < closed_position_rad_;
  count_ = firm ? count_ + 1 : 0;
  if (count_ < samples_)
    return { false, "" };
  return { true, joint_ + " effort " + formatRounded(effort) + " N·m at or above the firm " + formatRounded(firm_nm) +
                     " N·m with the jaw at " + formatRounded(position) + " rad (an object between the jaws) for " +
                     std::to_string(samples_) + " readings" };
}

}  // namespace adaptive_bt::conditions
