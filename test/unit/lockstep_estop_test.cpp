// The e-stop tasks of the paper end to end in lockstep, with shipped plugins only, from their
// default scenes and trees: estop_press (ButtonPressStrategy: perceive, approach, push a bounded
// stroke, retract) and estop_release (JointTwistStrategy on the round head: grasp head-on,
// twist against the reset torque), each with the adaptive tree and the paper's baseline. The
// task conditions read the latch measured from the tool's position (DeviceStateSource); the
// checks below read the simulator's own button, which nothing in the trees sees.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/lockstep/lockstep_host.h"
#include "adaptive_bt/proprioception/button_stroke_tracker.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/sim/scene.h"

using namespace adaptive_bt;
using ::testing::HasSubstr;

namespace
{
/// What one run of a task's tree did, from the tree's report and the simulator.
struct EStopRun
{
  NodeStatus status = NodeStatus::IDLE;
  double simulated_s = 0.0;
  std::vector<std::string> attempts;  ///< "strategy: outcome reason"
  int counted_attempts = 0;
  bool latched_at_end = false;
  int latch_count = 0;
  int damage_events = 0;
  std::vector<double> peak_effort_nm;        ///< per joint, |effort| over the whole run
  double max_effort_ratio = 0.0;             ///< the report's largest effort / safe limit
  double max_true_stroke_m = 0.0;            ///< the simulator's own stroke, its largest
  std::vector<double> peak_pushing_nm;       ///< per joint, |effort| while pushing a head that started out
  double deviation_at_deepest_m = 0.0;       ///< the base's give along the push, there
  std::vector<double> effort_at_deepest_nm;  ///< per joint, signed, where the stroke was largest
  std::string story;                         ///< everything, for a failing assertion
};

EStopRun runTree(const std::string& tree_path, const std::string& task, sim::SceneConfig scene)
{
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  lockstep::LockstepHostOptions options;
  options.store = std::make_shared<SqliteExperienceStore>(":memory:");
  std::vector<std::string> robot;
  options.robot_report = [&](const std::string& line) { robot.push_back(line); };
  lockstep::LockstepHost host(scene, catalog, options);
  sim::Simulator& sim = host.simulator();
  // The Setup, Exit and Recovery use the generic robot actions, as under the ROS executor,
  // which always loads them.
  std::shared_ptr<NodeLibrary> actions = createShippedNodeLibrary("adaptive_bt/RobotActionsLibrary");
  actions->registerNodes(host.factory(), "adaptive_bt/RobotActionsLibrary", host.resources());
  Tree tree = host.loadTree(tree_path);
  EStopRun out;
  out.peak_effort_nm.assign(6, 0.0);
  const sim::EStop& button = sim.estop("estop");
  const bool starts_latched = button.isLatched();
  out.peak_pushing_nm.assign(6, 0.0);
  NodeStatus status = NodeStatus::RUNNING;
  while (status == NodeStatus::RUNNING && sim.now() < 60.0)
  {
    status = host.step(tree);
    const auto& effort = sim.reading().effort_nm;
    // The tool is pushing a head that started out: it is down, and below the latch once latched.
    if (!starts_latched && button.stroke() > 0.0 &&
        (!button.isLatched() || button.stroke() > button.params().latch_at_m + 1e-9))
      for (size_t j = 0; j < 6; ++j)
        out.peak_pushing_nm[j] = std::max(out.peak_pushing_nm[j], std::fabs(effort[Eigen::Index(j)]));
    if (button.stroke() > out.max_true_stroke_m)
    {
      out.max_true_stroke_m = button.stroke();
      out.effort_at_deepest_nm.assign(effort.data(), effort.data() + 6);
      // The base's give under the push, along it: the deflected tool against the undeflected
      // one (the simulator's contacts are at the undeflected tool; docs/tasks.md).
      const Eigen::Vector3d inward = -sim.estopSpec("estop").axis_out_world;
      out.deviation_at_deepest_m =
          (sim.plannedToolPoseWorld().translation() - sim.toolPoseWorld().translation()).dot(inward);
    }
    for (size_t j = 0; j < 6; ++j)
      out.peak_effort_nm[j] = std::max(out.peak_effort_nm[j], std::fabs(effort[Eigen::Index(j)]));
    if (std::getenv("ESTOP_TRACE") && int(sim.now() / 0.002) % 50 == 0)
    {
      std::string line =
          "t " + formatRounded(sim.now(), 4) + " stroke " + formatRounded(sim.estop("estop").stroke() * 1000, 3) + " q";
      for (int j = 0; j < 6; ++j)
        line += " " + formatRounded(sim.reading().position_rad[j], 3);
      line += " effort";
      for (int j = 0; j < 6; ++j)
        line += " " + formatRounded(effort[j], 3);
      std::cout << line << "\n";
    }
  }
  out.status = status;
  out.simulated_s = sim.now();
  const TaskReport& r = *host.runtime().report(task);
  for (const auto& a : r.attempts)
    out.attempts.push_back(a.record.strategy + ": " + toStr(a.record.outcome) + " " + a.record.reason);
  out.counted_attempts = r.counted_attempts;
  out.max_effort_ratio = r.max_effort_ratio;
  out.latched_at_end = sim.estop("estop").isLatched();
  out.latch_count = sim.estop("estop").latchCount();
  out.damage_events = sim.damageEvents();
  for (const auto& a : out.attempts)
    out.story += "attempt: " + a + "\n";
  for (const auto& line : robot)
    out.story += "robot: " + line + "\n";
  for (const auto& e : sim.events())
    out.story += "sim " + std::to_string(e.time_s) + ": " + e.type + " " + e.text + "\n";
  if (std::getenv("ESTOP_STORY"))
    std::cout << out.story;
  return out;
}

EStopRun runTask(const std::string& task, const std::string& variant, sim::SceneConfig scene)
{
  return runTree(std::string(ABT_SOURCE_DIR) + "/trees/tasks/" + task + "_" + variant + ".xml", task, scene);
}

sim::SceneConfig defaultScene(const std::string& task)
{
  return sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/" + task + ".yaml");
}

std::string efforts(const std::vector<double>& effort_nm)
{
  std::string s;
  for (size_t j = 0; j < effort_nm.size(); ++j)
    s += (s.empty() ? "" : ", ") + std::string("joint") + std::to_string(j + 1) + " " + formatRounded(effort_nm[j], 3);
  return s + " N·m";
}

std::string efforts(const EStopRun& run)
{
  std::string s = efforts(run.peak_effort_nm);
  if (run.peak_pushing_nm != std::vector<double>(6, 0.0))
    s += "; while pushing: " + efforts(run.peak_pushing_nm) + "; at the deepest stroke, " +
         formatRounded(run.max_true_stroke_m * 1000, 3) + " mm (the base's give " +
         formatRounded(run.deviation_at_deepest_m * 1000, 3) + " mm): " + efforts(run.effort_at_deepest_nm);
  return s;
}

void expectPressed(const EStopRun& run)
{
  ASSERT_EQ(run.status, NodeStatus::SUCCESS) << run.story;
  EXPECT_TRUE(run.latched_at_end) << run.story;
  EXPECT_EQ(run.latch_count, 1) << run.story;
  EXPECT_EQ(run.damage_events, 0) << run.story;
  ASSERT_FALSE(run.attempts.empty());
  EXPECT_THAT(run.attempts.back(), HasSubstr("task_complete")) << run.story;
  EXPECT_THAT(run.attempts.back(), HasSubstr("latched down")) << run.story;
  // The standard limits held all along (15 N·m, joint2 30 N·m).
  EXPECT_LT(run.max_effort_ratio, 1.0) << run.story;
  std::cout << "peak efforts: " << efforts(run) << "; largest effort / safe limit " << run.max_effort_ratio << "; "
            << run.simulated_s << " s simulated\n";
}

void expectReleased(const EStopRun& run)
{
  ASSERT_EQ(run.status, NodeStatus::SUCCESS) << run.story;
  EXPECT_FALSE(run.latched_at_end) << run.story;
  EXPECT_EQ(run.latch_count, 0) << "released without latching it again: " << run.story;
  EXPECT_EQ(run.damage_events, 0) << run.story;
  ASSERT_FALSE(run.attempts.empty());
  EXPECT_THAT(run.attempts.back(), HasSubstr("task_complete")) << run.story;
  EXPECT_THAT(run.attempts.back(), HasSubstr("released")) << run.story;
  EXPECT_LT(run.max_effort_ratio, 1.0) << run.story;
  std::cout << "peak efforts: " << efforts(run) << "; largest effort / safe limit " << run.max_effort_ratio << "; "
            << run.simulated_s << " s simulated\n";
}
}  // namespace

TEST(LockstepEStop, PressAdaptiveLatchesTheButton)
{
  const sim::SceneConfig scene = defaultScene("estop_press");
  ASSERT_FALSE(scene.estops.at(0).latched);
  expectPressed(runTask("estop_press", "adaptive", scene));
}

TEST(LockstepEStop, PressBaselineLatchesTheButton)
{
  expectPressed(runTask("estop_press", "baseline", defaultScene("estop_press")));
}

TEST(LockstepEStop, ReleaseAdaptiveReleasesTheButton)
{
  const sim::SceneConfig scene = defaultScene("estop_release");
  ASSERT_TRUE(scene.estops.at(0).latched) << "estop_release starts latched";
  expectReleased(runTask("estop_release", "adaptive", scene));
}

TEST(LockstepEStop, ReleaseBaselineReleasesTheButton)
{
  expectReleased(runTask("estop_release", "baseline", defaultScene("estop_release")));
}

TEST(LockstepEStop, ASeedGivesTheSameResultTwice)
{
  for (const std::string task : { "estop_press", "estop_release" })
  {
    sim::SceneConfig scene = defaultScene(task);
    scene.seed = 7;
    const EStopRun a = runTask(task, "adaptive", scene);
    const EStopRun b = runTask(task, "adaptive", scene);
    EXPECT_EQ(a.status, b.status) << task;
    EXPECT_EQ(a.attempts, b.attempts) << task;
    EXPECT_EQ(a.simulated_s, b.simulated_s) << task;
    EXPECT_EQ(a.peak_effort_nm, b.peak_effort_nm) << task;
    EXPECT_EQ(a.latched_at_end, b.latched_at_end) << task;
  }
}

TEST(LockstepEStop, ThePushAloneStopsAtItsStrokeShortOfTheEndStopAndRetracts)
{
  // estop_press_adaptive.xml's strategy without the task condition that ends the push at the
  // latch: the push must end itself at its measured stroke (7.75 mm), before its plan's 8.75 mm,
  // and retract. (A task without task conditions is
  // complete when its strategy succeeds.)
  const std::string tree = testing::TempDir() + "/estop_push_alone.xml";
  {
    std::ofstream f(tree);
    f << R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">
      <AdaptiveTask name="estop_press" max_attempts="1">
        <Selector name="selector" type="adaptive_bt/FixedOrderSelector"/>
        <Estimator name="button" type="adaptive_bt/ButtonStateEstimator" mode="press"/>
        <Strategy name="push" type="adaptive_bt/ButtonPressStrategy" device="estop" press_stroke_m="0.00775"
                  max_push_m="0.00875" joints="joint1;joint2;joint3;joint4;joint5;joint6"
                  effort_limits_nm="15;30;15;15;15;15"/>
        <StrategyCondition name="effort_limit" type="adaptive_bt/EffortLimitCondition"/>
        <Setup><adaptive_bt.MoveArmToJoints positions="0;0.6250;-0.9397;0.3146;0;0" duration_s="3.0"/></Setup>
      </AdaptiveTask></BehaviorTree></root>)";
  }
  const EStopRun run = runTree(tree, "estop_press", defaultScene("estop_press"));
  ASSERT_EQ(run.status, NodeStatus::SUCCESS) << run.story;
  EXPECT_TRUE(run.latched_at_end) << run.story;
  EXPECT_EQ(run.damage_events, 0) << run.story;
  const sim::EStopParams datasheet =
      sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/estop_press.yaml").estops.at(0).params;
  EXPECT_NEAR(run.max_true_stroke_m, 0.00775, 0.00025) << "the push ends at its stroke: " << run.story;
  EXPECT_LT(run.max_true_stroke_m, datasheet.stop_at_m) << run.story;
  EXPECT_LT(run.max_effort_ratio, 1.0) << run.story;
  std::cout << "peak efforts: " << efforts(run) << "\n";
}

TEST(ButtonStrokeTracker, BelievesALatchAndAReleaseOnlyPastItsMeasurementMargin)
{
  proprioception::ButtonGeometry g;  // cap at the origin, +z out, latch 5.5 mm, reset 60°
  g.latch_margin_m = 0.001;
  g.reset_margin_rad = 0.02;
  proprioception::ButtonStrokeTracker button(g, false);
  auto toolAt = [](double z_m, double twist_rad)
  {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(0.0, 0.0, z_m);
    t.linear() = Eigen::AngleAxisd(twist_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return t;
  };
  button.update(toolAt(-0.0060, 0.0), false);
  EXPECT_FALSE(button.latched()) << "6.0 mm is within the margin of the 5.5 mm latch";
  button.update(toolAt(-0.0066, 0.0), false);
  EXPECT_TRUE(button.latched());
  button.update(toolAt(-0.0055, 0.0), true);
  button.update(toolAt(-0.0055, g.reset_angle_rad + 0.01), true);
  EXPECT_TRUE(button.latched()) << "0.01 rad past the reset angle is within the margin";
  button.update(toolAt(-0.0055, g.reset_angle_rad + 0.03), true);
  EXPECT_FALSE(button.latched());
}
