// The lockstep host: one simulator, its resources and a runtime from a scene.

#include "adaptive_bt/lockstep/lockstep_host.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "adaptive_bt/core/test_leaves.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/lockstep/motion_state.h"
#include "adaptive_bt/lockstep/sim_clock.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/sim/scene.h"

using namespace adaptive_bt;

namespace
{
std::shared_ptr<PluginCatalog> shippedCatalog()
{
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  return catalog;
}

sim::SceneConfig scene(const std::string& name)
{
  return sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/" + name + ".yaml");
}

}  // namespace

TEST(LockstepHost, ProvidesTheRobotInterfacesFromTheScene)
{
  lockstep::LockstepHost host(scene("needle_valve"), shippedCatalog());
  EXPECT_EQ(host.device(), "needle_valve");
  const ResourceRegistry& r = host.resources();
  ASSERT_NE(r.find<JointStateSource>(), nullptr);
  ASSERT_NE(r.find<DeviceStateSource>(), nullptr);
  ASSERT_NE(r.find<ArmMotion>(), nullptr);
  ASSERT_NE(r.find<GripperControl>(), nullptr);
  ASSERT_NE(r.find<EffortSnapshots>(), nullptr);
  EXPECT_EQ(r.find<ArmMotion>()->jointNames().size(), host.simulator().arm().dof());
  EXPECT_EQ(r.find<JointStateSource>()->latest().names.size(), host.simulator().arm().dof() + 1);
  EXPECT_DOUBLE_EQ(r.find<DeviceStateSource>()->latest().rotation_rad, host.simulator().valve("needle_valve").angle());
}

TEST(LockstepHost, PicksTheDeviceItIsToldOrTheFirstOne)
{
  lockstep::LockstepHost estop(scene("estop"), shippedCatalog());
  EXPECT_FALSE(estop.device().empty());
  EXPECT_NE(estop.resources().find<DeviceStateSource>(), nullptr);
  lockstep::LockstepHostOptions options;
  options.device = "no_such_device";
  EXPECT_THROW(lockstep::LockstepHost(scene("needle_valve"), shippedCatalog(), options), std::out_of_range);
}

TEST(LockstepHost, EachStepAdvancesOneControlPeriodAndTicksOnce)
{
  lockstep::LockstepHost host(scene("needle_valve"), shippedCatalog());
  registerTestLeaves(host.factory(), nullptr);
  Tree tree = host.factory().createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="M"><TestAction name="A" script="R,R,S"/></BehaviorTree></root>)");
  const double t0 = host.simulator().now();
  EXPECT_EQ(host.step(tree), NodeStatus::RUNNING);
  EXPECT_NEAR(host.simulator().now() - t0, host.simulator().dt(), 1e-12);
  EXPECT_NEAR(std::chrono::duration<double>(tree.clock().now()).count(), host.simulator().now(), 1e-9);
  const auto result = host.run(tree, 1.0);
  EXPECT_EQ(result.status, NodeStatus::SUCCESS);
  EXPECT_EQ(result.ticks, 2u);  // R then S: one root tick per step
  EXPECT_NEAR(host.simulator().now() - t0, 3 * host.simulator().dt(), 1e-12);
}

TEST(LockstepHost, RunsTheValveTaskTheSameWayForTheSameSeed)
{
  auto once = [](uint64_t seed)
  {
    sim::SceneConfig s = scene("needle_valve");
    s.seed = seed;
    s.valves[0].rotation_from_closed_rad = 0.8;
    lockstep::LockstepHostOptions options;
    options.store = std::make_shared<SqliteExperienceStore>(":memory:");
    lockstep::LockstepHost host(s, shippedCatalog(), options);
    EXPECT_TRUE(host.graspValveHubHeadOn("needle_valve"));
    Tree tree = host.loadTree(std::string(ABT_SOURCE_DIR) + "/trees/tasks/needle_valve_tighten_wrist.xml");
    const auto result = host.run(tree, 60.0);
    EXPECT_EQ(result.status, NodeStatus::SUCCESS);
    std::string story;
    for (const auto& a : host.runtime().report("tighten")->attempts)
      story += a.record.strategy + " " + toStr(a.record.outcome) + " " + formatDouble(a.record.duration_s) + "\n";
    return story + formatDouble(result.simulated_s);
  };
  const std::string a = once(7);
  EXPECT_EQ(a, once(7));
  EXPECT_THAT(a, ::testing::HasSubstr("task_complete"));
}

TEST(LockstepHost, ExecutorStatesMapOntoMotionStates)
{
  using S = sim::TrajectoryExecutor::State;
  EXPECT_EQ(lockstep::toMotionState(S::RUNNING), MotionStatus::State::RUNNING);
  EXPECT_EQ(lockstep::toMotionState(S::SUCCEEDED), MotionStatus::State::SUCCEEDED);
  EXPECT_EQ(lockstep::toMotionState(S::ABORTED), MotionStatus::State::FAILED);
  EXPECT_EQ(lockstep::toMotionState(S::CANCELED), MotionStatus::State::CANCELED);
  EXPECT_EQ(lockstep::toMotionState(S::IDLE), MotionStatus::State::IDLE);
}

TEST(LockstepHost, TheBaseWalksArrivesAndStopsOnCancel)
{
  lockstep::LockstepHost host(scene("needle_valve"), shippedCatalog());
  BaseMotion* base = host.resources().find<BaseMotion>();
  ASSERT_NE(base, nullptr);
  EXPECT_EQ(base->status().state, MotionStatus::State::IDLE);
  EXPECT_THAT(base->start(std::nan(""), 0.0, 0.0), ::testing::HasSubstr("not a finite pose"));
  ASSERT_EQ(base->start(0.3, 0.0, 0.0), "");
  EXPECT_EQ(base->status().state, MotionStatus::State::RUNNING);
  int steps = 0;
  while (base->status().state == MotionStatus::State::RUNNING && steps < 20000)
  {
    host.simulator().step();
    ++steps;
  }
  EXPECT_EQ(base->status().state, MotionStatus::State::SUCCEEDED);
  EXPECT_NEAR(host.simulator().base().nominalPose().translation().x(), 0.3, 1e-6);
  ASSERT_EQ(base->start(0.0, 0.0, 0.0), "");
  host.simulator().stepFor(0.2);
  base->cancel();
  EXPECT_EQ(base->status().state, MotionStatus::State::CANCELED);
  const double x = host.simulator().base().nominalPose().translation().x();
  host.simulator().stepFor(0.5);
  EXPECT_DOUBLE_EQ(host.simulator().base().nominalPose().translation().x(), x);  // stopped where it was
}
