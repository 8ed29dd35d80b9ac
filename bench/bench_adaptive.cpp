// Strategy selection against a store of N effort samples of one task (issue 3: under 1 ms
// for 10^6 samples, growing sublinearly with N).
//
// The store holds tightening trials of 10 attempts, 1000 samples each, alternating two
// strategies, with the per-trial offsets a tightened valve records. BM_SelectStrategy measures
// one selection as the runtime makes it between attempts (the store open, its summaries in
// memory); BM_SelectStrategyAfterOpen includes opening the file and loading the summaries,
// the cost of the first selection of a process.
//
// BM_SelectStrategy8Strategies (issue 7): the same 10^6 samples spread over eight strategies of
// increasing strength and decreasing speed, with two sticky bands and the rise toward tight
// violating different strategies' limits, so that a selection from s = 6 weighs plans with
// several switches and strategies that become feasible again after a band.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/selectors/cost_minimizing_selector.h"
#include "adaptive_bt/strategies/subtree_strategy.h"

using namespace adaptive_bt;
namespace fs = std::filesystem;

namespace
{
constexpr int kSamplesPerAttempt = 1000;
constexpr int kAttemptsPerTrial = 10;

std::shared_ptr<Strategy> makeStrategy(const std::string& name, const std::string& limits)
{
  auto s = std::make_shared<strategies::SubtreeStrategy>();
  s->initialize(name, "adaptive_bt/SubtreeStrategy",
                ParameterMap(std::map<std::string, std::string> {
                    { "tree", "T" }, { "joints", "j1;j2;j3;j4;j5;j6" }, { "effort_limits_nm", limits } }),
                ResourceRegistry());
  return s;
}

/// A store file of its own for one fixture (removed by removeStoreFiles()).
std::string freshStorePath(const std::string& tag, int64_t samples)
{
  const std::string path = (fs::temp_directory_path() / ("abt_bench" + tag + "_" + std::to_string(::getpid()) + "_" +
                                                         std::to_string(samples) + ".db"))
                               .string();
  fs::remove(path);
  return path;
}

void removeStoreFiles(const std::string& path)
{
  fs::remove(path), fs::remove(path + "-wal"), fs::remove(path + "-shm");
}

/// The selection the runtime makes between attempts of the tightening task, at s = 6.
SelectionRequest tighteningRequest(const ExperienceStore& store, int64_t trial, std::vector<const Strategy*> candidates)
{
  SelectionRequest r;
  r.task = "tighten";
  r.state.value = 6.0;
  r.state.goal = 0.0;
  r.candidates = std::move(candidates);
  r.store = &store;
  r.view = { trial, true };
  r.joint_names = { "j1", "j2", "j3", "j4", "j5", "j6" };
  r.window_lo = -0.3;
  r.window_hi = 0.3;
  return r;
}

struct StoreFixture
{
  std::string path;
  int64_t last_trial = 0;
  std::shared_ptr<Strategy> low = makeStrategy("low_torque", "20;40;20;10;5;5");
  std::shared_ptr<Strategy> high = makeStrategy("high_torque", "30;60;30;30;10;10");

  explicit StoreFixture(int64_t samples)
  {
    path = freshStorePath("", samples);
    SqliteExperienceStore store(path);
    store.declareTask("tighten", 0.02, { "j1", "j2", "j3", "j4", "j5", "j6" });
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 0.3);
    const int64_t attempts = std::max<int64_t>(1, samples / kSamplesPerAttempt);
    double state = 12.6;
    for (int64_t a = 0; a < attempts; ++a)
    {
      if (a % kAttemptsPerTrial == 0)
      {
        if (last_trial)
          store.recordStateOffset(last_trial, state);
        last_trial = store.beginTrial({ "bench", "tighten", "C", "needle", 1, int(a / kAttemptsPerTrial) });
        state = 12.6;
      }
      AttemptRecord r;
      r.trial_id = last_trial;
      r.task = "tighten";
      r.strategy = a % 2 ? "high_torque" : "low_torque";
      r.start_state = state;
      r.end_state = state - 1.2;
      r.outcome = AttemptOutcome::STRATEGY_FINISHED;
      r.cause = ReattemptCause::NOT_COUNTED;
      r.duration_s = 5.0;
      r.joint_names = { "j1", "j2", "j3", "j4", "j5", "j6" };
      r.samples.resize(kSamplesPerAttempt);
      for (int i = 0; i < kSamplesPerAttempt; ++i)
      {
        auto& sm = r.samples[size_t(i)];
        sm.t_s = 0.005 * i;
        sm.state = state - 1.2 * i / kSamplesPerAttempt;
        const double near_tight = sm.state < 2.0 ? 12.0 : 2.0;
        sm.effort_nm = { 5 + noise(rng), 15 + noise(rng), 5 + noise(rng), near_tight + noise(rng), 1, 1 };
      }
      store.recordAttempt(r);
      state -= 1.2;
    }
  }
  ~StoreFixture() { removeStoreFiles(path); }

  SelectionRequest request(const ExperienceStore& store) const
  {
    return tighteningRequest(store, last_trial, { low.get(), high.get() });
  }
};

std::map<int64_t, std::unique_ptr<StoreFixture>>& fixtures()
{
  static std::map<int64_t, std::unique_ptr<StoreFixture>> f;
  return f;
}

StoreFixture& fixture(int64_t samples)
{
  auto& f = fixtures()[samples];
  if (!f)
    f = std::make_unique<StoreFixture>(samples);
  return *f;
}

selectors::CostMinimizingSelector& selector()
{
  static auto s = []
  {
    auto sel = std::make_unique<selectors::CostMinimizingSelector>();
    sel->initialize("cost", "adaptive_bt/CostMinimizingSelector", ParameterMap(), ResourceRegistry());
    return sel;
  }();
  return *s;
}

/// One selection per iteration on `f`'s store, open and with its summaries in memory.
template <class Fixture>
void measureSelections(benchmark::State& state, const Fixture& f)
{
  SqliteExperienceStore store(f.path);
  const SelectionRequest req = f.request(store);
  Selection warm = selector().select(req);  // loads the summaries once, as the first selection does
  if (!warm.feasible)
    state.SkipWithError("no feasible strategy in the benchmark data");
  for (auto _ : state)
  {
    Selection s = selector().select(req);
    benchmark::DoNotOptimize(s);
  }
  state.counters["samples"] = double(store.counts().samples);
}

void BM_SelectStrategy(benchmark::State& state)
{
  measureSelections(state, fixture(state.range(0)));
}
BENCHMARK(BM_SelectStrategy)->Arg(1000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMicrosecond);

/// Eight strategies k = 0..7 on one valve: strategy k tolerates 8 + 3k Nm on j4 and takes
/// 3 + k s per attempt of 1.2 rad. The recorded j4 effort rises toward tight (s = 0) and has
/// sticky bands at s in [4.0, 4.6] (+12 Nm) and [2.4, 2.8] (+8 Nm), so weak strategies are
/// infeasible in a band and feasible again below it, and each is infeasible from its own point
/// near tight onward. An attempt whose efforts exceed its strategy's limit is recorded as ended
/// by an effort limit (the switch cost), the others as finished.
struct EightStrategyFixture
{
  static constexpr int kStrategies = 8;
  static constexpr int kAttemptsPerSweep = 6;  // 7.2 rad down to 0 in attempts of 1.2 rad
  std::string path;
  int64_t last_trial = 0;
  std::vector<std::shared_ptr<Strategy>> strategies;

  static double j4LimitNm(int k) { return 8.0 + 3.0 * k; }
  static double j4EffortNm(double state)
  {
    double effort = 4.0 + 19.0 * std::exp(-state / 1.5);
    if (state >= 4.0 && state < 4.6)
      effort += 12.0;
    if (state >= 2.4 && state < 2.8)
      effort += 8.0;
    return effort;
  }

  explicit EightStrategyFixture(int64_t samples)
  {
    for (int k = 0; k < kStrategies; ++k)
      strategies.push_back(makeStrategy("s" + std::to_string(k), "30;60;30;" + formatDouble(j4LimitNm(k)) + ";10;10"));
    path = freshStorePath("8", samples);
    SqliteExperienceStore store(path);
    store.declareTask("tighten", 0.02, { "j1", "j2", "j3", "j4", "j5", "j6" });
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.3);
    const int64_t attempts = std::max<int64_t>(1, samples / kSamplesPerAttempt);
    double state = 0.0;
    int k = 0;
    for (int64_t a = 0; a < attempts; ++a)
    {
      if (a % kAttemptsPerSweep == 0)
      {
        k = int((a / kAttemptsPerSweep) % kStrategies);
        last_trial = store.beginTrial({ "bench", "tighten", "C", "needle", 1, int(a / kAttemptsPerSweep) });
        state = 1.2 * kAttemptsPerSweep;
      }
      AttemptRecord r;
      r.trial_id = last_trial;
      r.task = "tighten";
      r.strategy = strategies[size_t(k)]->name();
      r.start_state = state;
      r.end_state = state - 1.2;
      r.joint_names = { "j1", "j2", "j3", "j4", "j5", "j6" };
      r.samples.resize(kSamplesPerAttempt);
      bool exceeded = false;
      for (int i = 0; i < kSamplesPerAttempt; ++i)
      {
        auto& sm = r.samples[size_t(i)];
        sm.t_s = 0.005 * i;
        sm.state = state - 1.2 * i / kSamplesPerAttempt;
        const double j4 = j4EffortNm(sm.state) + noise(rng);
        exceeded = exceeded || j4 > j4LimitNm(k);
        sm.effort_nm = { 5 + noise(rng), 15 + noise(rng), 5 + noise(rng), j4, 1, 1 };
      }
      r.outcome = exceeded ? AttemptOutcome::CONDITION_FIRED : AttemptOutcome::STRATEGY_FINISHED;
      r.cause = exceeded ? ReattemptCause::STRATEGY_SWITCH : ReattemptCause::NOT_COUNTED;
      r.duration_s = exceeded ? 2.0 + 0.5 * k : 3.0 + k;
      store.recordAttempt(r);
      state -= 1.2;
    }
  }
  ~EightStrategyFixture() { removeStoreFiles(path); }

  SelectionRequest request(const ExperienceStore& store) const
  {
    std::vector<const Strategy*> candidates;
    for (const auto& s : strategies)
      candidates.push_back(s.get());
    return tighteningRequest(store, last_trial, std::move(candidates));
  }
};

void BM_SelectStrategy8Strategies(benchmark::State& state)
{
  static const EightStrategyFixture f(state.range(0));
  measureSelections(state, f);
}
BENCHMARK(BM_SelectStrategy8Strategies)->Arg(1000000)->Unit(benchmark::kMicrosecond);

void BM_SelectStrategyAfterOpen(benchmark::State& state)
{
  StoreFixture& f = fixture(state.range(0));
  for (auto _ : state)
  {
    SqliteExperienceStore store(f.path);
    Selection s = selector().select(f.request(store));
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_SelectStrategyAfterOpen)->Arg(1000)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_RecordAttempt1000Samples(benchmark::State& state)
{
  const std::string path =
      (fs::temp_directory_path() / ("abt_bench_rec_" + std::to_string(::getpid()) + ".db")).string();
  fs::remove(path);
  {
    SqliteExperienceStore store(path);
    store.declareTask("tighten", 0.02, { "j1", "j2", "j3", "j4", "j5", "j6" });
    const int64_t trial = store.beginTrial({ "bench", "tighten", "C", "needle", 1, 0 });
    AttemptRecord r;
    r.trial_id = trial;
    r.task = "tighten";
    r.strategy = "low_torque";
    r.joint_names = { "j1", "j2", "j3", "j4", "j5", "j6" };
    r.samples.resize(kSamplesPerAttempt);
    for (int i = 0; i < kSamplesPerAttempt; ++i)
      r.samples[size_t(i)] = { 0.002 * i, 3.0 - 0.001 * i, { 1, 2, 3, 4, 5, 6 } };
    for (auto _ : state)
      store.recordAttempt(r);
  }
  removeStoreFiles(path);
}
BENCHMARK(BM_RecordAttempt1000Samples)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
