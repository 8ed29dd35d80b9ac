#include "adaptive_bt/conditions/button_state_condition.h"

#include <cmath>

namespace adaptive_bt::conditions
{
void ButtonStateCondition::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  const std::string state = params.get<std::string>("state", "pressed");
  if (state != "pressed" && state != "released")
    throw RuntimeError(describe() + ": state must be 'pressed' or 'released', got '" + state + "'");
  want_pressed_ = state == "pressed";
  samples_ = params.get<int>("samples", samples_);
  stale_after_s_ = params.get<double>("stale_after_s", stale_after_s_);
  if (samples_ < 1 || !(stale_after_s_ > 0.0))
    throw RuntimeError(describe() + ": samples must be at least 1 and stale_after_s positive");
  device_ = resources.getShared<DeviceStateSource>(describe());
}

ConditionResult ButtonStateCondition::onCheck(const ConditionContext& ctx)
{
  const DeviceReading r = device_->latest();
  if (!r.received())
  {
    count_ = 0;
    return { false, "no button state received yet", true };
  }
  if (ctx.now_s - r.stamp_s > stale_after_s_)
  {
    count_ = 0;
    return { false,
             "button state is stale: " + formatRounded(ctx.now_s - r.stamp_s) + " s old (limit " +
                 formatRounded(stale_after_s_) + " s)",
             true };
  }
  if (!std::isfinite(r.stroke_m))
  {
    count_ = 0;
    return { false, "button state reports a non-finite stroke", true };
  }
  if (r.stamp_s != last_stamp_s_)
  {
    last_stamp_s_ = r.stamp_s;
    count_ = r.engaged == want_pressed_ ? count_ + 1 : 0;
  }
  if (count_ < samples_)
    return { false, "" };
  return { true, std::string(want_pressed_ ? "button latched down" : "button released") + " (stroke " +
                     formatRounded(r.stroke_m * 1000.0) + " mm) for " + std::to_string(samples_) + " readings" };
}

}  // namespace adaptive_bt::conditions
