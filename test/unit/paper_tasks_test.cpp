// The paper's tasks in lockstep, as `sim_demo --task` runs them (docs/tasks.md): each task's
// adaptive tree and its baseline (the same AdaptiveTask with the fixed-order selector) from the
// task's default scene, with the shipped plugins and the generic robot actions. The simulator's
// truth (valve tight, opened, e-stop latched) says whether the task was done; the robot never
// reads it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/lockstep/lockstep_host.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/sim/scene.h"

using namespace adaptive_bt;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

namespace
{
struct TaskRunResult
{
  NodeStatus status = NodeStatus::IDLE;
  double simulated_s = 0.0;
  std::vector<AttemptRecord> attempts;
  int damage_events = 0;
  bool valve_tight = false;
  double valve_rotation_from_closed_rad = 0.0;
  bool estop_latched = false;
  int items_damaged_or_dropped = 0;
  std::string story;  ///< one line per attempt, for failure messages
};

std::string treePath(const std::string& task, bool baseline)
{
  return std::string(ABT_SOURCE_DIR) + "/trees/tasks/" + task + (baseline ? "_baseline" : "_adaptive") + ".xml";
}

TaskRunResult runTask(const std::string& task, const std::string& tree_path, uint64_t seed = 1)
{
  sim::SceneConfig scene = sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/" + task + ".yaml");
  scene.seed = seed;
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  lockstep::LockstepHostOptions options;
  options.store = std::make_shared<SqliteExperienceStore>(":memory:");  // no earlier trials, as in ablation B
  if (!scene.valves.empty())
    options.device = scene.valves.front().params.name;
  else if (!scene.estops.empty())
    options.device = scene.estops.front().params.name;
  lockstep::LockstepHost host(scene, catalog, options);
  createShippedNodeLibrary("adaptive_bt/RobotActionsLibrary")
      ->registerNodes(host.factory(), "adaptive_bt/RobotActionsLibrary", host.resources());
  Tree tree = host.loadTree(tree_path);
  const auto run = host.run(tree, 300.0);
  TaskRunResult r;
  r.status = run.status;
  r.simulated_s = run.simulated_s;
  for (const auto& name : host.runtime().taskNames())
    for (const auto& a : host.runtime().report(name)->attempts)
    {
      r.attempts.push_back(a.record);
      r.story += a.record.strategy + ": " + toStr(a.record.outcome) + " " + a.record.reason + "\n";
    }
  sim::Simulator& sim = host.simulator();
  r.damage_events = sim.damageEvents();
  if (!scene.valves.empty())
  {
    const sim::Valve& v = sim.valve(scene.valves.front().params.name);
    r.valve_tight = v.isTight();
    r.valve_rotation_from_closed_rad = v.rotationToClosed();
  }
  if (!scene.estops.empty())
    r.estop_latched = sim.estop(scene.estops.front().params.name).isLatched();
  for (const auto& i : scene.items)
    r.items_damaged_or_dropped += sim.item(i.params.name).damaged || sim.item(i.params.name).dropped;
  return r;
}

/// The strategies in the order they ran, consecutive repeats merged (attempts of one strategy
/// in a row are one stretch of it).
std::vector<std::string> stretches(const std::vector<AttemptRecord>& attempts)
{
  std::vector<std::string> out;
  for (const auto& a : attempts)
    if (out.empty() || out.back() != a.strategy)
      out.push_back(a.strategy);
  return out;
}

/// The task's adaptive tree with one strategy element removed, written beside the build.
std::string treeWithout(const std::string& task, const std::string& strategy)
{
  std::ifstream in(treePath(task, false));
  std::stringstream text;
  text << in.rdbuf();
  const std::regex element("<Strategy name=\"" + strategy + "\"[^>]*/>");
  const std::string edited = std::regex_replace(text.str(), element, "");
  EXPECT_NE(edited, text.str()) << "no strategy " << strategy << " in " << task;
  const std::string path = ::testing::TempDir() + task + "_without_" + strategy + ".xml";
  std::ofstream(path) << edited;
  return path;
}
}  // namespace

class EveryPaperTask : public ::testing::TestWithParam<std::tuple<std::string, bool>>
{
};

TEST_P(EveryPaperTask, SucceedsFromItsDefaultSceneWithoutDamage)
{
  const auto& [task, baseline] = GetParam();
  const TaskRunResult r = runTask(task, treePath(task, baseline));
  ASSERT_EQ(r.status, NodeStatus::SUCCESS) << r.story;
  EXPECT_EQ(r.damage_events, 0);
  if (task == "needle_valve_tighten" || task == "globe_valve_tighten")
    EXPECT_TRUE(r.valve_tight);
  if (task == "groceries_packing")
    EXPECT_EQ(r.items_damaged_or_dropped, 0);
  if (task == "needle_valve_loosen")  // opened by the requested 3 rad, from the simulator's truth
    EXPECT_NEAR(r.valve_rotation_from_closed_rad, 3.0, 0.05);
  if (task == "estop_press")
    EXPECT_TRUE(r.estop_latched);
  if (task == "estop_release")
    EXPECT_FALSE(r.estop_latched);
}

// The tasks whose trees exist so far (walk_and_manipulate is still to come, issue 10).
INSTANTIATE_TEST_SUITE_P(Tasks, EveryPaperTask,
                         ::testing::Combine(::testing::Values("needle_valve_tighten", "needle_valve_loosen",
                                                              "globe_valve_tighten", "estop_press", "estop_release",
                                                              "groceries_packing"),
                                            ::testing::Bool()),
                         [](const auto& info)
                         { return std::get<0>(info.param) + (std::get<1>(info.param) ? "_baseline" : "_adaptive"); });

TEST(NeedleValve, TighteningTwistsLowTorqueUntilTheSeatThenHighTorqueFinishes)
{
  const TaskRunResult r = runTask("needle_valve_tighten", treePath("needle_valve_tighten", false));
  ASSERT_EQ(r.status, NodeStatus::SUCCESS) << r.story;
  EXPECT_THAT(stretches(r.attempts), ElementsAre("low_torque", "high_torque")) << r.story;
  // The switch: the wrist's limit stopped low_torque at the seat's effort spike.
  const AttemptRecord* last_low = nullptr;
  for (const auto& a : r.attempts)
    if (a.strategy == "low_torque")
      last_low = &a;
  ASSERT_NE(last_low, nullptr);
  EXPECT_EQ(last_low->ended_by, "effort_limit");
  EXPECT_THAT(last_low->reason, HasSubstr("joint6 effort"));
  EXPECT_EQ(r.attempts.back().outcome, AttemptOutcome::TASK_COMPLETE);
  EXPECT_EQ(r.attempts.back().strategy, "high_torque");
  // The baseline does the same here: the best order is also the Fallback's (the paper's finding).
  const TaskRunResult baseline = runTask("needle_valve_tighten", treePath("needle_valve_tighten", true));
  ASSERT_EQ(baseline.status, NodeStatus::SUCCESS) << baseline.story;
  EXPECT_THAT(stretches(baseline.attempts), ElementsAre("low_torque", "high_torque")) << baseline.story;
}

TEST(NeedleValve, LooseningAdaptiveGoesLowHighLowAndTheBaselineStaysOnHigh)
{
  // From a store without earlier trials (ablation B): low_torque cannot unseat the valve,
  // high_torque breaks it away, and then the valve is loose enough for low_torque again.
  const TaskRunResult adaptive = runTask("needle_valve_loosen", treePath("needle_valve_loosen", false));
  ASSERT_EQ(adaptive.status, NodeStatus::SUCCESS) << adaptive.story;
  EXPECT_THAT(stretches(adaptive.attempts), ElementsAre("low_torque", "high_torque", "low_torque")) << adaptive.story;
  const TaskRunResult baseline = runTask("needle_valve_loosen", treePath("needle_valve_loosen", true));
  ASSERT_EQ(baseline.status, NodeStatus::SUCCESS) << baseline.story;
  EXPECT_THAT(stretches(baseline.attempts), ElementsAre("low_torque", "high_torque")) << baseline.story;
}

TEST(NeedleValve, LowTorqueAloneAbortsBothTasksSafelyNamingTheWristLimit)
{
  for (const std::string task : { "needle_valve_tighten", "needle_valve_loosen" })
  {
    const TaskRunResult r = runTask(task, treeWithout(task, "high_torque"));
    EXPECT_EQ(r.status, NodeStatus::FAILURE) << task << "\n" << r.story;
    EXPECT_EQ(r.damage_events, 0) << task;
    ASSERT_FALSE(r.attempts.empty()) << task;
    EXPECT_EQ(r.attempts.back().ended_by, "effort_limit") << task << "\n" << r.story;
    EXPECT_THAT(r.attempts.back().reason, HasSubstr("joint6 effort")) << task;
    EXPECT_THAT(r.attempts.back().reason, HasSubstr("safe limit 3 Nm")) << task;
    if (task == "needle_valve_tighten")
      EXPECT_FALSE(r.valve_tight);
  }
}

TEST(NeedleValve, ASeedGivesTheSameRun)
{
  const TaskRunResult a = runTask("needle_valve_loosen", treePath("needle_valve_loosen", false), 7);
  const TaskRunResult b = runTask("needle_valve_loosen", treePath("needle_valve_loosen", false), 7);
  EXPECT_EQ(a.story, b.story);
  EXPECT_EQ(a.simulated_s, b.simulated_s);
  EXPECT_EQ(a.valve_rotation_from_closed_rad, b.valve_rotation_from_closed_rad);
  // And the seed matters: another one draws other sensor noise, so the efforts the attempts end
  // on differ (a seed that was ignored would pass the comparison above too).
  const TaskRunResult c = runTask("needle_valve_loosen", treePath("needle_valve_loosen", false), 8);
  EXPECT_NE(a.story, c.story);
}
