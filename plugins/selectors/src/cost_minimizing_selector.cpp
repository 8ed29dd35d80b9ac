#include "adaptive_bt/selectors/cost_minimizing_selector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "adaptive_bt/joint_index_map.h"
#include "adaptive_bt/selectors/ruled_out_in_trial.h"

namespace adaptive_bt::selectors
{
namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;
/// A plan's set of used strategies is a 64-bit mask.
constexpr size_t kMaxPlannedCandidates = 64;

/// Index of each of the strategy's limited joints in the request's joint order (-1: absent).
std::vector<std::pair<int, double>> limitIndices(const SelectionRequest& req, const Strategy& s)
{
  std::vector<std::string> joints;
  for (const auto& lim : s.effortLimits())
    joints.push_back(lim.joint);
  JointIndexMap map(std::move(joints));
  const std::vector<int>& index = map.indicesIn(req.joint_names);
  std::vector<std::pair<int, double>> out;
  for (size_t k = 0; k < index.size(); ++k)
    out.emplace_back(index[k], s.effortLimits()[k].limit_nm);
  return out;
}

bool exceedsALimit(const EffortBin& bin, const std::vector<std::pair<int, double>>& limits)
{
  for (const auto& [idx, limit] : limits)
    if (idx >= 0 && size_t(idx) < bin.max_abs_effort_nm.size() && bin.max_abs_effort_nm[size_t(idx)] > limit)
      return true;
  return false;
}

StrategyProgress recordedProgress(const SelectionRequest& req, const Strategy& s)
{
  return req.store ? req.store->progress(req.view, req.task, s.name()) : StrategyProgress();
}

bool hasRecordedRate(const StrategyProgress& p)
{
  return p.productive_attempts > 0 && p.productive_progress > kEps;
}

double secondsPerProgressFrom(const StrategyProgress& p, const Strategy& s)
{
  if (hasRecordedRate(p))
    return p.productive_duration_s / p.productive_progress;
  return s.nominal().attempt_duration_s / s.nominal().progress_per_attempt;
}

double switchCostFrom(const StrategyProgress& p, const Strategy& s)
{
  return p.switch_attempts > 0 ? p.switch_duration_s / p.switch_attempts : s.nominal().overhead_s;
}

bool stateIsKnown(const TaskState& state)
{
  return state.available && std::isfinite(state.value) && std::isfinite(state.goal);
}

/// A closed interval of progress, the distance from the start state toward the goal.
struct ProgressInterval
{
  double lo = 0.0;
  double hi = 0.0;
};

/// What a strategy started at one state of X does.
struct Step
{
  enum class Kind
  {
    FINISHES,    ///< reaches the goal
    SWITCHES,    ///< stops at `next` and pays its switch
    INFEASIBLE,  ///< the data rules it out right where it would start
  };
  Kind kind = Kind::INFEASIBLE;
  double seconds = kInf;  ///< running time, plus the switch cost when it switches
  size_t next = 0;        ///< SWITCHES: the state of X where it stops
};

/// What one selection plans on (see the header for why these tables are enough).
struct PlanTables
{
  std::vector<double> states;                              ///< X, as progress, ascending; [0] = 0
  std::vector<std::vector<Step>> steps;                    ///< [candidate][state of X]
  std::vector<uint64_t> live;                              ///< [state]: feasible at it or a later one
  std::vector<std::unordered_map<uint64_t, double>> memo;  ///< [state]: used ∩ live -> best rest
};

/// The fastest way to finish from switch state `state` with strategies not in `used`.
double bestContinuation(PlanTables& t, size_t state, uint64_t used)
{
  // A used strategy that cannot start here or later cannot change the answer: dropping it
  // from the key is what keeps the memo small (polynomial without sticky bands).
  used &= t.live[state];
  auto& memo = t.memo[state];
  if (auto it = memo.find(used); it != memo.end())
    return it->second;
  double best = kInf;
  for (size_t j = 0; j < t.steps.size(); ++j)
  {
    if (used & (uint64_t(1) << j))
      continue;
    const Step& step = t.steps[j][state];
    if (step.kind == Step::Kind::FINISHES)
      best = std::min(best, step.seconds);
    else if (step.kind == Step::Kind::SWITCHES)  // next > state: the recursion moves forward only
      best = std::min(best, step.seconds + bestContinuation(t, step.next, used | (uint64_t(1) << j)));
  }
  memo.emplace(used, best);
  return best;
}

}  // namespace

double CostMinimizingSelector::secondsPerProgress(const SelectionRequest& req, const Strategy& s)
{
  return secondsPerProgressFrom(recordedProgress(req, s), s);
}

double CostMinimizingSelector::switchCost(const SelectionRequest& req, const Strategy& s)
{
  return switchCostFrom(recordedProgress(req, s), s);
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

StrategyAssessment CostMinimizingSelector::assess(const SelectionRequest& req, const Strategy& s,
                                                  const std::vector<EffortBin>& path_bins) const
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
  for (const auto& bin : path_bins)
  {
    if (bin.state_lo > hi || bin.state_hi <= lo)  // not overlapping the window [lo, hi]
      continue;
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

std::vector<double> CostMinimizingSelector::timesToFinish(const SelectionRequest& req,
                                                          const std::vector<std::vector<EffortBin>>& path_bins) const
{
  const size_t n = req.candidates.size();
  if (n > kMaxPlannedCandidates)
    throw RuntimeError(describe() + ": task '" + req.task + "' has " + std::to_string(n) +
                       " strategies; the time-to-finish planner handles at most " +
                       std::to_string(kMaxPlannedCandidates));
  const double start = req.state.value;
  const double goal = req.state.goal;
  const double total = std::fabs(goal - start);
  const bool increasing = goal >= start;

  // Per strategy, once: its rate, its switch cost, and the merged progress intervals where a
  // recorded violation lies in the window. A bin [lo, hi) is in the window of x when
  // x ∈ [lo − s_U, hi − s_L].
  std::vector<double> rate(n);
  std::vector<double> switch_s(n);
  std::vector<std::vector<ProgressInterval>> blocked(n);
  for (size_t i = 0; i < n; ++i)
  {
    const Strategy& s = *req.candidates[i];
    const StrategyProgress progress = recordedProgress(req, s);
    rate[i] = secondsPerProgressFrom(progress, s);
    if (s.parameterRange().continuous)
      rate[i] /= speedFactor(s.parameterRange(), alphas_, req.state.effort_change_nm);
    switch_s[i] = switchCostFrom(progress, s);
    const auto limits = limitIndices(req, s);
    std::vector<ProgressInterval> intervals;
    for (const auto& bin : path_bins[i])
    {
      if (!exceedsALimit(bin, limits))
        continue;
      const double x_lo = bin.state_lo - req.window_hi;
      const double x_hi = bin.state_hi - req.window_lo;
      const ProgressInterval p = increasing ? ProgressInterval { x_lo - start, x_hi - start }
                                            : ProgressInterval { start - x_hi, start - x_lo };
      if (p.hi >= 0.0)  // not wholly behind the start
        intervals.push_back(p);
    }
    std::sort(intervals.begin(), intervals.end(),
              [](const ProgressInterval& a, const ProgressInterval& b) { return a.lo < b.lo; });
    for (const auto& p : intervals)
      if (!blocked[i].empty() && p.lo <= blocked[i].back().hi)
        blocked[i].back().hi = std::max(blocked[i].back().hi, p.hi);
      else
        blocked[i].push_back(p);
  }

  // X: the start and every place a strategy can stop short of the goal.
  PlanTables t;
  t.states.push_back(0.0);
  for (const auto& intervals : blocked)
    for (const auto& p : intervals)
      if (p.lo > 0.0 && p.lo < total)
        t.states.push_back(p.lo);
  std::sort(t.states.begin(), t.states.end());
  t.states.erase(std::unique(t.states.begin(), t.states.end()), t.states.end());
  const size_t m = t.states.size();

  t.steps.assign(n, std::vector<Step>(m));
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < m; ++k)
    {
      Step& step = t.steps[i][k];
      const double here = t.states[k];
      const double remaining = total - here;
      if (remaining <= kEps)
      {
        step = { Step::Kind::FINISHES, 0.0, 0 };
        continue;
      }
      // Merged intervals are disjoint and sorted, so their ends ascend too: the first one
      // that does not end behind `here` is where this strategy stops.
      auto hit = std::partition_point(blocked[i].begin(), blocked[i].end(),
                                      [&](const ProgressInterval& p) { return p.hi < here; });
      const double distance = hit == blocked[i].end() ? kInf : std::max(0.0, hit->lo - here);
      if (distance >= remaining)
        step = { Step::Kind::FINISHES, remaining * rate[i], 0 };
      else if (distance <= kEps)
        step = { Step::Kind::INFEASIBLE, kInf, 0 };
      else  // here < hit->lo < total, so hit->lo is a state of X
        step = { Step::Kind::SWITCHES, distance * rate[i] + switch_s[i],
                 size_t(std::lower_bound(t.states.begin(), t.states.end(), hit->lo) - t.states.begin()) };
    }

  t.live.assign(m + 1, 0);
  for (size_t k = m; k-- > 0;)
  {
    t.live[k] = t.live[k + 1];
    for (size_t i = 0; i < n; ++i)
      if (t.steps[i][k].kind != Step::Kind::INFEASIBLE)
        t.live[k] |= uint64_t(1) << i;
  }
  t.memo.resize(m);

  std::vector<double> out(n, kInf);
  for (size_t i = 0; i < n; ++i)
  {
    const Step& first = t.steps[i][0];
    if (first.kind == Step::Kind::FINISHES)
      out[i] = first.seconds;
    else if (first.kind == Step::Kind::SWITCHES)
      out[i] = first.seconds + bestContinuation(t, first.next, uint64_t(1) << i);
  }
  return out;
}

Selection CostMinimizingSelector::selectWithUnknownState(const SelectionRequest& req) const
{
  Selection sel;
  double best_rate = kInf;
  for (const Strategy* s : req.candidates)
  {
    StrategyAssessment a;
    a.strategy = s->name();
    const StrategyProgress progress = recordedProgress(req, *s);
    double rate = secondsPerProgressFrom(progress, *s);
    std::string basis = hasRecordedRate(progress) ? "recorded" : "nominal";
    if (s->parameterRange().continuous)
    {
      a.parameter = s->parameterRange().low;
      rate /= a.parameter;
      basis += ", at the lowest parameter " + formatRounded(a.parameter);
    }
    if (const AttemptSummary* prev = ruledOutInTrialBy(req, s->name()))
    {
      a.feasible = false;
      a.note = "state unknown; ruled out in this trial by '" + prev->ended_by + "'";
    }
    else
    {
      a.note = "state unknown: ranked by " + formatRounded(rate) + " s per unit of progress (" + basis + ")";
      if (rate < best_rate)
      {
        best_rate = rate;
        sel.feasible = true;
        sel.strategy = s->name();
        sel.parameter = a.parameter;
      }
    }
    sel.assessments.push_back(std::move(a));
  }
  sel.reason = sel.feasible
                   ? "the task state is unknown: '" + sel.strategy + "' has the fewest seconds per unit of " +
                         "progress (" + formatRounded(best_rate) + ") among the strategies not ruled out in this trial"
                   : "the task state is unknown and every strategy was ruled out in this trial by a "
                     "strategy_switch condition";
  return sel;
}

Selection CostMinimizingSelector::onSelect(const SelectionRequest& req)
{
  if (!stateIsKnown(req.state))
    return selectWithUnknownState(req);
  // One read of each strategy's bins over the whole path serves its window and its plans.
  std::vector<std::vector<EffortBin>> path_bins(req.candidates.size());
  if (req.store)
  {
    const double path_lo = std::min(req.state.value, req.state.goal) + req.window_lo;
    const double path_hi = std::max(req.state.value, req.state.goal) + req.window_hi;
    for (size_t i = 0; i < req.candidates.size(); ++i)
      path_bins[i] = req.store->effortProfile(req.view, req.task, req.candidates[i]->name(), path_lo, path_hi);
  }
  const std::vector<double> t_est = timesToFinish(req, path_bins);
  Selection sel;
  double best = kInf;
  for (size_t i = 0; i < req.candidates.size(); ++i)
  {
    const Strategy& s = *req.candidates[i];
    StrategyAssessment a = assess(req, s, path_bins[i]);
    double speed = 1.0;
    if (s.parameterRange().continuous)
      a.parameter = speed = speedFactor(s.parameterRange(), alphas_, req.state.effort_change_nm);
    if (a.feasible)
    {
      a.t_est_s = t_est[i];
      if (!std::isfinite(a.t_est_s))
      {
        // Feasible here, but no plan reaches the goal under the data; it is still a way
        // forward, estimated without the limits ahead.
        a.t_est_s = req.state.remaining() * secondsPerProgress(req, s) / speed;
        a.note =
            "every plan that starts with it (each strategy used once) meets an effort limit before the goal; "
            "estimated as if it finished alone";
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
