// The groceries packing task of the paper (§VI) in lockstep, from its default scene, with the
// shipped plugins only: ItemGraspStrategy and ItemPlaceStrategy, GripperFirmCondition,
// GripperSpikeCondition, ObjectSlipCondition, ObjectWeightEstimator and the selectors read the
// simulated robot through the robot interfaces; the checks read the simulator's items.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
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
    out += "  " + a.record.strategy + " a=" + std::to_string(a.record.parameter) + ": " + toStr(a.record.outcome) +
           " " + a.record.reason + "\n";
  return out;
}

struct PackRun
{
  NodeStatus status = NodeStatus::IDLE;
  double simulated_s = 0.0;
  std::string log;
};

PackRun pack(lockstep::LockstepHost& host, const std::string& tree_file, double limit_s = 240.0)
{
  Tree tree = host.loadTree(kSource + "/trees/tasks/" + tree_file);
  const auto result = host.run(tree, limit_s);
  PackRun out;
  out.status = result.status;
  out.simulated_s = result.simulated_s;
  for (const char* task : { "grasp", "place" })
    out.log += std::string(task) + ": " +
               (host.runtime().report(task) ? host.runtime().report(task)->exit_reason : "") + "\n" +
               story(host.runtime().report(task));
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
}  // namespace

TEST(LockstepGroceries, AdaptiveTreePacksAllFourItems)
{
  auto host = makeHost(defaultScene());
  const PackRun run = pack(*host, "groceries_packing_adaptive.xml");
  ASSERT_EQ(run.status, NodeStatus::SUCCESS) << run.log;
  sim::Simulator& sim = host->simulator();
  for (const char* name : { "plastic_bottle", "juice_box", "orange", "toy_banana" })
  {
    const sim::GroceryItem& item = sim.item(name);
    EXPECT_TRUE(sim.config().basket.contains(item.pose().translation())) << name << run.log;
    EXPECT_FALSE(item.damaged) << name;
    EXPECT_FALSE(item.dropped) << name;
  }
  EXPECT_EQ(sim.damageEvents(), 0);
  std::cout << run.log << "in " << run.simulated_s << " s\n";
}
TEST(Probe, Reading)
{
  auto host = makeHost(defaultScene());
  host->simulator().step();
  const auto& r = host->simulator().reading();
  for (int i = 0; i < int(r.names.size()); ++i)
    std::cout << r.names[i] << " " << r.position_rad[i] << " " << r.effort_nm[i] << "\n";
}
