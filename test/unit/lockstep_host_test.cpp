// The lockstep host: one simulator, its resources and a runtime from a scene.

#include "adaptive_bt/lockstep/lockstep_host.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "adaptive_bt/core/test_leaves.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/lockstep/motion_state.h"
#include "adaptive_bt/lockstep/sim_clock.h"
#include "adaptive_bt/lockstep/sim_device_state_source.h"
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
  // Nothing turned through the wrist yet.
  EXPECT_DOUBLE_EQ(r.find<DeviceStateSource>()->latest().rotation_rad, 0.0);
}

TEST(LockstepHost, TheValveRotationIsMeasuredThroughTheGraspedWrist)
{
  sim::SceneConfig s = scene("needle_valve");
  s.sensors.grasp_offset_m = 0.0;
  lockstep::LockstepHost host(s, shippedCatalog());
  sim::Simulator& sim = host.simulator();
  const DeviceStateSource& device = *host.resources().find<DeviceStateSource>();
  ASSERT_TRUE(host.graspValveHubHeadOn("needle_valve"));
  const double reading_at_grasp = device.latest().rotation_rad;
  const double angle_at_grasp = sim.valve("needle_valve").angle();
  // Twist closing (joint6 negative) by 0.8 rad: the reading follows the handle.
  Eigen::VectorXd q = sim.q();
  q[5] -= 0.8;
  ASSERT_EQ(sim.startTrajectory({ { q, 2.0 } }), "");
  for (int i = 0; i < 1250; ++i)
  {
    sim.step();
    device.latest();  // the host reads it every tick
  }
  const double turned = sim.valve("needle_valve").angle() - angle_at_grasp;
  EXPECT_NEAR(turned, 0.8, 0.05);
  EXPECT_NEAR(device.latest().rotation_rad - reading_at_grasp, turned, 2e-3);
  // Released, the wrist turning back tells nothing about the handle: the reading stays.
  sim.commandGripper(false, 10.0);
  sim.stepFor(0.5);
  const double released = device.latest().rotation_rad;
  q = sim.q();
  q[5] += 0.8;
  ASSERT_EQ(sim.startTrajectory({ { q, 2.0 } }), "");
  for (int i = 0; i < 1250; ++i)
  {
    sim.step();
    device.latest();
  }
  EXPECT_NEAR(device.latest().rotation_rad, released, 1e-9);
  EXPECT_NEAR(sim.valve("needle_valve").angle() - angle_at_grasp, turned, 1e-6);
}

TEST(LockstepHost, TheButtonsStrokeIsMeasuredFromTheToolAlongItsAxis)
{
  // An e-stop facing the tool 5 mm ahead; the tool pushes 12 mm along its x, past the latch
  // (5.5 mm) onto the end stop (10 mm), then backs off.
  sim::SceneConfig s;
  s.sensors.position_noise_rad = 2e-4;
  const Eigen::Isometry3d tool = sim::Simulator(s).plannedToolPoseWorld();
  sim::EStopSpec spec;
  spec.params.name = "estop";
  spec.axis_out_world = -tool.linear().col(0);
  spec.cap_world = tool.translation() + 0.005 * tool.linear().col(0);
  s.estops.push_back(spec);
  auto sim = std::make_shared<sim::Simulator>(s);
  lockstep::SimDeviceStateSource device(sim, "estop");
  EXPECT_DOUBLE_EQ(device.latest().stroke_m, 0.0);
  EXPECT_FALSE(device.latest().engaged);

  Eigen::Isometry3d target = sim->armBaseWorld().inverse() * tool;
  const Eigen::VectorXd q_start = sim->q();
  target.translate(Eigen::Vector3d(0.0125, 0, 0));
  const auto ik = sim->arm().inverseKinematics(target, sim->q());
  ASSERT_TRUE(ik.converged);
  ASSERT_EQ(sim->startTrajectory({ { ik.q, 2.0 } }), "");
  double largest_difference_m = 0.0, largest_stroke_m = 0.0;
  int differing = 0;
  for (int i = 0; i < 1250; ++i)
  {
    sim->step();
    const DeviceReading d = device.latest();
    const double truth = sim->estop("estop").stroke();
    largest_difference_m = std::max(largest_difference_m, std::fabs(d.stroke_m - truth));
    largest_stroke_m = std::max(largest_stroke_m, d.stroke_m);
    differing += d.stroke_m != truth ? 1 : 0;
  }
  // It follows the head within the joint noise's lever (2e-4 rad at about 0.6 m: 0.12 mm, a
  // few of them), and is its own measurement, not the simulator's number.
  EXPECT_GT(largest_stroke_m, spec.params.latch_at_m);
  EXPECT_LT(largest_difference_m, 0.6e-3);
  EXPECT_GT(differing, 100);
  EXPECT_TRUE(device.latest().engaged);
  EXPECT_TRUE(sim->estop("estop").isLatched());

  // Backed off: the latched head stays down at the latch, and the reading says so.
  ASSERT_EQ(sim->startTrajectory({ { q_start, 2.0 } }), "");
  for (int i = 0; i < 1250; ++i)
  {
    sim->step();
    device.latest();
  }
  EXPECT_TRUE(device.latest().engaged);
  EXPECT_NEAR(device.latest().stroke_m, spec.params.latch_at_m, 1e-9);
  EXPECT_NEAR(sim->estop("estop").stroke(), spec.params.latch_at_m, 1e-9);
}

TEST(ButtonStrokeTracker, ALatchedHeadReleasesOnlyWhenTheHeldHeadIsTwistedByTheResetAngle)
{
  proprioception::ButtonGeometry g;  // cap at the origin, +z out, latch 5.5 mm, reset 60°
  proprioception::ButtonStrokeTracker button(g, false);
  auto toolAt = [](double z_m, double twist_rad)
  {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(0.003, 0.0, z_m);
    t.linear() = Eigen::AngleAxisd(twist_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return t;
  };
  button.update(toolAt(0.01, 0.0), false);  // above the cap: not touching
  EXPECT_DOUBLE_EQ(button.strokeM(), 0.0);
  button.update(toolAt(-0.004, 0.0), false);
  EXPECT_NEAR(button.strokeM(), 0.004, 1e-12);
  EXPECT_FALSE(button.latched());
  button.update(toolAt(-0.006, 0.0), false);
  EXPECT_TRUE(button.latched());
  button.update(toolAt(0.02, 0.0), false);  // lifted off: the head stays at the latch
  EXPECT_NEAR(button.strokeM(), g.latch_at_m, 1e-12);
  // Twisting without holding does nothing; holding, 50° does not release, 61° does.
  button.update(toolAt(-0.0055, 0.0), false);
  button.update(toolAt(-0.0055, 1.2), false);
  EXPECT_TRUE(button.latched());
  button.update(toolAt(-0.0055, 1.2), true);
  for (int deg = 0; deg <= 50; deg += 5)
    button.update(toolAt(-0.0055, 1.2 + deg * M_PI / 180), true);
  EXPECT_TRUE(button.latched());
  EXPECT_NEAR(button.twistRad(), 50 * M_PI / 180, 1e-9);
  button.update(toolAt(-0.0055, 1.2 + 61 * M_PI / 180), true);
  EXPECT_FALSE(button.latched());
  button.update(toolAt(0.02, 0.0), false);
  EXPECT_DOUBLE_EQ(button.strokeM(), 0.0);
  // Off to the side of the head, below the cap: not pressing it.
  Eigen::Isometry3d beside = toolAt(-0.008, 0.0);
  beside.translation().x() = 0.03;
  button.update(beside, false);
  EXPECT_FALSE(button.latched());
}

TEST(LockstepHost, PicksTheDeviceItIsToldOrTheFirstOne)
{
  lockstep::LockstepHost estop(scene("estop"), shippedCatalog());
  EXPECT_FALSE(estop.device().empty());
  EXPECT_NE(estop.resources().find<DeviceStateSource>(), nullptr);
  lockstep::LockstepHostOptions options;
  options.device = "no_such_device";
  try
  {
    lockstep::LockstepHost host(scene("needle_valve"), shippedCatalog(), options);
    FAIL() << "a device the scene does not have";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_STREQ(e.what(), "the scene has no valve or e-stop named 'no_such_device'; it has: needle_valve");
  }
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
