// The adaptive task end to end with scripted stand-in strategies and a valve whose torque
// curve produces the efforts: the paper's qualitative behaviours (section VIII), the attempt
// accounting of its protocol, and the condition monitor's halting.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <iostream>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/core/clock.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/shipped_plugins.h"
#include "valve_world.h"

using namespace adaptive_bt;
using namespace adaptive_bt::test;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

namespace
{
/// A strategy condition that always fires, with a configurable re-attempt cause.
class AlwaysViolatedCondition : public Condition
{
public:
  ConditionKind kind() const override { return ConditionKind::STRATEGY; }

protected:
  void onConfigure(const ParameterMap&, const ResourceRegistry&) override {}
  ConditionResult onCheck(const ConditionContext&) override { return { false, "always violated" }; }
};

class RetractNode : public StatefulActionNode
{
public:
  RetractNode(const std::string& name, const NodeConfig& config, ValveWorld* w)
      : StatefulActionNode(name, config), w_(w)
  {
  }
  static PortsList providedPorts() { return {}; }

protected:
  NodeStatus onStart() override
  {
    w_->log.push_back("recover@" + std::to_string(w_->tick));
    w_->twisting = false;
    ticks_ = 0;
    return NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override { return ++ticks_ >= 50 ? NodeStatus::SUCCESS : NodeStatus::RUNNING; }
  void onHalted() override {}

private:
  ValveWorld* w_;
  int ticks_ = 0;
};

const char* const kLowTorque =
    R"(<Strategy name="low_torque" type="test/TestTwistStrategy" rate_rad_s="1.0" max_twist_rad="1.5708"
          overhead_s="2" load_joint="wrist" lever="1" direction="DIR" joints="wrist" effort_limits_nm="10"
          nominal_attempt_duration_s="3.6" nominal_progress_per_attempt="1.5708" nominal_overhead_s="2"/>)";
const char* const kHighTorque =
    R"(<Strategy name="high_torque" type="test/TestTwistStrategy" rate_rad_s="0.2" max_twist_rad="1.5708"
          overhead_s="4" load_joint="elbow" lever="0.8" direction="DIR" joints="wrist;elbow" effort_limits_nm="10;40"
          nominal_attempt_duration_s="11.9" nominal_progress_per_attempt="1.5708" nominal_overhead_s="4"/>)";

std::string replaceAll(std::string s, const std::string& from, const std::string& to)
{
  for (size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size()))
    s.replace(pos, from.size(), to);
  return s;
}

struct Harness
{
  std::shared_ptr<ValveWorld> world = std::make_shared<ValveWorld>();
  std::shared_ptr<ResourceRegistry> resources = std::make_shared<ResourceRegistry>();
  std::shared_ptr<PluginCatalog> catalog = std::make_shared<PluginCatalog>();
  std::shared_ptr<ExperienceStore> store;
  std::shared_ptr<ManualClock> clock = std::make_shared<ManualClock>();
  std::unique_ptr<NodeFactory> factory = std::make_unique<NodeFactory>();
  std::unique_ptr<AdaptiveRuntime> runtime;
  std::vector<RuntimeEvent> events;
  std::shared_ptr<ValveOpenedCondition> opened;
  /// Called before each step of run() (a test's fault injection).
  std::function<void()> before_step;

  explicit Harness(std::shared_ptr<ExperienceStore> s = std::make_shared<SqliteExperienceStore>(":memory:"))
      : store(std::move(s))
  {
    resources->add<JointStateSource>(world);
    resources->add<DeviceStateSource>(std::make_shared<ValveDevice>(world));
    addShippedPlugins(*catalog);
    auto w = world;
    catalog->addFactory<Strategy>("test/TestTwistStrategy", [w] { return std::make_shared<TestTwistStrategy>(w); });
    catalog->addFactory<Condition>("test/ValveTight", [w] { return std::make_shared<ValveTightCondition>(w); });
    catalog->addFactory<Condition>("test/ValveOpened",
                                   [this, w]
                                   {
                                     opened = std::make_shared<ValveOpenedCondition>(w);
                                     return opened;
                                   });
    catalog->add<Condition, AlwaysViolatedCondition>("test/AlwaysViolated");
    runtime = std::make_unique<AdaptiveRuntime>(resources, catalog, store);
    runtime->install(*factory);
    runtime->setEventSink(
        [this](const RuntimeEvent& e)
        {
          events.push_back(e);
          if (getenv("ABT_TEST_VERBOSE"))
            std::cerr << e.toJson() << "\n";
        });
    factory->setClock(clock);
    ValveWorld* wp = world.get();
    factory->registerSimpleAction("ViewDevice",
                                  [wp](TreeNode&)
                                  {
                                    wp->log.push_back("setup@" + std::to_string(wp->tick));
                                    return NodeStatus::SUCCESS;
                                  });
    factory->registerBuilder(makeManifest<RetractNode>("Retract"), [wp](const std::string& n, const NodeConfig& c)
                             { return std::make_unique<RetractNode>(n, c, wp); });
  }

  /// Steps the world and ticks the tree (one root tick per 0.1 s control step) until done.
  NodeStatus run(Tree& tree, int max_ticks = 100000, double dt_s = 0.02)
  {
    for (int i = 0; i < max_ticks; ++i)
    {
      if (before_step)
        before_step();
      world->tick++;
      world->step(dt_s);
      clock->advance(std::chrono::duration_cast<Clock::Duration>(std::chrono::duration<double>(dt_s)));
      const NodeStatus s = tree.tickOnce();
      if (s != NodeStatus::RUNNING)
        return s;
    }
    return NodeStatus::RUNNING;
  }

  std::vector<std::string> strategiesTried(const std::string& task) const
  {
    std::vector<std::string> out;
    for (const auto& a : runtime->report(task)->attempts)
      out.push_back(a.record.strategy);
    return out;
  }
};

std::string valveTask(const std::string& name, const std::string& mode, const std::string& strategies,
                      const std::string& selector = "adaptive_bt/CostMinimizingSelector", int max_attempts = 5,
                      const std::string& extra_conditions = "")
{
  const bool tighten = mode == "tighten";
  std::string s = strategies;
  s = replaceAll(s, "DIR", tighten ? "close" : "open");
  return std::string(R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">)") +
         "<AdaptiveTask name=\"" + name + "\" max_attempts=\"" + std::to_string(max_attempts) +
         "\" state_window=\"-0.3;0.3\" state_bin_width=\"0.05\">" + "<Selector name=\"selector\" type=\"" + selector +
         "\"/>" + "<Estimator name=\"rotation\" type=\"adaptive_bt/ValveRotationEstimator\" mode=\"" + mode +
         "\" default_rotation_rad=\"12.6\" target_rotation_rad=\"3.0\"/>" + s +
         (tighten ? R"(<TaskCondition name="valve_tight" type="test/ValveTight"/>)"
                  : R"(<TaskCondition name="valve_opened" type="test/ValveOpened" target_rotation_rad="3.0"/>)") +
         R"(<StrategyCondition name="effort_limit" type="adaptive_bt/EffortLimitCondition" stale_after_s="0.5"/>)" +
         extra_conditions +
         R"(<Setup><ViewDevice/></Setup><Recovery><Retract/></Recovery></AdaptiveTask></BehaviorTree></root>)";
}

}  // namespace

TEST(AdaptiveTask, TighteningStartsFastAndSwitchesToHighTorqueAtTheEffortSpike)
{
  Harness h;
  h.runtime->setOptions({ "run", "B", "needle", 1, 0, /*include_earlier_trials=*/false });
  Tree tree = h.factory->createTreeFromText(valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque));
  ASSERT_EQ(h.run(tree), NodeStatus::SUCCESS);
  const TaskReport& r = *h.runtime->report("tighten");
  EXPECT_TRUE(r.success);
  // 1.57 + 1.57 rad with low torque (bounded motions, not counted), then the spike near
  // tight (3.75 rad): effort limit, a switch (not counted), and high torque finishes.
  EXPECT_THAT(h.strategiesTried("tighten"), ElementsAre("low_torque", "low_torque", "low_torque", "high_torque"));
  EXPECT_EQ(r.attempts[0].record.outcome, AttemptOutcome::STRATEGY_FINISHED);
  EXPECT_EQ(r.attempts[2].record.outcome, AttemptOutcome::CONDITION_FIRED);
  EXPECT_EQ(r.attempts[2].record.ended_by, "effort_limit");
  EXPECT_THAT(r.attempts[2].record.reason, HasSubstr("wrist effort"));
  EXPECT_FALSE(r.attempts[2].counted);
  EXPECT_TRUE(r.attempts[2].counted_decided);
  EXPECT_EQ(r.attempts[3].record.outcome, AttemptOutcome::TASK_COMPLETE);
  EXPECT_EQ(r.counted_attempts, 1);
  EXPECT_EQ(h.world->damage_events, 0);
  EXPECT_NEAR(h.world->theta_rad, h.world->theta_tight_rad, 1e-9);
  EXPECT_GT(r.max_effort_ratio, 1.0);  // the spike went just past the low-torque safe limit
  EXPECT_LT(r.max_effort_ratio, 1.5);

  // The selection that switched says why: low torque is infeasible at the wrist.
  const RuntimeEvent* switch_event = nullptr;
  for (const auto& e : h.events)
    if (e.type == RuntimeEvent::Type::STRATEGY_SELECTED && e.selection.strategy == "high_torque")
      switch_event = &e;
  ASSERT_NE(switch_event, nullptr);
  EXPECT_FALSE(switch_event->selection.assessments[0].feasible);
  EXPECT_EQ(switch_event->selection.assessments[0].limiting_joint, "wrist");
  EXPECT_GT(switch_event->selection.assessments[0].samples, 0u);
  EXPECT_THAT(switch_event->toJson(), HasSubstr("\"limiting_joint\":\"wrist\""));

  // Everything was recorded: 4 attempts with samples, and the offset that makes tight read 0.
  EXPECT_EQ(h.store->counts().attempts, 4u);
  EXPECT_GT(h.store->counts().samples, 100u);
}

TEST(AdaptiveTask, LooseningWithoutDataTriesLowSwitchesToHighThenReturnsToLow)
{
  Harness h;
  h.world->theta_rad = h.world->theta_tight_rad;  // seated
  h.runtime->setOptions({ "run", "B", "needle", 1, 0, false });
  Tree tree = h.factory->createTreeFromText(valveTask("loosen", "loosen", std::string(kLowTorque) + kHighTorque));
  h.opened->start_theta_rad = h.world->theta_rad;
  ASSERT_EQ(h.run(tree), NodeStatus::SUCCESS);
  const TaskReport& r = *h.runtime->report("loosen");
  EXPECT_THAT(h.strategiesTried("loosen"), ElementsAre("low_torque", "high_torque", "low_torque"));
  EXPECT_EQ(r.attempts[0].record.ended_by, "effort_limit");  // the breakaway torque
  EXPECT_EQ(r.attempts[1].record.outcome, AttemptOutcome::STRATEGY_FINISHED);
  EXPECT_EQ(r.attempts[2].record.outcome, AttemptOutcome::TASK_COMPLETE);
  EXPECT_EQ(r.counted_attempts, 1);
  EXPECT_EQ(h.world->damage_events, 0);
}

TEST(AdaptiveTask, LooseningWithPastDataStartsWithHighTorque)
{
  auto store = std::make_shared<SqliteExperienceStore>(":memory:");
  for (int trial = 0; trial < 2; ++trial)
  {
    Harness h(store);
    h.world->theta_rad = h.world->theta_tight_rad;
    h.runtime->setOptions({ "run", "C", "needle", 1, trial, /*include_earlier_trials=*/true });
    Tree tree = h.factory->createTreeFromText(valveTask("loosen", "loosen", std::string(kLowTorque) + kHighTorque));
    h.opened->start_theta_rad = h.world->theta_rad;
    ASSERT_EQ(h.run(tree), NodeStatus::SUCCESS);
    if (trial == 0)
      EXPECT_THAT(h.strategiesTried("loosen"), ElementsAre("low_torque", "high_torque", "low_torque"));
    else
      EXPECT_THAT(h.strategiesTried("loosen"), ElementsAre("high_torque", "low_torque"));
  }
}

TEST(AdaptiveTask, AblationBViewIgnoresEarlierTrials)
{
  auto store = std::make_shared<SqliteExperienceStore>(":memory:");
  for (int trial = 0; trial < 2; ++trial)
  {
    Harness h(store);
    h.world->theta_rad = h.world->theta_tight_rad;
    h.runtime->setOptions({ "run", "B", "needle", 1, trial, /*include_earlier_trials=*/false });
    Tree tree = h.factory->createTreeFromText(valveTask("loosen", "loosen", std::string(kLowTorque) + kHighTorque));
    h.opened->start_theta_rad = h.world->theta_rad;
    ASSERT_EQ(h.run(tree), NodeStatus::SUCCESS);
    EXPECT_THAT(h.strategiesTried("loosen"), ElementsAre("low_torque", "high_torque", "low_torque")) << trial;
  }
  EXPECT_EQ(store->counts().attempts, 6u);  // every attempt is recorded whatever the view
}

TEST(AdaptiveTask, KnownRotationChoosesTheStartStrategyFromPastData)
{
  // Trial 0 (unknown rotation) produces data; with an accurate known rotation the selector then
  // starts with high torque when little rotation remains (a switch would cost more than it
  // saves) and with low torque when much remains: the paper's Fig. 7.
  auto store = std::make_shared<SqliteExperienceStore>(":memory:");
  {
    Harness h(store);
    h.runtime->setOptions({ "run", "C", "needle", 1, 0, true });
    Tree tree = h.factory->createTreeFromText(valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque));
    ASSERT_EQ(h.run(tree), NodeStatus::SUCCESS);
  }
  auto first_strategy = [&](double known_rotation_rad, int trial)
  {
    Harness h(store);
    h.world->theta_rad = h.world->theta_tight_rad - known_rotation_rad;
    h.runtime->setOptions({ "run", "C", "needle", 1, trial, true });
    h.runtime->setKnownInitialState("tighten", known_rotation_rad);
    Tree tree = h.factory->createTreeFromText(valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque));
    EXPECT_EQ(h.run(tree), NodeStatus::SUCCESS);
    EXPECT_EQ(h.world->damage_events, 0);
    return h.strategiesTried("tighten").front();
  };
  EXPECT_EQ(first_strategy(0.5, 1), "high_torque");
  EXPECT_EQ(first_strategy(3.0, 2), "low_torque");
}

TEST(AdaptiveTask, SingleLowTorqueStrategyExitsFailedWhenNothingIsFeasible)
{
  Harness h;
  h.runtime->setOptions({ "run", "A", "needle", 1, 0, false });
  h.world->theta_rad = 3.5;  // close to seating: the spike comes in the first attempt
  Tree tree = h.factory->createTreeFromText(valveTask("tighten", "tighten", kLowTorque));
  ASSERT_EQ(h.run(tree), NodeStatus::FAILURE);
  const TaskReport& r = *h.runtime->report("tighten");
  EXPECT_FALSE(r.success);
  EXPECT_THAT(r.exit_reason, HasSubstr("no feasible strategy"));
  EXPECT_THAT(r.exit_reason, HasSubstr("wrist"));
  // The aborted attempt counts (no switch happened): "0 %, Aborted" after attempt 1.
  EXPECT_EQ(r.counted_attempts, 1);
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_TRUE(r.attempts[0].counted);
  EXPECT_EQ(h.world->damage_events, 0);
}

TEST(AdaptiveTask, CountedFailuresUseUpMaxAttempts)
{
  Harness h;
  Tree tree = h.factory->createTreeFromText(
      valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque, "adaptive_bt/CostMinimizingSelector", 3,
                R"(<StrategyCondition name="never" type="test/AlwaysViolated" reattempt="counted"/>)"));
  ASSERT_EQ(h.run(tree), NodeStatus::FAILURE);
  const TaskReport& r = *h.runtime->report("tighten");
  EXPECT_EQ(r.counted_attempts, 3);
  EXPECT_EQ(r.attempts.size(), 3u);
  EXPECT_THAT(r.exit_reason, HasSubstr("attempts exhausted"));
}

TEST(AdaptiveTask, RegraspReattemptsDoNotCount)
{
  Harness h;
  Tree tree = h.factory->createTreeFromText(
      valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque, "adaptive_bt/CostMinimizingSelector", 2,
                R"(<StrategyCondition name="pose_limit" type="test/AlwaysViolated" reattempt="regrasp"/>)"));
  ASSERT_EQ(h.run(tree), NodeStatus::FAILURE);
  const TaskReport& r = *h.runtime->report("tighten");
  // Never counted, so it stops at the cap on re-attempts (20 x max_attempts), not at 2.
  EXPECT_EQ(r.counted_attempts, 0);
  EXPECT_EQ(r.attempts.size(), 40u);
  EXPECT_THAT(r.exit_reason, HasSubstr("too many re-attempts"));
}

TEST(AdaptiveTask, AStrategysOwnPoseLimitAsksForARegraspThatDoesNotCount)
{
  // Low torque may turn the handle 1 rad per grasp (its own condition), less than its 1.57 rad
  // motion: every low-torque attempt ends in a regrasp, none counts.
  Harness h;
  std::string low = replaceAll(kLowTorque, "load_joint=\"wrist\"", "load_joint=\"wrist\" pose_limit_rad=\"1.0\"");
  Tree tree = h.factory->createTreeFromText(
      valveTask("tighten", "tighten", low + kHighTorque, "adaptive_bt/CostMinimizingSelector", 1));
  ASSERT_EQ(h.run(tree), NodeStatus::SUCCESS);
  const TaskReport& r = *h.runtime->report("tighten");
  int regrasps = 0;
  for (const auto& a : r.attempts)
    if (a.record.ended_by == "low_torque.pose_limit")
    {
      ++regrasps;
      EXPECT_EQ(a.record.cause, ReattemptCause::REGRASP);
      EXPECT_FALSE(a.counted);
    }
  EXPECT_GE(regrasps, 3);
  EXPECT_EQ(r.counted_attempts, 1);  // max_attempts = 1 was enough
  EXPECT_EQ(r.attempts.back().record.strategy, "high_torque");
  // The pose limit is checked only while low torque runs: high torque turned further per grasp.
  EXPECT_THAT(
      h.factory->expandToXml(
          valveTask("tighten", "tighten", low + kHighTorque, "adaptive_bt/CostMinimizingSelector", 1)),
      HasSubstr("<ReactiveSequence name=\"low_torque.Conditions\" _successIf=\"tighten_strategy != 'low_torque'\">"));
}

TEST(AdaptiveTask, StrategySwitchToTheSameStrategyCounts)
{
  // The fixed-order selector with only low torque: after the effort limit the "switch" would
  // pick low torque again if it were not ruled out; ruled out -> nothing feasible.
  Harness h;
  h.world->theta_rad = 3.5;
  Tree tree =
      h.factory->createTreeFromText(valveTask("tighten", "tighten", kLowTorque, "adaptive_bt/FixedOrderSelector"));
  ASSERT_EQ(h.run(tree), NodeStatus::FAILURE);
  EXPECT_EQ(h.runtime->report("tighten")->counted_attempts, 1);
  EXPECT_THAT(h.runtime->report("tighten")->exit_reason, HasSubstr("ruled out"));
}

TEST(AdaptiveTask, FixedOrderBaselineKeepsHighTorqueAfterLowWasRuledOut)
{
  Harness h;
  h.world->theta_rad = h.world->theta_tight_rad;
  Tree tree = h.factory->createTreeFromText(
      valveTask("loosen", "loosen", std::string(kLowTorque) + kHighTorque, "adaptive_bt/FixedOrderSelector"));
  h.opened->start_theta_rad = h.world->theta_rad;
  ASSERT_EQ(h.run(tree), NodeStatus::SUCCESS);
  EXPECT_THAT(h.strategiesTried("loosen"), ElementsAre("low_torque", "high_torque", "high_torque"));
  EXPECT_EQ(h.runtime->report("loosen")->counted_attempts, 1);
}

TEST(AdaptiveTask, StrategyConditionHaltsTheStrategyInTheSameTickAndRecoveryRunsBeforeTheNextAttempt)
{
  Harness h;
  h.world->theta_rad = 3.5;
  Tree tree = h.factory->createTreeFromText(valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque));
  ASSERT_EQ(h.run(tree), NodeStatus::SUCCESS);
  // Find the tick at which the wrist effort first exceeded low torque's 10 Nm: the step
  // before that tick produced the reading; the halt must be logged in that same tick.
  const auto& log = h.world->log;
  auto halt =
      std::find_if(log.begin(), log.end(), [](const std::string& s) { return s.rfind("halt(low_torque)@", 0) == 0; });
  ASSERT_NE(halt, log.end());
  const int halt_tick = std::stoi(halt->substr(halt->find('@') + 1));
  // No tick of the low-torque strategy at or after the halt tick.
  for (auto it = log.begin(); it != log.end(); ++it)
  {
    if (it->rfind("run(low_torque)@", 0) == 0)
    {
      EXPECT_LT(std::stoi(it->substr(it->find('@') + 1)), halt_tick) << *it;
    }
  }
  // Order after the halt: recovery, then the next attempt's setup, then high torque starts.
  auto recover = std::find_if(halt, log.end(), [](const std::string& s) { return s.rfind("recover@", 0) == 0; });
  auto setup = std::find_if(halt, log.end(), [](const std::string& s) { return s.rfind("setup@", 0) == 0; });
  auto high = std::find_if(halt, log.end(), [](const std::string& s) { return s.rfind("start(high_torque)", 0) == 0; });
  ASSERT_NE(recover, log.end());
  ASSERT_NE(setup, log.end());
  ASSERT_NE(high, log.end());
  EXPECT_EQ(*recover, "recover@" + std::to_string(halt_tick));
  EXPECT_LT(recover - log.begin(), setup - log.begin());
  EXPECT_LT(setup - log.begin(), high - log.begin());
  // The attempt ended by the condition holds the sample that showed the spike.
  const auto& attempts = h.runtime->report("tighten")->attempts;
  EXPECT_EQ(attempts.front().record.ended_by, "effort_limit");
}

// A joint-state stream that stops for a while mid-attempt (a loaded machine, a sensor glitch):
// the strategy is stopped in that tick, but the attempt is a sensor fault — not counted, not a
// reason to switch strategy — and no attempt starts until the readings are fresh again.
TEST(AdaptiveTask, AStaleSensorStopsTheStrategyAndTheNextAttemptWaitsForFreshReadings)
{
  Harness h;
  h.world->theta_rad = 1.0;
  Tree tree = h.factory->createTreeFromText(valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque));
  // Frozen for 1.2 s of readings, from 0.4 s into the first attempt (stale after 0.5 s).
  double frozen_at_s = -1.0, thawed_at_s = -1.0;
  int frozen_tick = -1;
  h.before_step = [&]
  {
    const bool selected =
        std::any_of(h.events.begin(), h.events.end(),
                    [](const RuntimeEvent& e) { return e.type == RuntimeEvent::Type::STRATEGY_SELECTED; });
    if (selected && frozen_at_s < 0 && h.world->twisting && h.world->now_s > 0.4)
    {
      frozen_at_s = h.world->now_s;
      frozen_tick = h.world->tick + 1;  // the first step that publishes nothing
      h.world->readings_frozen = true;
    }
    if (frozen_at_s >= 0 && thawed_at_s < 0 && h.world->now_s >= frozen_at_s + 1.2)
    {
      thawed_at_s = h.world->now_s;
      h.world->readings_frozen = false;
    }
  };
  ASSERT_EQ(h.run(tree), NodeStatus::SUCCESS);
  ASSERT_GT(thawed_at_s, 0.0);
  const auto& attempts = h.runtime->report("tighten")->attempts;
  ASSERT_GE(attempts.size(), 2u);
  const AttemptRecord& fault = attempts[0].record;
  EXPECT_EQ(fault.outcome, AttemptOutcome::SENSOR_FAULT);
  EXPECT_EQ(fault.cause, ReattemptCause::NOT_COUNTED);
  EXPECT_EQ(fault.ended_by, "effort_limit");
  EXPECT_THAT(fault.reason, HasSubstr("joint state is stale"));
  EXPECT_FALSE(attempts[0].counted);
  // Halted in the tick the reading went stale (more than 0.5 s = 25 steps after the freeze),
  // not when it came back.
  const auto& log = h.world->log;
  const auto halt =
      std::find_if(log.begin(), log.end(), [](const std::string& e) { return e.rfind("halt(low_torque)@", 0) == 0; });
  ASSERT_NE(halt, log.end());
  EXPECT_NEAR(std::stoi(halt->substr(halt->find('@') + 1)) - frozen_tick, 25, 1) << *halt;
  // The same strategy again (a sensor fault rules nothing out), once the readings were fresh.
  EXPECT_EQ(attempts[1].record.strategy, "low_torque");
  EXPECT_GE(attempts[1].record.started_at_s, thawed_at_s);
  for (size_t k = 1; k < attempts.size(); ++k)
  {
    EXPECT_NE(attempts[k].record.outcome, AttemptOutcome::SENSOR_FAULT) << "attempt " << k;
  }
}

// A stream that never comes back ends the task after sensor_timeout_s with one sensor-fault
// attempt, instead of burning the counted attempts in as many ticks.
TEST(AdaptiveTask, AStreamThatDoesNotComeBackEndsTheTaskAfterTheSensorTimeout)
{
  Harness h;
  h.world->theta_rad = 1.0;
  std::string xml = valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque);
  xml = replaceAll(xml, "<AdaptiveTask name=\"tighten\"", "<AdaptiveTask name=\"tighten\" sensor_timeout_s=\"1.5\"");
  Tree tree = h.factory->createTreeFromText(xml);
  double frozen_at_s = -1.0;
  h.before_step = [&]
  {
    if (frozen_at_s < 0 && h.world->twisting && h.world->now_s > 0.4)
    {
      frozen_at_s = h.world->now_s;
      h.world->readings_frozen = true;
    }
  };
  ASSERT_EQ(h.run(tree, 2000), NodeStatus::FAILURE);
  const TaskReport& r = *h.runtime->report("tighten");
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_EQ(r.attempts[0].record.outcome, AttemptOutcome::SENSOR_FAULT);
  EXPECT_EQ(r.counted_attempts, 0);
  EXPECT_THAT(r.exit_reason, HasSubstr("condition 'effort_limit' could not judge for 1.5 s"));
  EXPECT_THAT(r.exit_reason, HasSubstr("joint state is stale"));
  // Ended 1.5 s after the fault (stale 0.5 s after the freeze), within a tick or two.
  EXPECT_NEAR(r.end_s - (frozen_at_s + 0.5), 1.5, 0.1);
  EXPECT_EQ(h.world->damage_events, 0);
}

TEST(AdaptiveTask, ExpandsToTheArchitectureShape)
{
  Harness h;
  const std::string xml =
      h.factory->expandToXml(valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque));
  EXPECT_THAT(xml, HasSubstr("<AttemptLoop task=\"tighten\" max_attempts=\"5\" name=\"tighten\">"));
  EXPECT_THAT(xml, HasSubstr("<SelectStrategy task=\"tighten\" strategy=\"{tighten_strategy}\""));
  EXPECT_THAT(xml, HasSubstr("<ReactiveFallback name=\"tighten.ConditionMonitor\">"));
  EXPECT_THAT(xml, HasSubstr("<ReactiveSequence name=\"tighten.TaskConditions\">"));
  EXPECT_THAT(xml, HasSubstr("<SubTree ID=\"Strategy.high_torque\" _successIf=\"tighten_strategy != 'high_torque'\""));
  EXPECT_THAT(xml, HasSubstr("<ForceFailure name=\"tighten.Recovery\">"));
  EXPECT_THAT(xml, HasSubstr("<BehaviorTree ID=\"Strategy.low_torque\">"));
  EXPECT_THAT(xml, HasSubstr("<CheckTaskDone task=\"tighten\"/>"));
  // The expanded document loads again as a plain tree (the instances now exist).
  EXPECT_NO_THROW(h.factory->createTreeFromText(xml));
}

TEST(AdaptiveTask, AdaptiveTaskSitsInsideALargerTree)
{
  Harness h;
  std::string xml = valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque);
  xml = replaceAll(xml, "<BehaviorTree ID=\"Main\">", "<BehaviorTree ID=\"Main\"><Sequence><ViewDevice/>");
  xml = replaceAll(xml, "</AdaptiveTask></BehaviorTree>", "</AdaptiveTask><ViewDevice/></Sequence></BehaviorTree>");
  Tree tree = h.factory->createTreeFromText(xml);
  ASSERT_EQ(h.run(tree), NodeStatus::SUCCESS);
  EXPECT_TRUE(h.runtime->report("tighten")->success);
}

TEST(AdaptiveTask, HaltingTheTreeRecordsTheAttemptInFlight)
{
  Harness h;
  Tree tree = h.factory->createTreeFromText(valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque));
  EXPECT_EQ(h.run(tree, 150), NodeStatus::RUNNING);
  tree.haltTree();
  const TaskReport& r = *h.runtime->report("tighten");
  EXPECT_FALSE(r.running);
  EXPECT_FALSE(r.success);
  EXPECT_THAT(r.exit_reason, HasSubstr("halted"));
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_EQ(r.attempts[0].record.outcome, AttemptOutcome::HALTED);
  EXPECT_FALSE(h.world->twisting);
}

TEST(AdaptiveTask, LoadErrorsNameTheProblem)
{
  auto load = [](const std::string& xml) -> std::string
  {
    Harness h;
    try
    {
      h.factory->createTreeFromText(xml, nullptr, "task.xml");
    }
    catch (const LoadError& e)
    {
      return e.what();
    }
    return "loaded";
  };
  const std::string good = valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque);
  EXPECT_THAT(load(replaceAll(good, "lever=\"1\"", "lever=\"1\" levr=\"2\"")), HasSubstr("unknown parameter 'levr'"));
  EXPECT_THAT(load(replaceAll(good, "type=\"test/TestTwistStrategy\" rate_rad_s=\"1.0\"", "rate_rad_s=\"1.0\"")),
              HasSubstr("has no type attribute"));
  EXPECT_THAT(load(replaceAll(good, "adaptive_bt/CostMinimizingSelector", "adaptive_bt/CostMinimising")),
              HasSubstr("known: adaptive_bt/CostMinimizingSelector"));
  EXPECT_THAT(load(replaceAll(good, "<Setup>", "<Stup/><Setup>")), HasSubstr("cannot contain <Stup>"));
  EXPECT_THAT(load(replaceAll(good, "max_attempts=\"5\"", "max_attempts=\"five\"")), HasSubstr("task.xml:1"));
  EXPECT_THAT(load(replaceAll(good, "<TaskCondition name=\"valve_tight\"", "<StrategyCondition name=\"valve_tight\"")),
              HasSubstr("list it as <TaskCondition>"));
  EXPECT_THAT(load(replaceAll(good, "effort_limits_nm=\"10\"", "effort_limits_nm=\"10;20\"")),
              HasSubstr("'joints' names 1 joints but 'effort_limits_nm' has 2 values"));
}

TEST(AdaptiveTask, MissingResourceFailsAtLoadWithItsType)
{
  auto resources = std::make_shared<ResourceRegistry>();  // no joint state, no device
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  AdaptiveRuntime runtime(resources, catalog, nullptr);
  NodeFactory factory;
  runtime.install(factory);
  const std::string xml = R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
    <AdaptiveTask name="t"><Selector name="s" type="adaptive_bt/FixedOrderSelector"/>
      <Estimator name="e" type="adaptive_bt/ValveRotationEstimator"/>
      <Strategy name="a" type="adaptive_bt/SubtreeStrategy" tree="A"/></AdaptiveTask>
    </BehaviorTree><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree></root>)";
  try
  {
    factory.createTreeFromText(xml, nullptr, "t.xml");
    FAIL() << "loaded without its resource";
  }
  catch (const LoadError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("t.xml:3"));
    EXPECT_THAT(e.what(), HasSubstr("needs a resource of type adaptive_bt::DeviceStateSource"));
  }
}

TEST(AdaptiveTask, TaskWithoutTaskConditionsCompletesWhenItsStrategySucceeds)
{
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  AdaptiveRuntime runtime(nullptr, catalog, std::make_shared<SqliteExperienceStore>(":memory:"));
  NodeFactory factory;
  runtime.install(factory);
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">
    <AdaptiveTask name="place"><Selector name="s" type="adaptive_bt/FixedOrderSelector"/>
      <Strategy name="put_down" type="adaptive_bt/SubtreeStrategy" tree="PutDown"/></AdaptiveTask>
    </BehaviorTree><BehaviorTree ID="PutDown"><AlwaysSuccess/></BehaviorTree></root>)";
  Tree tree = factory.createTreeFromText(xml);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  ASSERT_NE(runtime.report("place"), nullptr);
  EXPECT_TRUE(runtime.report("place")->success);
  EXPECT_EQ(runtime.report("place")->counted_attempts, 1);
}

TEST(AdaptiveTask, RecordsOneSamplePerNewJointReadingNotPerTick)
{
  // Three root ticks per control step: each reading is seen three times and sampled once, so
  // there are never more samples than control steps (one reading each).
  Harness h;
  h.runtime->setOptions({ "run", "B", "needle", 1, 0, false });
  Tree tree = h.factory->createTreeFromText(valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque));
  NodeStatus status = NodeStatus::RUNNING;
  int steps = 0;
  for (; steps < 100000 && status == NodeStatus::RUNNING; ++steps)
  {
    h.world->tick++;
    h.world->step(0.02);
    h.clock->advance(std::chrono::milliseconds(20));
    for (int k = 0; k < 3 && status == NodeStatus::RUNNING; ++k)
      status = tree.tickOnce();
  }
  ASSERT_EQ(status, NodeStatus::SUCCESS);
  size_t samples = 0;
  for (const auto& a : h.runtime->report("tighten")->attempts)
    samples += a.sample_count;
  EXPECT_LE(samples, size_t(steps));
  // ...and attempts ran during most of them (setup and recovery take the rest).
  EXPECT_GT(samples, size_t(steps) / 2);
}

TEST(AdaptiveTask, TheAttemptLoopUsesItsMaxAttemptsPort)
{
  // The expanded tree is plain XML: edit the loop's max_attempts and it is what counts.
  Harness h;
  const std::string task =
      valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque, "adaptive_bt/CostMinimizingSelector", 5,
                R"(<StrategyCondition name="never" type="test/AlwaysViolated" reattempt="counted"/>)");
  std::string expanded = h.factory->expandToXml(task);
  const std::string from = "<AttemptLoop task=\"tighten\" max_attempts=\"5\"";
  ASSERT_NE(expanded.find(from), std::string::npos);
  expanded.replace(expanded.find(from), from.size(), "<AttemptLoop task=\"tighten\" max_attempts=\"{budget}\"");
  auto blackboard = Blackboard::create();
  blackboard->set("budget", 2);
  Tree tree = h.factory->createTreeFromText(expanded, blackboard);
  ASSERT_EQ(h.run(tree), NodeStatus::FAILURE);
  EXPECT_EQ(h.runtime->report("tighten")->counted_attempts, 2);
  EXPECT_THAT(h.runtime->report("tighten")->exit_reason, HasSubstr("2 counted attempts of 2 allowed"));
}

TEST(AdaptiveTask, NodesAreBoundToTheirTaskWhenBuilt)
{
  Harness h;
  try
  {
    h.factory->createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="M">
        <AttemptLoop task="nowhere"><AlwaysSuccess/></AttemptLoop></BehaviorTree></root>)");
    FAIL() << "built a node of a task that does not exist";
  }
  catch (const std::exception& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("adaptive task 'nowhere' is not defined"));
  }
  h.factory->createTreeFromText(valveTask("tighten", "tighten", std::string(kLowTorque) + kHighTorque));
  try
  {
    h.factory->createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="M">
        <CheckCondition task="{which}" condition="valve_tight"/></BehaviorTree></root>)");
    FAIL() << "a task named through the blackboard";
  }
  catch (const std::exception& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("port 'task' must be written literally"));
  }
}
