// Strategy selection against a store of N effort samples of one task (issue 3: under 1 ms
// for 10^6 samples, growing sublinearly with N).
//
// The store holds tightening trials of 10 attempts, 1000 samples each, alternating two
// strategies, with the per-trial offsets a tightened valve records. BM_SelectStrategy measures
// one selection as the runtime makes it between attempts (the store open, its summaries in
// memory); BM_SelectStrategyAfterOpen includes opening the file and loading the summaries,
// the cost of the first selection of a process.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <memory>
#include <random>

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

struct StoreFixture
{
  std::string path;
  int64_t last_trial = 0;
  std::shared_ptr<Strategy> low = makeStrategy("low_torque", "20;40;20;10;5;5");
  std::shared_ptr<Strategy> high = makeStrategy("high_torque", "30;60;30;30;10;10");

  explicit StoreFixture(int64_t samples)
  {
    path = (fs::temp_directory_path() /
            ("abt_bench_" + std::to_string(::getpid()) + "_" + std::to_string(samples) + ".db"))
               .string();
    fs::remove(path);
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
  ~StoreFixture() { fs::remove(path), fs::remove(path + "-wal"), fs::remove(path + "-shm"); }

  SelectionRequest request(const ExperienceStore& store) const
  {
    SelectionRequest r;
    r.task = "tighten";
    r.state.value = 6.0;
    r.state.goal = 0.0;
    r.candidates = { low.get(), high.get() };
    r.store = &store;
    r.view = { last_trial, true };
    r.joint_names = { "j1", "j2", "j3", "j4", "j5", "j6" };
    r.window_lo = -0.3;
    r.window_hi = 0.3;
    return r;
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

void BM_SelectStrategy(benchmark::State& state)
{
  StoreFixture& f = fixture(state.range(0));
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
BENCHMARK(BM_SelectStrategy)->Arg(1000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMicrosecond);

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
  fs::remove(path), fs::remove(path + "-wal"), fs::remove(path + "-shm");
}
BENCHMARK(BM_RecordAttempt1000Samples)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
