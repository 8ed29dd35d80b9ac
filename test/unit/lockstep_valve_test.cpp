// The adaptive layer on the simulator in lockstep, with shipped plugins only: two
// JointTwistStrategy instances turn the wrist roll of a head-on grasp (fast with a low wrist
// limit, slow with a higher one); EffortLimitCondition, an EffortSignatureCondition ("tight"),
// ValveRotationEstimator and CostMinimizingSelector read the simulated robot, whose efforts
// come from the valve's torque curve through the arm's statics. The fast one runs until the
// seat makes the wrist effort exceed its limit; the slow one finishes.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/lockstep/lockstep_host.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/sim/scene.h"

using namespace adaptive_bt;
using ::testing::ElementsAre;

TEST(LockstepValve, FastStrategyUntilTheSeatThenTheStrongOneFinishes)
{
  sim::SceneConfig scene = sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml");
  scene.valves[0].rotation_from_closed_rad = 1.2;
  scene.sensors.grasp_offset_m = 0.0;
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  auto store = std::make_shared<SqliteExperienceStore>(":memory:");
  lockstep::LockstepHostOptions options;
  options.store = store;
  options.runtime.include_earlier_trials = false;
  lockstep::LockstepHost host(scene, catalog, options);
  ASSERT_EQ(host.device(), "needle_valve");
  // Grasp the hub head-on (the setup of every attempt would do this; here once).
  ASSERT_TRUE(host.graspValveHubHeadOn("needle_valve"));
  sim::Simulator* sim = &host.simulator();
  AdaptiveRuntime& runtime = host.runtime();

  // Wrist effort while turning: packing 0.15 + joint6 damping (1 N·m·s/rad) x speed + joint
  // friction 1 N·m: 1.75 N·m at 0.6 rad/s (about 2.05 N·m while the servo catches up after
  // starting from rest, with stiction), 1.3 N·m at 0.15 rad/s. The fast strategy's 2.3 N·m
  // limit leaves room for running, not for the seat (2 N·m more at closed).
  Tree tree = host.loadTree(std::string(ABT_SOURCE_DIR) + "/trees/tasks/needle_valve_tighten_wrist.xml");
  const NodeStatus status = host.run(tree, 40.0).status;
  const TaskReport& r = *runtime.report("tighten");
  std::string story;
  for (const auto& a : r.attempts)
    story += a.record.strategy + ": " + toStr(a.record.outcome) + " " + a.record.reason + "\n";
  ASSERT_EQ(status, NodeStatus::SUCCESS) << story;
  std::vector<std::string> tried;
  for (const auto& a : r.attempts)
    tried.push_back(a.record.strategy);
  EXPECT_THAT(tried, ElementsAre("fast", "fast", "strong"));
  EXPECT_EQ(r.attempts[0].record.outcome, AttemptOutcome::STRATEGY_FINISHED);
  EXPECT_EQ(r.attempts[1].record.ended_by, "effort_limit");
  EXPECT_THAT(r.attempts[1].record.reason, ::testing::HasSubstr("joint6 effort"));
  EXPECT_EQ(r.attempts[2].record.outcome, AttemptOutcome::TASK_COMPLETE);
  EXPECT_EQ(r.counted_attempts, 1);
  EXPECT_TRUE(sim->valve("needle_valve").isTight());
  EXPECT_EQ(sim->damageEvents(), 0);
  EXPECT_LT(r.max_effort_ratio, 1.2);
  // The switch happened in the seat: between its start (0.52 rad before closed) and closed.
  const double at_switch = sim->valve("needle_valve").closedAngle() - 1.2 +
                           (r.attempts[0].record.start_state - r.attempts[1].record.end_state);
  EXPECT_GT(sim->valve("needle_valve").closedAngle() - at_switch, 0.0);
  EXPECT_LT(sim->valve("needle_valve").closedAngle() - at_switch, 0.52);
  // Recorded with the offset that makes tight read 0 (the appendix's shift).
  EXPECT_EQ(store->counts().attempts, 3u);
}

namespace
{
/// Grasp and release events of the simulator's log, in order ("grasp needle_valve head-on").
std::vector<std::string> graspEvents(const sim::Simulator& sim)
{
  std::vector<std::string> out;
  for (const auto& e : sim.events())
    if (e.type == "grasp" || e.type == "release")
      out.push_back(e.type + " " + e.text);
  return out;
}
}  // namespace

TEST(LockstepValve, TheStrategyGraspsFromPerceptionAndRegraspsByHalfTurns)
{
  // From the scene's ready pose (the wrist camera in front of the valve) and with nothing
  // grasped: the first attempt perceives the T-bar, plans the approach and the grasp, grasps;
  // 4 rad to closed are more than the wrist's range, so it regrasps by half turns on the way.
  sim::SceneConfig scene = sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml");
  scene.valves[0].rotation_from_closed_rad = 4.0;
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  lockstep::LockstepHostOptions options;
  options.store = std::make_shared<SqliteExperienceStore>(":memory:");  // the selector learns within the trial
  std::vector<std::string> robot;
  options.robot_report = [&](const std::string& line) { robot.push_back(line); };
  lockstep::LockstepHost host(scene, catalog, options);
  sim::Simulator& sim = host.simulator();
  ASSERT_EQ(sim.graspKind(), sim::Simulator::GraspKind::NONE);
  Tree tree = host.loadTree(std::string(ABT_SOURCE_DIR) + "/trees/tasks/needle_valve_tighten_wrist.xml");
  const NodeStatus status = host.run(tree, 120.0).status;
  const TaskReport& r = *host.runtime().report("tighten");
  std::string story;
  for (const auto& a : r.attempts)
    story += a.record.strategy + ": " + toStr(a.record.outcome) + " " + a.record.reason + "\n";
  for (const auto& line : robot)
    story += "robot: " + line + "\n";
  for (const auto& e : graspEvents(sim))
    story += "sim: " + e + "\n";
  ASSERT_EQ(status, NodeStatus::SUCCESS) << story;
  EXPECT_TRUE(sim.valve("needle_valve").isTight());
  EXPECT_EQ(sim.damageEvents(), 0) << story;
  // Perceived once, the approach planned both ways round, then the straight grasp.
  ASSERT_GE(robot.size(), 4u) << story;
  EXPECT_THAT(robot[0], ::testing::StartsWith("perceived needle_valve: handle angle")) << story;
  EXPECT_THAT(robot[1], ::testing::StartsWith("plan to a tool pose: ")) << story;
  EXPECT_THAT(robot[3], ::testing::StartsWith("plan Cartesian: ")) << story;
  // Every regrasp took hold again: the jaws met the bar after turning back by half a turn
  // (the simulator refuses a head-on grasp whose jaws are off the bar).
  const auto events = graspEvents(sim);
  int grasps = 0;
  for (const auto& e : events)
  {
    EXPECT_EQ(e.find("missed"), std::string::npos) << story;
    grasps += e.rfind("grasp needle_valve head-on", 0) == 0;
  }
  EXPECT_GE(grasps, 2) << "4 rad need at least one regrasp: " << story;
}
