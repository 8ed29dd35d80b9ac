#include "adaptive_bt/conditions/valve_seated_condition.h"

#include <algorithm>
#include <cmath>

#include "adaptive_bt/strategy.h"

namespace adaptive_bt::conditions
{
void ValveSeatedCondition::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  joints_ = resources.getShared<JointStateSource>(describe());
  device_ = resources.getShared<DeviceStateSource>(describe());
  joint_names_ =
      params.get<std::vector<std::string>>("joints", { "joint1", "joint2", "joint3", "joint4", "joint5", "joint6" });
  index_.setWanted(joint_names_);
  rise_rate_nm_s_ = params.get<double>("rise_rate_nm_s", rise_rate_nm_s_);
  window_s_ = params.get<double>("window_s", window_s_);
  average_readings_ = params.get<int>("average_readings", average_readings_);
  samples_ = params.get<int>("samples", samples_);
  steady_s_ = params.get<double>("steady_s", steady_s_);
  min_speed_rad_s_ = params.get<double>("min_speed_rad_s", min_speed_rad_s_);
  min_turn_rate_rad_s_ = params.get<double>("min_turn_rate_rad_s", min_turn_rate_rad_s_);
  strategies_ = params.get<std::vector<std::string>>("strategies", {});
  if (joint_names_.empty() || !(rise_rate_nm_s_ > 0.0) || !(window_s_ > 0.0) || average_readings_ < 1 || samples_ < 1 ||
      !(steady_s_ >= window_s_) || !(min_speed_rad_s_ >= 0.0) || !(min_turn_rate_rad_s_ > 0.0))
    throw RuntimeError(describe() +
                       ": expected joints not empty, rise_rate_nm_s and window_s > 0, average_readings and samples "
                       ">= 1, steady_s >= window_s, min_speed_rad_s >= 0, min_turn_rate_rad_s > 0");
}

void ValveSeatedCondition::onResetForAttempt()
{
  history_.clear();
  count_ = 0;
  last_stamp_s_ = -1.0;
}

std::vector<double> ValveSeatedCondition::meanEffortsEndingAt(size_t last) const
{
  std::vector<double> mean(joint_names_.size(), 0.0);
  for (size_t k = last + 1 - size_t(average_readings_); k <= last; ++k)
    for (size_t j = 0; j < mean.size(); ++j)
      mean[j] += history_[k].effort_nm[j] / average_readings_;
  return mean;
}

ConditionResult ValveSeatedCondition::onCheck(const ConditionContext& ctx)
{
  if (!ctx.active_strategy || (!strategies_.empty() && std::find(strategies_.begin(), strategies_.end(),
                                                                 ctx.active_strategy->name()) == strategies_.end()))
    return { false, "" };
  const JointStateReading& r = joints_->latest();
  if (!r.received() || r.stamp_s == last_stamp_s_)
    return { false, "" };  // each reading is judged once, when it is new
  last_stamp_s_ = r.stamp_s;
  const std::vector<int>& index = index_.indicesIn(r.names);
  const DeviceReading device = device_->latest();
  if (!device.received() || !std::isfinite(device.rotation_rad))
  {
    history_.clear();
    count_ = 0;
    return { false, "" };
  }
  Reading reading { r.stamp_s, std::vector<double>(joint_names_.size()), 0.0, device.rotation_rad };
  double speed_sq = 0.0;
  for (size_t j = 0; j < index.size(); ++j)
  {
    const double effort = JointIndexMap::valueAt(r.effort_nm, index[j]);
    const double velocity = JointIndexMap::valueAt(r.velocity_rad_s, index[j]);
    if (!std::isfinite(effort) || !std::isfinite(velocity))
    {
      // Not a number: nothing can be judged across it; start again.
      history_.clear();
      count_ = 0;
      return { false, "" };
    }
    reading.effort_nm[j] = effort;
    speed_sq += velocity * velocity;
  }
  reading.speed_rad_s = std::sqrt(speed_sq);
  history_.push_back(std::move(reading));
  while (history_.size() > 2 && history_.back().stamp_s - history_[1].stamp_s >= steady_s_)
    history_.pop_front();
  const Reading& now = history_.back();
  if (now.stamp_s - history_.front().stamp_s < steady_s_ - 1e-9 || history_.size() < size_t(2 * average_readings_))
  {
    count_ = 0;
    return { false, "" };
  }
  // Steady: no reading of the last steady_s below half the mean speed, or below the minimum.
  double mean_speed = 0.0;
  for (const Reading& h : history_)
    mean_speed += h.speed_rad_s / double(history_.size());
  const bool steady =
      std::all_of(history_.begin(), history_.end(),
                  [&](const Reading& h) { return h.speed_rad_s >= std::max(0.5 * mean_speed, min_speed_rad_s_); });
  // The reading window_s before now.
  size_t then = history_.size() - 1;
  while (then > 0 && now.stamp_s - history_[then].stamp_s < window_s_ - 1e-9)
    --then;
  // Turning: the valve's rotation advanced over the whole span and over the window.
  const double span_s = now.stamp_s - history_.front().stamp_s;
  const double window_span_s = now.stamp_s - history_[then].stamp_s;
  const bool turning =
      std::fabs(now.rotation_rad - history_.front().rotation_rad) >= min_turn_rate_rad_s_ * span_s &&
      std::fabs(now.rotation_rad - history_[then].rotation_rad) >= min_turn_rate_rad_s_ * window_span_s;
  if (!steady || !turning || then + 1 < size_t(average_readings_))
  {
    count_ = 0;
    return { false, "" };
  }
  const std::vector<double> mean_now = meanEffortsEndingAt(history_.size() - 1);
  const std::vector<double> mean_then = meanEffortsEndingAt(then);
  double change_sq = 0.0;
  for (size_t j = 0; j < mean_now.size(); ++j)
    change_sq += (mean_now[j] - mean_then[j]) * (mean_now[j] - mean_then[j]);
  last_rise_nm_s_ = std::sqrt(change_sq) / (now.stamp_s - history_[then].stamp_s);
  count_ = last_rise_nm_s_ > rise_rate_nm_s_ ? count_ + 1 : 0;
  if (count_ < samples_)
    return { false, "" };
  return { true, "the joint efforts rose at " + formatRounded(last_rise_nm_s_) + " N·m/s (more than " +
                     formatRounded(rise_rate_nm_s_) + ") while " + ctx.active_strategy->name() +
                     " turned the valve steadily: seated" };
}

}  // namespace adaptive_bt::conditions
