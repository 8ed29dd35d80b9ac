// The groceries packing task of the paper (§VI) in lockstep, from its default scene, with the
// shipped plugins only: ItemGraspStrategy and ItemPlaceStrategy, GripperFirmCondition,
// GripperSpikeCondition, ObjectSlipCondition, ObjectWeightEstimator and the selectors read the
// simulated robot through the robot interfaces; the checks read the simulator's items.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/lockstep/lockstep_host.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/sim/scene.h"

using namespace adaptive_bt;

namespace
{
const std::string kSource = ABT_SOURCE_DIR;

std::string story(const TaskReport* r)
{
  std::string out;
  if (!r)
    return "(no report)";
  for (const auto& a : r->attempts)
    out += "  " + a.record.strategy + " s=" + std::to_string(a.record.start_state) +
           " a=" + std::to_string(a.record.parameter) + ": " + toStr(a.record.outcome) + " " + a.record.reason + "\n";
  return out;
}

/// Each place attempt as it ended: the item, the weight estimate (the load index Σ|ΔT|) and
/// the speed factor the selector chose; and each task's attempts in order ("grasp: task_complete").
struct PlaceRecord
{
  std::string item;
  double load_index_nm = 0.0;
  double speed_factor = 0.0;
  AttemptOutcome outcome = AttemptOutcome::TASK_COMPLETE;
  std::string ended_by;
};

struct PackRun
{
  NodeStatus status = NodeStatus::IDLE;
  double simulated_s = 0.0;
  std::vector<PlaceRecord> places;
  std::vector<std::string> attempts;  ///< "<task> <item>: <outcome> <ended_by>", in order
  std::string log;
};

Tree loadPackingTree(lockstep::LockstepHost& host, const std::string& tree_file, const std::string& order = {})
{
  if (order.empty())
    return host.loadTree(kSource + "/trees/tasks/" + tree_file);
  // The user's order, as the four attributes of the PackGroceries call in Main.
  std::ifstream in(kSource + "/trees/tasks/" + tree_file);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string from = "first=\"plastic_bottle\" second=\"juice_box\" third=\"orange\" fourth=\"toy_banana\"";
  const size_t at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << "the tree's Main no longer gives the order as expected";
  if (at != std::string::npos)
    xml.replace(at, from.size(), order);
  return host.factory().createTreeFromText(xml);
}

PackRun pack(lockstep::LockstepHost& host, Tree& tree, double limit_s = 240.0)
{
  PackRun out;
  std::map<std::string, size_t> seen;  // attempts already taken from each task's current report
  std::map<std::string, const void*> report_of;
  // A place's attempt shows in the report a tick late, when the tree may already have moved on
  // to the next item: it belongs to the item of the last grasp.
  std::string grasped = "?";
  const double start_s = host.simulator().now();
  out.status = NodeStatus::RUNNING;
  while (out.status == NodeStatus::RUNNING && host.simulator().now() - start_s < limit_s)
  {
    out.status = host.step(tree);
    for (const char* task : { "grasp", "place" })
    {
      const TaskReport* r = host.runtime().report(task);
      if (!r)
        continue;
      if (report_of[task] != r || r->attempts.size() < seen[task])
      {
        report_of[task] = r;
        seen[task] = 0;
      }
      for (; seen[task] < r->attempts.size(); ++seen[task])
      {
        const AttemptRecord& a = r->attempts[seen[task]].record;
        std::string item = "?";
        tree.rootBlackboard()->get("item", item);
        if (std::string(task) == "grasp")
          grasped = item;
        else
          item = grasped;
        out.attempts.push_back(std::string(task) + " " + item + ": " + toStr(a.outcome) +
                               (a.ended_by.empty() ? "" : " " + a.ended_by));
        out.log += "  " + out.attempts.back() + " a=" + std::to_string(a.parameter) +
                   " s=" + std::to_string(a.start_state) + " " + a.reason + "\n";
        if (std::string(task) == "place")
          out.places.push_back({ item, a.start_state, a.parameter, a.outcome, a.ended_by });
      }
    }
  }
  out.simulated_s = host.simulator().now() - start_s;
  for (const char* task : { "grasp", "place" })
    if (const TaskReport* r = host.runtime().report(task))
      out.log += std::string(task) + " exit: " + r->exit_reason + "\n";
  for (const auto& e : host.simulator().events())
    out.log += "  [" + std::to_string(e.time_s) + "] " + e.type + " " + e.text + "\n";
  return out;
}

std::unique_ptr<lockstep::LockstepHost> makeHost(sim::SceneConfig scene)
{
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  lockstep::LockstepHostOptions options;
  options.store = std::make_shared<SqliteExperienceStore>(":memory:");
  return std::make_unique<lockstep::LockstepHost>(std::move(scene), catalog, options);
}

sim::SceneConfig defaultScene()
{
  return sim::loadScene(kSource + "/config/scenes/groceries_packing.yaml");
}

const std::vector<std::string> kItems = { "plastic_bottle", "juice_box", "orange", "toy_banana" };

/// The order in which the simulator saw the items let go of.
std::vector<std::string> releases(const sim::Simulator& sim)
{
  std::vector<std::string> out;
  for (const auto& e : sim.events())
    if (e.type == "release")
      out.push_back(e.text);
  return out;
}

/// Every item in the basket, none damaged or dropped, no damage event (from the simulator).
void expectAllPacked(const sim::Simulator& sim, const std::string& log)
{
  for (const auto& name : kItems)
  {
    const sim::GroceryItem& item = const_cast<sim::Simulator&>(sim).item(name);
    EXPECT_TRUE(sim.config().basket.contains(item.pose().translation())) << name << " is not in the basket\n" << log;
    EXPECT_FALSE(item.damaged) << name << " was crushed\n" << log;
    EXPECT_FALSE(item.dropped) << name << " was dropped\n" << log;
  }
  EXPECT_EQ(sim.damageEvents(), 0) << log;
}

const std::string kUserOrder = "first=\"juice_box\" second=\"toy_banana\" third=\"plastic_bottle\" fourth=\"orange\"";
}  // namespace

TEST(LockstepGroceries, AdaptiveTreePacksTheItemsInTheUsersOrderFasterWhenLighter)
{
  auto host = makeHost(defaultScene());
  Tree tree = loadPackingTree(*host, "groceries_packing_adaptive.xml", kUserOrder);
  const PackRun run = pack(*host, tree);
  ASSERT_EQ(run.status, NodeStatus::SUCCESS) << run.log;
  expectAllPacked(host->simulator(), run.log);
  EXPECT_EQ(releases(host->simulator()),
            (std::vector<std::string> { "juice_box", "toy_banana", "plastic_bottle", "orange" }));
  // One place each; the speed factor falls with the estimated weight (0.04 < 0.14 < 0.51 < 1.06 kg).
  std::map<std::string, double> a, load;
  for (const auto& p : run.places)
  {
    EXPECT_EQ(p.outcome, AttemptOutcome::TASK_COMPLETE) << run.log;
    a[p.item] = p.speed_factor;
    load[p.item] = p.load_index_nm;
  }
  ASSERT_EQ(a.size(), 4u) << run.log;
  EXPECT_GT(a["toy_banana"], a["orange"]) << run.log;
  EXPECT_GT(a["orange"], a["plastic_bottle"]) << run.log;
  EXPECT_GT(a["plastic_bottle"], a["juice_box"]) << run.log;
  EXPECT_GT(a["juice_box"], 0.3) << run.log;  // above a_L: 1.06 kg is a third of the Z1's payload
  EXPECT_LT(load["toy_banana"], load["orange"]);
  EXPECT_LT(load["plastic_bottle"], load["juice_box"]);
  std::cout << "adaptive: " << run.simulated_s << " s simulated\n";
  for (const auto& p : run.places)
    std::cout << "  " << p.item << ": load index " << p.load_index_nm << " N·m, a = " << p.speed_factor << "\n";
}

TEST(LockstepGroceries, BaselinePacksTheItemsAtTheLowestSpeedFactor)
{
  auto host = makeHost(defaultScene());
  Tree tree = loadPackingTree(*host, "groceries_packing_baseline.xml", kUserOrder);
  const PackRun run = pack(*host, tree);
  ASSERT_EQ(run.status, NodeStatus::SUCCESS) << run.log;
  expectAllPacked(host->simulator(), run.log);
  EXPECT_EQ(releases(host->simulator()),
            (std::vector<std::string> { "juice_box", "toy_banana", "plastic_bottle", "orange" }));
  ASSERT_EQ(run.places.size(), 4u) << run.log;
  for (const auto& p : run.places)
    EXPECT_DOUBLE_EQ(p.speed_factor, 0.3) << p.item;
  std::cout << "baseline: " << run.simulated_s << " s simulated\n";
}

TEST(LockstepGroceries, APreemptedPlaceReturnsToTheGraspOfTheSameItem)
{
  auto host = makeHost(defaultScene());
  Tree tree = loadPackingTree(*host, "groceries_packing_adaptive.xml");
  // Once the first item is lifted and weighed (the place's Setup), its place starts: then the
  // gripper's effort reading drops as if the item slipped out (a fault on the reading only: the
  // item stays held in the simulator).
  auto snapshots = host->resources().findShared<EffortSnapshots>();
  ASSERT_NE(snapshots, nullptr);
  while (!snapshots->find("post_lift") && host->simulator().now() < 60.0)
    ASSERT_EQ(host->step(tree), NodeStatus::RUNNING);
  sim::Fault drop;
  drop.type = sim::Fault::Type::EFFORT_SPIKE;
  drop.joint = 6;  // the gripper
  drop.start_s = host->simulator().now() + 0.3;
  drop.duration_s = 0.02;
  drop.magnitude = -1.5;  // the bottle's safe grip, 1.65 N·m, read as 0.15 N·m
  host->simulator().injectFault(drop);
  const PackRun run = pack(*host, tree);
  ASSERT_EQ(run.status, NodeStatus::SUCCESS) << run.log;
  expectAllPacked(host->simulator(), run.log);
  ASSERT_GE(run.attempts.size(), 4u) << run.log;
  EXPECT_EQ(run.attempts[0], "grasp plastic_bottle: task_complete") << run.log;
  EXPECT_EQ(run.attempts[1], "place plastic_bottle: condition_fired slip") << run.log;
  EXPECT_EQ(run.attempts[2], "grasp plastic_bottle: task_complete") << run.log;
  EXPECT_EQ(run.attempts[3], "place plastic_bottle: task_complete") << run.log;
}

TEST(LockstepGroceries, AGripperEffortSpikePreemptsTheGraspOfAFragileItem)
{
  auto host = makeHost(defaultScene());
  Tree tree = loadPackingTree(*host, "groceries_packing_adaptive.xml");
  while (host->simulator().graspKind() != sim::Simulator::GraspKind::ITEM && host->simulator().now() < 60.0)
    ASSERT_EQ(host->step(tree), NodeStatus::RUNNING);
  sim::Fault spike;
  spike.type = sim::Fault::Type::EFFORT_SPIKE;
  spike.joint = 6;  // the gripper
  spike.start_s = host->simulator().now() + 0.1;
  spike.duration_s = 0.006;  // 3 readings: more than the condition's 2-reading debounce
  spike.magnitude = 3.0;     // past 90 % of the bottle's 60 N grip limit (3.3 N·m through the lever)
  host->simulator().injectFault(spike);
  const PackRun run = pack(*host, tree);
  ASSERT_EQ(run.status, NodeStatus::SUCCESS) << run.log;
  expectAllPacked(host->simulator(), run.log);
  ASSERT_GE(run.attempts.size(), 3u) << run.log;
  EXPECT_EQ(run.attempts[0], "grasp plastic_bottle: condition_fired grip_spike") << run.log;
  // Then the bottle is held at its safe grip (not let go of), judged firm, and placed.
  EXPECT_EQ(run.attempts[1], "grasp plastic_bottle: task_complete") << run.log;
  EXPECT_EQ(run.attempts[2], "place plastic_bottle: task_complete") << run.log;
}

TEST(LockstepGroceries, ASeedGivesTheSameResultTwice)
{
  auto once = []
  {
    auto host = makeHost(defaultScene());
    Tree tree = loadPackingTree(*host, "groceries_packing_adaptive.xml");
    PackRun run = pack(*host, tree);
    std::vector<double> where;
    for (const auto& name : kItems)
      for (int k = 0; k < 3; ++k)
        where.push_back(host->simulator().item(name).pose().translation()[k]);
    return std::make_tuple(run.status, run.simulated_s, run.attempts, where, host->simulator().steps());
  };
  const auto first = once();
  const auto second = once();
  EXPECT_EQ(std::get<0>(first), NodeStatus::SUCCESS);
  EXPECT_EQ(std::get<1>(first), std::get<1>(second));
  EXPECT_EQ(std::get<2>(first), std::get<2>(second));
  EXPECT_EQ(std::get<3>(first), std::get<3>(second));
  EXPECT_EQ(std::get<4>(first), std::get<4>(second));
}
