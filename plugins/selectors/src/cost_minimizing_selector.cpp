#include "adaptive_bt/selectors/cost_minimizing_selector.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace adaptive_bt::selectors
{
namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;

/// Index of each of the strategy's limited joints in the request's joint order (-1: absent).
std::vector<std::pair<int, double>> limitIndices(const SelectionRequest& req, const Strategy& s)
{
  std::vector<std::pair<int, double>> out;
  for (const auto& lim : s.effortLimits())
  {
    auto it = std::find(req.joint_names.begin(), req.joint_names.end(), lim.joint);
    out.emplace_back(it == req.joint_names.end() ? -1 : int(it - req.joint_names.begin()), lim.limit_nm);
  }
  return out;
}

/// Bins whose recorded efforts exceed a limit of `s`.
std::vector<EffortBin> violatingBins(const SelectionRequest& req, const Strategy& s, double lo, double hi)
{
  std::vector<EffortBin> out;
  if (!req.store)
    return out;
  const auto limits = limitIndices(req, s);
  for (auto& bin : req.store->effortProfile(req.view, req.task, s.name(), lo, hi))
  {
    for (const auto& [idx, limit] : limits)
      if (idx >= 0 && size_t(idx) < bin.max_abs_effort_nm.size() && bin.max_abs_effort_nm[size_t(idx)] > limit)
      {
        out.push_back(std::move(bin));
        break;
      }
  }
  return out;
}

}  // namespace

double CostMinimizingSelector::secondsPerProgress(const SelectionRequest& req, const Strategy& s)
{
  if (req.store)
  {
    const StrategyProgress p = req.store->progress(req.view, req.task, s.name());
    if (p.productive_attempts > 0 && p.productive_progress > kEps)
      return p.productive_duration_s / p.productive_progress;
  }
  return s.nominal().attempt_duration_s / s.nominal().progress_per_attempt;
}

double CostMinimizingSelector::switchCost(const SelectionRequest& req, const Strategy& s)
{
  if (req.store)
  {
    const StrategyProgress p = req.store->progress(req.view, req.task, s.name());
    if (p.switch_attempts > 0)
      return p.switch_duration_s / p.switch_attempts;
  }
  return s.nominal().overhead_s;
}

double CostMinimizingSelector::speedFactor(const ParameterRange& range, const std::vector<double>& alphas,
                                           const std::vector<double>& effort_change_nm)
{
  double load = 0.0;
  for (size_t i = 0; i < alphas.size() && i < effort_change_nm.size(); ++i)
    if (std::isfinite(effort_change_nm[i]))
      load += alphas[i] * std::fabs(effort_change_nm[i]);
  const double a_high = std::max(range.low, 1.0 - load);
  return std::clamp(a_high, range.low, range.high);
}

void CostMinimizingSelector::onInitialize(const ParameterMap& params, const ResourceRegistry&)
{
  alphas_ = params.get<std::vector<double>>("speed_alphas", {});
  for (double a : alphas_)
    if (!(a >= 0.0))
      throw RuntimeError(describe() + ": speed_alphas must all be >= 0");
}

StrategyAssessment CostMinimizingSelector::assess(const SelectionRequest& req, const Strategy& s) const
{
  StrategyAssessment a;
  a.strategy = s.name();
  if (!req.store)
  {
    a.note = "no experience store: nominal";
    return a;
  }
  const double lo = req.state.value + req.window_lo;
  const double hi = req.state.value + req.window_hi;
  const auto limits = limitIndices(req, s);
  double worst_ratio = 0.0;
  for (const auto& bin : req.store->effortProfile(req.view, req.task, s.name(), lo, hi))
  {
    a.samples += bin.samples;
    for (size_t k = 0; k < limits.size(); ++k)
    {
      const auto [idx, limit] = limits[k];
      if (idx < 0 || size_t(idx) >= bin.max_abs_effort_nm.size())
        continue;
      const double effort = bin.max_abs_effort_nm[size_t(idx)];
      if (effort > limit && effort / limit > worst_ratio)
      {
        worst_ratio = effort / limit;
        a.feasible = false;
        a.limiting_joint = s.effortLimits()[k].joint;
        a.effort_nm = effort;
        a.limit_nm = limit;
      }
    }
  }
  if (a.samples == 0)
    a.note = "no data in the window: feasible, nominal where no rate is recorded";
  return a;
}

double CostMinimizingSelector::timeToFinish(const SelectionRequest& req, size_t index, double state, int depth) const
{
  const Strategy& s = *req.candidates[index];
  const double goal = req.state.goal;
  const double remaining = std::fabs(goal - state);
  if (remaining <= kEps)
    return 0.0;
  const double dir = goal >= state ? 1.0 : -1.0;
  double spp = secondsPerProgress(req, s);
  if (s.parameterRange().continuous)
    spp /= speedFactor(s.parameterRange(), alphas_, req.state.effort_change_nm);

  // The first state x on the path where a recorded violation lies in x's window: a bin
  // [lo, hi) is in the window of x when x ∈ [lo − s_U, hi − s_L].
  const double path_lo = std::min(state, goal) + req.window_lo;
  const double path_hi = std::max(state, goal) + req.window_hi;
  double hit_distance = kInf;
  for (const auto& bin : violatingBins(req, s, path_lo, path_hi))
  {
    const double x_lo = bin.state_lo - req.window_hi;
    const double x_hi = bin.state_hi - req.window_lo;
    double d;
    if (dir > 0)
    {
      if (x_hi < state)
        continue;
      d = std::max(0.0, x_lo - state);
    }
    else
    {
      if (x_lo > state)
        continue;
      d = std::max(0.0, state - x_hi);
    }
    hit_distance = std::min(hit_distance, d);
  }
  if (hit_distance >= remaining)
    return remaining * spp;
  if (hit_distance <= kEps || depth + 1 >= int(req.candidates.size()))
  {
    if (hit_distance <= kEps)
      return kInf;
  }
  const double switch_at = state + dir * hit_distance;
  double rest = kInf;
  if (depth + 1 < int(req.candidates.size()))
    for (size_t j = 0; j < req.candidates.size(); ++j)
      if (j != index)
        rest = std::min(rest, timeToFinish(req, j, switch_at, depth + 1));
  return hit_distance * spp + switchCost(req, s) + rest;
}

Selection CostMinimizingSelector::onSelect(const SelectionRequest& req)
{
  Selection sel;
  double best = kInf;
  for (size_t i = 0; i < req.candidates.size(); ++i)
  {
    const Strategy& s = *req.candidates[i];
    StrategyAssessment a = assess(req, s);
    if (s.parameterRange().continuous)
      a.parameter = speedFactor(s.parameterRange(), alphas_, req.state.effort_change_nm);
    if (a.feasible)
    {
      a.t_est_s = timeToFinish(req, i, req.state.value, 0);
      if (!std::isfinite(a.t_est_s))
      {
        // Feasible here, but the data says it becomes infeasible at once and nothing else can
        // take over; still the only way forward.
        a.t_est_s = std::fabs(req.state.goal - req.state.value) * secondsPerProgress(req, s);
        a.note = "becomes infeasible right away; no other strategy can continue";
      }
      if (a.t_est_s < best)
      {
        best = a.t_est_s;
        sel.feasible = true;
        sel.strategy = s.name();
        sel.parameter = a.parameter;
      }
    }
    sel.assessments.push_back(std::move(a));
  }
  if (sel.feasible)
  {
    sel.reason = "'" + sel.strategy + "' has the lowest estimated time to finish (" + formatRounded(best) +
                 " s) among the feasible strategies at s=" + formatRounded(req.state.value);
  }
  else
  {
    std::string why;
    for (const auto& a : sel.assessments)
      why += (why.empty() ? "" : "; ") + a.strategy + ": " + a.limiting_joint + " reached " +
             formatRounded(a.effort_nm) + " Nm > safe " + formatRounded(a.limit_nm) + " Nm";
    sel.reason =
        "every strategy exceeds a safe effort limit near s=" + formatRounded(req.state.value) + " (" + why + ")";
  }
  return sel;
}

}  // namespace adaptive_bt::selectors
