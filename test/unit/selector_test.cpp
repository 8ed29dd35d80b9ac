// Selectors against synthetic store data: feasibility windows, time estimates with switches,
// the speed factor of a continuous strategy, the fixed order, and explanations.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/selectors/cost_minimizing_selector.h"
#include "adaptive_bt/selectors/fixed_order_selector.h"
#include "adaptive_bt/strategies/subtree_strategy.h"

using namespace adaptive_bt;
using ::testing::HasSubstr;

namespace
{
std::shared_ptr<Strategy> makeStrategy(const std::string& name, std::map<std::string, std::string> params)
{
  auto s = std::make_shared<strategies::SubtreeStrategy>();
  params["tree"] = "T";
  s->initialize(name, "adaptive_bt/SubtreeStrategy", ParameterMap(params), ResourceRegistry());
  return s;
}

/// A strategy limited to 10 Nm on the wrist, nominally `seconds_per_rad`, with `extra` parameters.
std::shared_ptr<Strategy> wristStrategy(const std::string& name, double seconds_per_rad,
                                        std::map<std::string, std::string> extra = {})
{
  extra["joints"] = "wrist";
  extra["effort_limits_nm"] = "10";
  extra["nominal_attempt_duration_s"] = formatDouble(seconds_per_rad);
  extra["nominal_progress_per_attempt"] = "1";
  return makeStrategy(name, extra);
}

/// A selection of task "t" (joints wrist, elbow; window ±0.2) from `state` toward `goal`.
SelectionRequest taskRequest(const ExperienceStore& store, int64_t trial, double state, double goal,
                             std::vector<const Strategy*> candidates)
{
  SelectionRequest r;
  r.task = "t";
  r.state.value = state;
  r.state.goal = goal;
  r.candidates = std::move(candidates);
  r.store = &store;
  r.view = { trial, true };
  r.joint_names = { "wrist", "elbow" };
  r.window_lo = -0.2;
  r.window_hi = 0.2;
  return r;
}

/// A continuous strategy of speeds [0.2, 1], nominally 2 s/rad at full speed.
std::shared_ptr<Strategy> continuousMove()
{
  return wristStrategy("move", 2.0, { { "parameter_min", "0.2" }, { "parameter_max", "1.0" } });
}

struct Fixture
{
  SqliteExperienceStore store { ":memory:" };
  int64_t trial = 0;
  std::shared_ptr<Strategy> low = makeStrategy("low", { { "joints", "wrist" },
                                                        { "effort_limits_nm", "10" },
                                                        { "nominal_attempt_duration_s", "4" },
                                                        { "nominal_progress_per_attempt", "2" },
                                                        { "nominal_overhead_s", "3" } });
  std::shared_ptr<Strategy> high = makeStrategy("high", { { "joints", "wrist;elbow" },
                                                          { "effort_limits_nm", "30;40" },
                                                          { "nominal_attempt_duration_s", "10" },
                                                          { "nominal_progress_per_attempt", "1" },
                                                          { "nominal_overhead_s", "5" } });
  Fixture()
  {
    store.declareTask("t", 0.05, { "wrist", "elbow" });
    trial = store.beginTrial({ "r", "t", "C", "d", 0, 0 });
  }
  /// Low torque exceeded its wrist limit (14 Nm) between s = 0 and 0.4, and was fine above.
  void recordLowTorqueSpikeNearTight()
  {
    AttemptRecord a;
    a.trial_id = trial;
    a.task = "t";
    a.strategy = "low";
    a.start_state = 3.0;
    a.end_state = 0.0;
    a.outcome = AttemptOutcome::STRATEGY_FINISHED;
    a.cause = ReattemptCause::NOT_COUNTED;
    a.duration_s = 6.0;  // 2 s per rad
    a.joint_names = { "wrist", "elbow" };
    for (int i = 0; i <= 300; ++i)
    {
      const double s = 3.0 - 0.01 * i;
      a.samples.push_back({ 0.02 * i, s, { s < 0.4 ? 14.0 : 2.0, 1.0 } });
    }
    store.recordAttempt(a);
  }
  SelectionRequest request(double s, double goal = 0.0)
  {
    return taskRequest(store, trial, s, goal, { low.get(), high.get() });
  }
};

std::shared_ptr<StrategySelector> costSelector(std::map<std::string, std::string> params = {})
{
  auto s = std::make_shared<selectors::CostMinimizingSelector>();
  s->initialize("sel", "adaptive_bt/CostMinimizingSelector", ParameterMap(params), ResourceRegistry());
  return s;
}

/// Records that `strategy` met its wrist limit: `wrist_nm` at states in each band [lo, hi)
/// (samples 0.01 apart, off the 0.05 bin edges), as one attempt ended by an effort limit
/// that took `switch_s` (its recorded switch cost; it adds nothing to its progress rate).
void recordViolations(SqliteExperienceStore& store, int64_t trial, const std::string& strategy,
                      const std::vector<std::pair<double, double>>& bands, double switch_s, double wrist_nm = 20.0)
{
  AttemptRecord a;
  a.trial_id = trial;
  a.task = "t";
  a.strategy = strategy;
  a.outcome = AttemptOutcome::CONDITION_FIRED;
  a.cause = ReattemptCause::STRATEGY_SWITCH;
  a.ended_by = "effort_limit";
  a.duration_s = switch_s;
  a.joint_names = { "wrist", "elbow" };
  for (const auto& [lo, hi] : bands)
    for (double x = lo + 0.005; x < hi; x += 0.01)
      a.samples.push_back({ 0.0, x, { wrist_nm, 1.0 } });
  store.recordAttempt(a);
}

/// One strategy of a synthetic planning problem: progress rate, switch cost, and the state
/// bands [lo, hi) (on the 0.05 bin grid) where its wrist limit of 10 Nm was exceeded.
struct SyntheticStrategy
{
  std::string name;
  double seconds_per_rad = 1.0;
  double switch_s = 1.0;
  std::vector<std::pair<double, double>> bands;
};

/// The cost model of t_est for a task from `state` down to goal 0, written out by brute force:
/// strategy `index` runs until the first state whose window [x − 0.2, x + 0.2] meets one of its
/// bands (x = hi + 0.2 of that band, kept exact so that later comparisons on the grid are
/// exact), pays its switch cost there, and the best allowed next strategy continues. With
/// `allow_revisits` false every strategy in `used` is excluded (all no-revisit plans are
/// enumerated); with it true a memo keeps the enumeration finite.
double bruteForcePlan(const std::vector<SyntheticStrategy>& all, size_t index, double state, uint32_t used,
                      bool allow_revisits, std::map<std::pair<size_t, double>, double>* memo = nullptr)
{
  const double eps = 1e-9;
  const SyntheticStrategy& s = all[index];
  if (state <= eps)
    return 0.0;
  double stop = -std::numeric_limits<double>::infinity();
  for (const auto& [lo, hi] : s.bands)
    if (lo - 0.2 <= state)
      stop = std::max(stop, std::min(state, hi + 0.2));
  const double distance = state - stop;
  if (distance >= state)
    return state * s.seconds_per_rad;
  if (distance <= eps)
    return std::numeric_limits<double>::infinity();
  if (memo)
  {
    auto it = memo->find({ index, state });
    if (it != memo->end())
      return it->second;
  }
  double rest = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < all.size(); ++j)
    if (j != index && (allow_revisits || !(used & (1u << j))))
      rest = std::min(rest, bruteForcePlan(all, j, stop, used | (1u << j), allow_revisits, memo));
  const double total = distance * s.seconds_per_rad + s.switch_s + rest;
  if (memo)
    (*memo)[{ index, state }] = total;
  return total;
}

/// A store holding `strategies`' data in one trial: a finished sweep of [0, 5] at its rate
/// (so its recorded rate is `seconds_per_rad`) with 1 Nm outside its bands and 20 Nm inside.
struct SyntheticStore
{
  SqliteExperienceStore store { ":memory:" };
  int64_t trial = 0;
  std::vector<std::shared_ptr<Strategy>> strategies;

  explicit SyntheticStore(const std::vector<SyntheticStrategy>& all)
  {
    store.declareTask("t", 0.05, { "wrist", "elbow" });
    trial = store.beginTrial({ "r", "t", "C", "d", 0, 0 });
    for (const auto& s : all)
    {
      strategies.push_back(wristStrategy(s.name, s.seconds_per_rad));
      AttemptRecord a;
      a.trial_id = trial;
      a.task = "t";
      a.strategy = s.name;
      a.start_state = 5.0;
      a.end_state = 0.0;
      a.outcome = AttemptOutcome::STRATEGY_FINISHED;
      a.cause = ReattemptCause::NOT_COUNTED;
      a.duration_s = 5.0 * s.seconds_per_rad;
      a.joint_names = { "wrist", "elbow" };
      for (int i = 0; i < 500; ++i)
      {
        const double x = 4.995 - 0.01 * i;
        bool violates = false;
        for (const auto& [lo, hi] : s.bands)
          violates = violates || (x >= lo && x < hi);
        a.samples.push_back({ 0.0, x, { violates ? 20.0 : 1.0, 1.0 } });
      }
      store.recordAttempt(a);
      recordViolations(store, trial, s.name, {}, s.switch_s);
    }
  }
  SelectionRequest request(double state) const
  {
    std::vector<const Strategy*> candidates;
    for (const auto& s : strategies)
      candidates.push_back(s.get());
    return taskRequest(store, trial, state, 0.0, std::move(candidates));
  }
};

/// True when no number in the selection (assessments, parameter) is NaN and its texts do not
/// print one.
bool hasNoNaN(const Selection& s)
{
  if (std::isnan(s.parameter) || s.reason.find("nan") != std::string::npos)
    return false;
  for (const auto& a : s.assessments)
    if (std::isnan(a.t_est_s) || std::isnan(a.parameter) || std::isnan(a.effort_nm) || std::isnan(a.limit_nm) ||
        a.note.find("nan") != std::string::npos)
      return false;
  return true;
}

}  // namespace

TEST(CostMinimizingSelector, WithoutDataAllAreFeasibleAndNominalTimesDecide)
{
  Fixture f;
  auto sel = costSelector();
  const Selection s = sel->select(f.request(3.0));
  ASSERT_TRUE(s.feasible);
  EXPECT_EQ(s.strategy, "low");  // 2 s/rad nominal against 10 s/rad
  ASSERT_EQ(s.assessments.size(), 2u);
  EXPECT_DOUBLE_EQ(s.assessments[0].t_est_s, 3.0 * 2.0);
  EXPECT_DOUBLE_EQ(s.assessments[1].t_est_s, 3.0 * 10.0);
  EXPECT_EQ(s.assessments[0].samples, 0u);
  EXPECT_THAT(s.assessments[0].note, HasSubstr("no data"));
}

TEST(CostMinimizingSelector, RecordedEffortsInTheWindowMakeAStrategyInfeasible)
{
  Fixture f;
  f.recordLowTorqueSpikeNearTight();
  auto sel = costSelector();
  const Selection near_tight = sel->select(f.request(0.3));
  ASSERT_TRUE(near_tight.feasible);
  EXPECT_EQ(near_tight.strategy, "high");
  EXPECT_FALSE(near_tight.assessments[0].feasible);
  EXPECT_EQ(near_tight.assessments[0].limiting_joint, "wrist");
  EXPECT_DOUBLE_EQ(near_tight.assessments[0].effort_nm, 14.0);
  EXPECT_DOUBLE_EQ(near_tight.assessments[0].limit_nm, 10.0);
  EXPECT_GT(near_tight.assessments[0].samples, 0u);
  // At s = 0.65 the window [0.45, 0.85] holds no sample of the spike (s < 0.4): feasible again.
  EXPECT_EQ(sel->select(f.request(0.65)).assessments[0].feasible, true);
}

TEST(CostMinimizingSelector, TheWindowSeesWhatTheStoresWindowQueryReturns)
{
  // The selector reads each strategy's bins once over the whole path and picks the window's
  // bins out of them: the samples and the verdict must be those of a query of the window.
  Fixture f;
  f.recordLowTorqueSpikeNearTight();
  auto sel = costSelector();
  int infeasible = 0;
  for (double s = 0.0; s < 3.3; s += 0.013)
  {
    const Selection selection = sel->select(f.request(s));
    const StrategyAssessment& low = selection.assessments[0];
    uint64_t samples = 0;
    bool violates = false;
    for (const auto& bin : f.store.effortProfile(f.request(s).view, "t", "low", s - 0.2, s + 0.2))
    {
      samples += bin.samples;
      violates = violates || bin.max_abs_effort_nm[0] > 10.0;
    }
    EXPECT_EQ(low.samples, samples) << "s = " << s;
    EXPECT_EQ(low.feasible, !violates) << "s = " << s;
    infeasible += violates ? 1 : 0;
  }
  EXPECT_GT(infeasible, 10);
}

TEST(CostMinimizingSelector, TimeEstimateIncludesTheSwitchTheDataPredicts)
{
  Fixture f;
  f.recordLowTorqueSpikeNearTight();
  auto sel = costSelector();
  // From s = 3: low is feasible down to x where the spike enters the window (0.4 + 0.2 = 0.6),
  // then pays its switch cost (nominal overhead 3 s) and high finishes 0.6 rad at 10 s/rad.
  const Selection s = sel->select(f.request(3.0));
  EXPECT_EQ(s.strategy, "low");
  const double low_spp = 6.0 / 3.0;  // recorded
  EXPECT_NEAR(s.assessments[0].t_est_s, (3.0 - 0.6) * low_spp + 3.0 + 0.6 * 10.0, 1e-6);
  EXPECT_NEAR(s.assessments[1].t_est_s, 3.0 * 10.0, 1e-9);
  // From s = 0.8 the switch overhead outweighs the 0.2 rad low torque could do: high first.
  const Selection short_task = sel->select(f.request(0.8));
  EXPECT_EQ(short_task.strategy, "high");
  EXPECT_NEAR(short_task.assessments[0].t_est_s, 0.2 * low_spp + 3.0 + 0.6 * 10.0, 1e-6);
  EXPECT_NEAR(short_task.assessments[1].t_est_s, 8.0, 1e-9);
}

TEST(CostMinimizingSelector, NoFeasibleStrategyExplainsEachLimit)
{
  Fixture f;
  AttemptRecord a;
  a.trial_id = f.trial;
  a.task = "t";
  a.joint_names = { "wrist", "elbow" };
  a.outcome = AttemptOutcome::CONDITION_FIRED;
  a.cause = ReattemptCause::STRATEGY_SWITCH;
  for (const char* name : { "low", "high" })
  {
    a.strategy = name;
    a.samples = { { 0.0, 1.0, { 50.0, 50.0 } } };
    f.store.recordAttempt(a);
  }
  auto sel = costSelector();
  const Selection s = sel->select(f.request(1.0));
  EXPECT_FALSE(s.feasible);
  EXPECT_THAT(s.reason, HasSubstr("low: wrist reached 50 Nm > safe 10 Nm"));
  EXPECT_THAT(s.reason, HasSubstr("high: wrist reached 50 Nm > safe 30 Nm"));
}

TEST(CostMinimizingSelector, EstimateNeverRevisitsAStrategyAlreadyOnThePlan)
{
  // From s = 3 to 0, window ±0.2. Fast a (1 s/rad) meets a band at [2.0, 2.3), so it stops at
  // 2.5; b (10 s/rad) meets one at [1.0, 1.2) and stops at 1.4, where a would be feasible
  // again; c (100 s/rad) has no data. a→b→a would take 0.5 + 2 + 11 + 3 + 1.4 = 17.9 s, but a
  // plan uses each strategy once: a→b→c is 0.5 + 2 + 11 + 3 + 140 = 156.5 s (a→c: 252.5 s).
  Fixture f;
  auto a = wristStrategy("a", 1.0);
  auto b = wristStrategy("b", 10.0);
  auto c = wristStrategy("c", 100.0);
  recordViolations(f.store, f.trial, "a", { { 2.0, 2.3 } }, 2.0);
  recordViolations(f.store, f.trial, "b", { { 1.0, 1.2 } }, 3.0);
  SelectionRequest r = f.request(3.0);
  r.candidates = { a.get(), b.get(), c.get() };
  const Selection s = costSelector()->select(r);
  ASSERT_EQ(s.assessments.size(), 3u);
  EXPECT_NEAR(s.assessments[0].t_est_s, 156.5, 1e-6);
  // b first: 1.6 rad to 1.4 (16 s), its switch (3 s), then a finishes 1.4 rad: 20.4 s.
  EXPECT_NEAR(s.assessments[1].t_est_s, 20.4, 1e-6);
  EXPECT_NEAR(s.assessments[2].t_est_s, 300.0, 1e-6);
  EXPECT_EQ(s.strategy, "b");
}

TEST(CostMinimizingSelector, EightStrategyEstimatesEqualTheBestNoRevisitPlanByBruteForce)
{
  // Random bands, rates and switch costs for eight strategies; every t_est must equal the best
  // of all plans that use each strategy at most once, enumerated in full. The problems are made
  // so that revisiting would often pay off (a weak fast strategy is stopped by a band and is
  // feasible again below it), which is what tells the exact estimate from one that revisits.
  std::mt19937 rng(20240607);
  std::uniform_real_distribution<double> rate(1.0, 20.0);
  std::uniform_real_distribution<double> switch_cost(0.5, 5.0);
  std::uniform_int_distribution<int> band_count(0, 2);
  std::uniform_int_distribution<int> band_start_bin(0, 99);  // bins of 0.05 in [0, 5)
  std::uniform_int_distribution<int> band_bins(1, 10);
  std::uniform_int_distribution<int> start_bin(50, 97);
  int problems_where_revisiting_pays = 0;
  int finite_estimates = 0;
  for (int problem = 0; problem < 40; ++problem)
  {
    std::vector<SyntheticStrategy> all(8);
    for (size_t k = 0; k < all.size(); ++k)
    {
      all[k].name = "s" + std::to_string(k);
      all[k].seconds_per_rad = rate(rng);
      all[k].switch_s = switch_cost(rng);
      for (int n = band_count(rng); n > 0; --n)
      {
        const int lo = band_start_bin(rng);
        all[k].bands.emplace_back(0.05 * lo, 0.05 * std::min(100, lo + band_bins(rng)));
      }
    }
    // The strongest-looking strategy is slow and never limited, so some plan always finishes.
    all[7].bands.clear();
    all[7].seconds_per_rad = 50.0;
    SyntheticStore data(all);
    const double start = 0.05 * start_bin(rng) + 0.013;  // off the bin grid
    const Selection s = costSelector()->select(data.request(start));
    ASSERT_EQ(s.assessments.size(), all.size());
    bool revisiting_pays = false;
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < all.size(); ++k)
    {
      SCOPED_TRACE("problem " + std::to_string(problem) + ", strategy " + all[k].name);
      const double no_revisit = bruteForcePlan(all, k, start, 1u << k, false);
      std::map<std::pair<size_t, double>, double> memo;
      const double with_revisits = bruteForcePlan(all, k, start, 1u << k, true, &memo);
      revisiting_pays = revisiting_pays || with_revisits < no_revisit - 1e-6;
      const StrategyAssessment& a = s.assessments[k];
      if (std::isinf(no_revisit) && !a.feasible)
        continue;  // infeasible at the start state
      ASSERT_TRUE(a.feasible);
      ASSERT_TRUE(std::isfinite(no_revisit)) << "s7 can always take over";
      EXPECT_NEAR(a.t_est_s, no_revisit, 1e-6);
      best = std::min(best, no_revisit);
      finite_estimates++;
    }
    problems_where_revisiting_pays += revisiting_pays ? 1 : 0;
    ASSERT_TRUE(s.feasible);
    EXPECT_NEAR(s.assessments[size_t(s.strategy[1] - '0')].t_est_s, best, 1e-6);
  }
  RecordProperty("problems_where_revisiting_pays", problems_where_revisiting_pays);
  RecordProperty("finite_estimates", finite_estimates);
  EXPECT_GE(problems_where_revisiting_pays, 5);
  EXPECT_GE(finite_estimates, 200);
}

TEST(CostMinimizingSelector, AContinuousStrategyWithoutAFinishingPlanIsEstimatedAtItsSpeed)
{
  // One continuous strategy at speed 0.5 (α = 0.02 per Nm, 25 Nm heavier) meets a recorded
  // limit at [1.0, 1.2) on the way from 3 to 0 and nothing can take over: the estimate ignores
  // the limit, but still runs at its speed, 2 s/rad / 0.5 over 3 rad.
  Fixture f;
  auto move = continuousMove();
  recordViolations(f.store, f.trial, "move", { { 1.0, 1.2 } }, 3.0);
  SelectionRequest r = f.request(3.0);
  r.candidates = { move.get() };
  r.state.effort_change_nm = { 25.0, 0.0 };
  const Selection s = costSelector({ { "speed_alphas", "0.02" } })->select(r);
  ASSERT_TRUE(s.feasible);
  EXPECT_DOUBLE_EQ(s.parameter, 0.5);
  EXPECT_NEAR(s.assessments[0].t_est_s, 3.0 * 2.0 / 0.5, 1e-9);
  EXPECT_THAT(s.assessments[0].note, HasSubstr("meets an effort limit before the goal"));
}

TEST(CostMinimizingSelector, UnknownStateRanksByRateAndRulesOutOnlyByThisTrial)
{
  Fixture f;
  f.recordLowTorqueSpikeNearTight();  // low: 2 s/rad recorded, infeasible below s = 0.6
  auto sel = costSelector();
  SelectionRequest r = f.request(0.0);
  r.state.available = false;
  r.state.value = std::numeric_limits<double>::quiet_NaN();
  r.state.goal = std::numeric_limits<double>::quiet_NaN();
  Selection s = sel->select(r);
  ASSERT_TRUE(s.feasible);
  EXPECT_EQ(s.strategy, "low");  // 2 s/rad recorded against 10 s/rad nominal
  ASSERT_EQ(s.assessments.size(), 2u);
  for (const auto& a : s.assessments)
  {
    EXPECT_TRUE(a.feasible) << a.strategy;
    EXPECT_EQ(a.samples, 0u) << a.strategy;
    EXPECT_TRUE(std::isinf(a.t_est_s)) << a.strategy << ": no time to finish without a state";
    EXPECT_THAT(a.note, HasSubstr("state unknown")) << a.strategy;
  }
  EXPECT_THAT(s.assessments[0].note, HasSubstr("2 s per unit of progress (recorded)"));
  EXPECT_THAT(s.assessments[1].note, HasSubstr("10 s per unit of progress (nominal)"));
  EXPECT_THAT(s.reason, HasSubstr("state is unknown"));
  EXPECT_TRUE(hasNoNaN(s));

  // The value is not read: at 0.3 the data would rule low out, but an unavailable state
  // cannot place the window. Nor is a non-finite value used when `available` is left true.
  r.state.value = 0.3;
  r.state.goal = 0.0;
  EXPECT_EQ(sel->select(r).strategy, "low");
  r.state.available = true;
  r.state.value = std::numeric_limits<double>::quiet_NaN();
  s = sel->select(r);
  EXPECT_EQ(s.strategy, "low");
  EXPECT_THAT(s.assessments[0].note, HasSubstr("state unknown"));
  EXPECT_TRUE(hasNoNaN(s));

  // An attempt ended by an effort limit in this trial rules its strategy out; others do not.
  r.state.available = false;
  r.trial_attempts.push_back({ "low", AttemptOutcome::CONDITION_FIRED, ReattemptCause::REGRASP, "pose", 1, 0.5 });
  EXPECT_EQ(sel->select(r).strategy, "low");
  r.trial_attempts.push_back(
      { "low", AttemptOutcome::CONDITION_FIRED, ReattemptCause::STRATEGY_SWITCH, "effort_limit", 1, 0.5 });
  s = sel->select(r);
  EXPECT_EQ(s.strategy, "high");
  EXPECT_FALSE(s.assessments[0].feasible);
  EXPECT_THAT(s.assessments[0].note, HasSubstr("ruled out in this trial by 'effort_limit'"));
  EXPECT_THAT(s.assessments[0].note, HasSubstr("state unknown"));
  r.trial_attempts.push_back(
      { "high", AttemptOutcome::CONDITION_FIRED, ReattemptCause::STRATEGY_SWITCH, "effort_limit", 1, 0.5 });
  s = sel->select(r);
  EXPECT_FALSE(s.feasible);
  EXPECT_THAT(s.reason, HasSubstr("state is unknown and every strategy was ruled out in this trial"));
  EXPECT_TRUE(hasNoNaN(s));
}

TEST(CostMinimizingSelector, UnknownStateRunsAContinuousStrategyAtItsLowestParameter)
{
  // Without a state the load is unknown, so the speed that suits it is too: a_L, which is safe
  // for any load, and its rate at a_L ranks it (2 s/rad / 0.2 = 10 s/rad against 6 s/rad).
  Fixture f;
  auto move = continuousMove();
  auto steady = wristStrategy("steady", 6.0);
  SelectionRequest r = f.request(0.0, 1.0);
  r.candidates = { move.get(), steady.get() };
  auto sel = costSelector({ { "speed_alphas", "0.02" } });
  EXPECT_EQ(sel->select(r).strategy, "move");  // known state, no load: full speed, 2 s/rad
  r.state.available = false;
  r.state.value = r.state.goal = std::numeric_limits<double>::quiet_NaN();
  const Selection s = sel->select(r);
  EXPECT_EQ(s.strategy, "steady");
  EXPECT_DOUBLE_EQ(s.assessments[0].parameter, 0.2);
  EXPECT_THAT(s.assessments[0].note, HasSubstr("10 s per unit of progress (nominal, at the lowest parameter 0.2)"));
  EXPECT_TRUE(hasNoNaN(s));
}

TEST(CostMinimizingSelector, SpeedFactorFallsWithObjectWeight)
{
  ParameterRange range;
  range.continuous = true;
  range.low = 0.2;
  range.high = 1.0;
  const std::vector<double> alphas = { 0.05, 0.02 };
  const double empty = selectors::CostMinimizingSelector::speedFactor(range, alphas, { 0.0, 0.0 });
  const double light = selectors::CostMinimizingSelector::speedFactor(range, alphas, { 1.0, 2.0 });
  const double heavy = selectors::CostMinimizingSelector::speedFactor(range, alphas, { 6.0, 9.0 });
  const double very_heavy = selectors::CostMinimizingSelector::speedFactor(range, alphas, { -30.0, 40.0 });
  EXPECT_DOUBLE_EQ(empty, 1.0);
  EXPECT_DOUBLE_EQ(light, 1.0 - 0.05 - 0.04);
  EXPECT_DOUBLE_EQ(heavy, 1.0 - 0.3 - 0.18);
  EXPECT_DOUBLE_EQ(very_heavy, 0.2);  // a_L: the max in the appendix's formula
  EXPECT_GT(light, heavy);
}

TEST(CostMinimizingSelector, PackingThroughTheRuntimeSlowsDownForHeavierObjects)
{
  auto snapshots = std::make_shared<EffortSnapshots>();
  auto resources = std::make_shared<ResourceRegistry>();
  resources->add<EffortSnapshots>(snapshots);
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  AdaptiveRuntime runtime(resources, catalog, std::make_shared<SqliteExperienceStore>(":memory:"));
  NodeFactory factory;
  runtime.install(factory);
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
      <AdaptiveTask name="pack">
        <Selector name="cost" type="adaptive_bt/CostMinimizingSelector" speed_alphas="0.05;0.02"/>
        <Estimator name="weight" type="adaptive_bt/ObjectWeightEstimator"/>
        <Strategy name="move_to_basket" type="adaptive_bt/SubtreeStrategy" tree="MoveToBasket"
                  parameter_min="0.2" parameter_max="1.0"/>
      </AdaptiveTask>
    </BehaviorTree>
    <BehaviorTree ID="MoveToBasket"><Script code="@speed_used := parameter"/></BehaviorTree>
  </root>)";
  std::vector<double> speeds;
  for (double load_nm : { 0.5, 3.0, 12.0 })
  {
    snapshots->record("pre_lift", 0.0, { 1.0, 3.0 });
    snapshots->record("post_lift", 0.1, { 1.0 + load_nm, 3.0 + 2 * load_nm });
    auto bb = Blackboard::create();
    Tree tree = factory.createTreeFromText(xml, bb);
    ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
    speeds.push_back(bb->get<double>("speed_used"));
    EXPECT_DOUBLE_EQ(runtime.report("pack")->attempts.front().record.parameter, speeds.back());
  }
  EXPECT_DOUBLE_EQ(speeds[0], 1.0 - 0.05 * 0.5 - 0.02 * 1.0);
  EXPECT_GT(speeds[0], speeds[1]);
  EXPECT_GT(speeds[1], speeds[2]);
  EXPECT_DOUBLE_EQ(speeds[2], 0.2);
}

TEST(FixedOrderSelector, FirstNotRuledOutInTheTrial)
{
  Fixture f;
  auto sel = std::make_shared<selectors::FixedOrderSelector>();
  sel->initialize("fixed", "adaptive_bt/FixedOrderSelector",
                  ParameterMap(std::map<std::string, std::string> { { "order", "low;high" } }), ResourceRegistry());
  SelectionRequest r = f.request(1.0);
  EXPECT_EQ(sel->select(r).strategy, "low");
  // A bounded motion or a regrasp does not rule low torque out; an effort limit does.
  r.trial_attempts.push_back({ "low", AttemptOutcome::STRATEGY_FINISHED, ReattemptCause::NOT_COUNTED, "", 1, 0.5 });
  r.trial_attempts.push_back({ "low", AttemptOutcome::CONDITION_FIRED, ReattemptCause::REGRASP, "pose", 1, 0.5 });
  EXPECT_EQ(sel->select(r).strategy, "low");
  r.trial_attempts.push_back(
      { "low", AttemptOutcome::CONDITION_FIRED, ReattemptCause::STRATEGY_SWITCH, "effort_limit", 1, 0.5 });
  const Selection s = sel->select(r);
  EXPECT_EQ(s.strategy, "high");
  EXPECT_THAT(s.assessments[0].note, HasSubstr("ruled out in this trial by 'effort_limit'"));
  r.trial_attempts.push_back(
      { "high", AttemptOutcome::CONDITION_FIRED, ReattemptCause::STRATEGY_SWITCH, "effort_limit", 1, 0.5 });
  EXPECT_FALSE(sel->select(r).feasible);

  auto bad = std::make_shared<selectors::FixedOrderSelector>();
  bad->initialize("fixed", "adaptive_bt/FixedOrderSelector",
                  ParameterMap(std::map<std::string, std::string> { { "order", "low;medium" } }), ResourceRegistry());
  EXPECT_THROW(bad->select(f.request(1.0)), RuntimeError);
}

TEST(FixedOrderSelector, AnUnknownStateChangesNothing)
{
  // The baseline never reads the state: with a NaN state it selects and explains exactly as
  // with a known one, in every situation of the trial.
  Fixture f;
  f.recordLowTorqueSpikeNearTight();
  auto sel = std::make_shared<selectors::FixedOrderSelector>();
  sel->initialize("fixed", "adaptive_bt/FixedOrderSelector", ParameterMap(std::map<std::string, std::string> {}),
                  ResourceRegistry());
  SelectionRequest known = f.request(0.3);
  const std::vector<AttemptSummary> history = {
    { "low", AttemptOutcome::CONDITION_FIRED, ReattemptCause::REGRASP, "pose", 1, 0.5 },
    { "low", AttemptOutcome::CONDITION_FIRED, ReattemptCause::STRATEGY_SWITCH, "effort_limit", 1, 0.5 },
    { "high", AttemptOutcome::CONDITION_FIRED, ReattemptCause::STRATEGY_SWITCH, "effort_limit", 1, 0.5 },
  };
  for (size_t n = 0; n <= history.size(); ++n)
  {
    SCOPED_TRACE(std::to_string(n) + " earlier attempts");
    known.trial_attempts.assign(history.begin(), history.begin() + long(n));
    SelectionRequest unknown = known;
    unknown.state.available = false;
    unknown.state.value = unknown.state.goal = std::numeric_limits<double>::quiet_NaN();
    const Selection a = sel->select(known);
    const Selection b = sel->select(unknown);
    EXPECT_EQ(a.feasible, b.feasible);
    EXPECT_EQ(a.strategy, b.strategy);
    EXPECT_EQ(a.parameter, b.parameter);
    EXPECT_EQ(a.reason, b.reason);
    ASSERT_EQ(a.assessments.size(), b.assessments.size());
    for (size_t i = 0; i < a.assessments.size(); ++i)
    {
      EXPECT_EQ(a.assessments[i].feasible, b.assessments[i].feasible);
      EXPECT_EQ(a.assessments[i].note, b.assessments[i].note);
      EXPECT_EQ(a.assessments[i].samples, b.assessments[i].samples);
    }
    EXPECT_TRUE(hasNoNaN(b));
  }
  EXPECT_EQ(sel->select(known).feasible, false);
}

TEST(PluginParameters, UnknownAndMalformedParametersAreRejected)
{
  auto s = std::make_shared<selectors::CostMinimizingSelector>();
  try
  {
    s->initialize("sel", "adaptive_bt/CostMinimizingSelector",
                  ParameterMap(std::map<std::string, std::string> { { "speed_alpha", "1" } }), ResourceRegistry());
    FAIL();
  }
  catch (const RuntimeError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("selector 'sel' (adaptive_bt/CostMinimizingSelector): unknown parameter "
                                    "'speed_alpha'; known parameters: speed_alphas"));
  }
  auto t = std::make_shared<selectors::CostMinimizingSelector>();
  EXPECT_THROW(
      t->initialize("sel", "x", ParameterMap(std::map<std::string, std::string> { { "speed_alphas", "0.1;abc" } }),
                    ResourceRegistry()),
      RuntimeError);
}
