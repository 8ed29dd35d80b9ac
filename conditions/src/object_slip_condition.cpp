#include "adaptive_bt/conditions/object_slip_condition.h"

#include <cmath>

namespace adaptive_bt::conditions
{
void ObjectSlipCondition::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  joints_ = resources.getShared<JointStateSource>(describe());
  joint_ = params.get<std::string>("joint", joint_);
  closing_tolerance_rad_ = params.get<double>("closing_tolerance_rad", closing_tolerance_rad_);
  closed_position_rad_ = params.get<double>("closed_position_rad", closed_position_rad_);
  min_hold_effort_nm_ = params.get<double>("min_hold_effort_nm", min_hold_effort_nm_);
  debounce_samples_ = params.get<int>("debounce_samples", debounce_samples_);
  stale_after_s_ = params.get<double>("stale_after_s", stale_after_s_);
  if (!(closing_tolerance_rad_ > 0.0) || !std::isfinite(closed_position_rad_) || !(min_hold_effort_nm_ > 0.0) ||
      debounce_samples_ < 1 || !(stale_after_s_ > 0.0))
    throw RuntimeError(describe() +
                       ": closing_tolerance_rad, min_hold_effort_nm and stale_after_s must be positive, "
                       "closed_position_rad finite, debounce_samples at least 1");
  index_.setWanted({ joint_ });
}

ConditionResult ObjectSlipCondition::onCheck(const ConditionContext& ctx)
{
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
  const double position = JointIndexMap::valueAt(r.position_rad, i);
  const double effort = JointIndexMap::valueAt(r.effort_nm, i);
  if (!std::isfinite(position) || !std::isfinite(effort))
    return { false, "joint '" + joint_ + "' reports a non-finite position or effort", true };
  if (r.stamp_s == last_stamp_s_)
    return { over_count_ < debounce_samples_, over_count_ < debounce_samples_ ? "" : why_ };
  last_stamp_s_ = r.stamp_s;
  if (std::isnan(held_position_rad_))
    held_position_rad_ = position;
  std::string why;
  if (position > closed_position_rad_)
    why = "the jaw is closed (" + formatRounded(position) + " rad, above " + formatRounded(closed_position_rad_) +
          " rad): nothing is held";
  else if (position - held_position_rad_ > closing_tolerance_rad_)
    why = "the jaw closed " + formatRounded(position - held_position_rad_) + " rad past where it held the object (" +
          formatRounded(held_position_rad_) + " rad)";
  else if (effort > 0.0 && effort < min_hold_effort_nm_)
    why = "the grip effort fell to " + formatRounded(effort) + " N·m, below the " + formatRounded(min_hold_effort_nm_) +
          " N·m of a held object";
  over_count_ = why.empty() ? 0 : over_count_ + 1;
  if (over_count_ < debounce_samples_)
    return {};
  why_ = "object slipping: " + why + " (" + joint_ + ", " + std::to_string(debounce_samples_) + " readings)";
  return { false, why_ };
}

}  // namespace adaptive_bt::conditions
