// Selectors against synthetic store data: feasibility windows, time estimates with switches,
// the speed factor of a continuous strategy, the fixed order, and explanations.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/selectors/cost_minimizing_selector.h"
#include "adaptive_bt/selectors/fixed_order_selector.h"
#include "adaptive_bt/strategies/subtree_strategy.h"

using namespace adaptive_bt;
using ::testing::HasSubstr;

namespace
{
std::shared_ptr<Strategy> makeStrategy(const std::string& name, std::map<std::string, std::string> params)
{
  auto s = std::make_shared<strategies::SubtreeStrategy>();
  params["tree"] = "T";
  s->initialize(name, "adaptive_bt/SubtreeStrategy", ParameterMap(params), ResourceRegistry());
  return s;
}

struct Fixture
{
  SqliteExperienceStore store { ":memory:" };
  int64_t trial = 0;
  std::shared_ptr<Strategy> low = makeStrategy("low", { { "joints", "wrist" },
                                                        { "effort_limits_nm", "10" },
                                                        { "nominal_attempt_duration_s", "4" },
                                                        { "nominal_progress_per_attempt", "2" },
                                                        { "nominal_overhead_s", "3" } });
  std::shared_ptr<Strategy> high = makeStrategy("high", { { "joints", "wrist;elbow" },
                                                          { "effort_limits_nm", "30;40" },
                                                          { "nominal_attempt_duration_s", "10" },
                                                          { "nominal_progress_per_attempt", "1" },
                                                          { "nominal_overhead_s", "5" } });
  Fixture()
  {
    store.declareTask("t", 0.05, { "wrist", "elbow" });
    trial = store.beginTrial({ "r", "t", "C", "d", 0, 0 });
  }
  /// Low torque exceeded its wrist limit (14 Nm) between s = 0 and 0.4, and was fine above.
  void recordLowTorqueSpikeNearTight()
  {
    AttemptRecord a;
    a.trial_id = trial;
    a.task = "t";
    a.strategy = "low";
    a.start_state = 3.0;
    a.end_state = 0.0;
    a.outcome = AttemptOutcome::STRATEGY_FINISHED;
    a.cause = ReattemptCause::NOT_COUNTED;
    a.duration_s = 6.0;  // 2 s per rad
    a.joint_names = { "wrist", "elbow" };
    for (int i = 0; i <= 300; ++i)
    {
      const double s = 3.0 - 0.01 * i;
      a.samples.push_back({ 0.02 * i, s, { s < 0.4 ? 14.0 : 2.0, 1.0 } });
    }
    store.recordAttempt(a);
  }
  SelectionRequest request(double s, double goal = 0.0)
  {
    SelectionRequest r;
    r.task = "t";
    r.state.value = s;
    r.state.goal = goal;
    r.candidates = { low.get(), high.get() };
    r.store = &store;
    r.view = { trial, true };
    r.joint_names = { "wrist", "elbow" };
    r.window_lo = -0.2;
    r.window_hi = 0.2;
    return r;
  }
};

std::shared_ptr<StrategySelector> costSelector(std::map<std::string, std::string> params = {})
{
  auto s = std::make_shared<selectors::CostMinimizingSelector>();
  s->initialize("sel", "adaptive_bt/CostMinimizingSelector", ParameterMap(params), ResourceRegistry());
  return s;
}

}  // namespace

TEST(CostMinimizingSelector, WithoutDataAllAreFeasibleAndNominalTimesDecide)
{
  Fixture f;
  auto sel = costSelector();
  const Selection s = sel->select(f.request(3.0));
  ASSERT_TRUE(s.feasible);
  EXPECT_EQ(s.strategy, "low");  // 2 s/rad nominal against 10 s/rad
  ASSERT_EQ(s.assessments.size(), 2u);
  EXPECT_DOUBLE_EQ(s.assessments[0].t_est_s, 3.0 * 2.0);
  EXPECT_DOUBLE_EQ(s.assessments[1].t_est_s, 3.0 * 10.0);
  EXPECT_EQ(s.assessments[0].samples, 0u);
  EXPECT_THAT(s.assessments[0].note, HasSubstr("no data"));
}

TEST(CostMinimizingSelector, RecordedEffortsInTheWindowMakeAStrategyInfeasible)
{
  Fixture f;
  f.recordLowTorqueSpikeNearTight();
  auto sel = costSelector();
  const Selection near_tight = sel->select(f.request(0.3));
  ASSERT_TRUE(near_tight.feasible);
  EXPECT_EQ(near_tight.strategy, "high");
  EXPECT_FALSE(near_tight.assessments[0].feasible);
  EXPECT_EQ(near_tight.assessments[0].limiting_joint, "wrist");
  EXPECT_DOUBLE_EQ(near_tight.assessments[0].effort_nm, 14.0);
  EXPECT_DOUBLE_EQ(near_tight.assessments[0].limit_nm, 10.0);
  EXPECT_GT(near_tight.assessments[0].samples, 0u);
  // At s = 0.65 the window [0.45, 0.85] holds no sample of the spike (s < 0.4): feasible again.
  EXPECT_EQ(sel->select(f.request(0.65)).assessments[0].feasible, true);
}

TEST(CostMinimizingSelector, TimeEstimateIncludesTheSwitchTheDataPredicts)
{
  Fixture f;
  f.recordLowTorqueSpikeNearTight();
  auto sel = costSelector();
  // From s = 3: low is feasible down to x where the spike enters the window (0.4 + 0.2 = 0.6),
  // then pays its switch cost (nominal overhead 3 s) and high finishes 0.6 rad at 10 s/rad.
  const Selection s = sel->select(f.request(3.0));
  EXPECT_EQ(s.strategy, "low");
  const double low_spp = 6.0 / 3.0;  // recorded
  EXPECT_NEAR(s.assessments[0].t_est_s, (3.0 - 0.6) * low_spp + 3.0 + 0.6 * 10.0, 1e-6);
  EXPECT_NEAR(s.assessments[1].t_est_s, 3.0 * 10.0, 1e-9);
  // From s = 0.8 the switch overhead outweighs the 0.2 rad low torque could do: high first.
  const Selection short_task = sel->select(f.request(0.8));
  EXPECT_EQ(short_task.strategy, "high");
  EXPECT_NEAR(short_task.assessments[0].t_est_s, 0.2 * low_spp + 3.0 + 0.6 * 10.0, 1e-6);
  EXPECT_NEAR(short_task.assessments[1].t_est_s, 8.0, 1e-9);
}

TEST(CostMinimizingSelector, NoFeasibleStrategyExplainsEachLimit)
{
  Fixture f;
  AttemptRecord a;
  a.trial_id = f.trial;
  a.task = "t";
  a.joint_names = { "wrist", "elbow" };
  a.outcome = AttemptOutcome::CONDITION_FIRED;
  a.cause = ReattemptCause::STRATEGY_SWITCH;
  for (const char* name : { "low", "high" })
  {
    a.strategy = name;
    a.samples = { { 0.0, 1.0, { 50.0, 50.0 } } };
    f.store.recordAttempt(a);
  }
  auto sel = costSelector();
  const Selection s = sel->select(f.request(1.0));
  EXPECT_FALSE(s.feasible);
  EXPECT_THAT(s.reason, HasSubstr("low: wrist reached 50 Nm > safe 10 Nm"));
  EXPECT_THAT(s.reason, HasSubstr("high: wrist reached 50 Nm > safe 30 Nm"));
}

TEST(CostMinimizingSelector, SpeedFactorFallsWithObjectWeight)
{
  ParameterRange range;
  range.continuous = true;
  range.low = 0.2;
  range.high = 1.0;
  const std::vector<double> alphas = { 0.05, 0.02 };
  const double empty = selectors::CostMinimizingSelector::speedFactor(range, alphas, { 0.0, 0.0 });
  const double light = selectors::CostMinimizingSelector::speedFactor(range, alphas, { 1.0, 2.0 });
  const double heavy = selectors::CostMinimizingSelector::speedFactor(range, alphas, { 6.0, 9.0 });
  const double very_heavy = selectors::CostMinimizingSelector::speedFactor(range, alphas, { -30.0, 40.0 });
  EXPECT_DOUBLE_EQ(empty, 1.0);
  EXPECT_DOUBLE_EQ(light, 1.0 - 0.05 - 0.04);
  EXPECT_DOUBLE_EQ(heavy, 1.0 - 0.3 - 0.18);
  EXPECT_DOUBLE_EQ(very_heavy, 0.2);  // a_L: the max in the appendix's formula
  EXPECT_GT(light, heavy);
}

TEST(CostMinimizingSelector, PackingThroughTheRuntimeSlowsDownForHeavierObjects)
{
  auto snapshots = std::make_shared<EffortSnapshots>();
  auto resources = std::make_shared<ResourceRegistry>();
  resources->add<EffortSnapshots>(snapshots);
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  AdaptiveRuntime runtime(resources, catalog, std::make_shared<SqliteExperienceStore>(":memory:"));
  NodeFactory factory;
  runtime.install(factory);
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main">
      <AdaptiveTask name="pack">
        <Selector name="cost" type="adaptive_bt/CostMinimizingSelector" speed_alphas="0.05;0.02"/>
        <Estimator name="weight" type="adaptive_bt/ObjectWeightEstimator"/>
        <Strategy name="move_to_basket" type="adaptive_bt/SubtreeStrategy" tree="MoveToBasket"
                  parameter_min="0.2" parameter_max="1.0"/>
      </AdaptiveTask>
    </BehaviorTree>
    <BehaviorTree ID="MoveToBasket"><Script code="@speed_used := parameter"/></BehaviorTree>
  </root>)";
  std::vector<double> speeds;
  for (double load_nm : { 0.5, 3.0, 12.0 })
  {
    snapshots->record("pre_lift", 0.0, { 1.0, 3.0 });
    snapshots->record("post_lift", 0.1, { 1.0 + load_nm, 3.0 + 2 * load_nm });
    auto bb = Blackboard::create();
    Tree tree = factory.createTreeFromText(xml, bb);
    ASSERT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
    speeds.push_back(bb->get<double>("speed_used"));
    EXPECT_DOUBLE_EQ(runtime.report("pack")->attempts.front().record.parameter, speeds.back());
  }
  EXPECT_DOUBLE_EQ(speeds[0], 1.0 - 0.05 * 0.5 - 0.02 * 1.0);
  EXPECT_GT(speeds[0], speeds[1]);
  EXPECT_GT(speeds[1], speeds[2]);
  EXPECT_DOUBLE_EQ(speeds[2], 0.2);
}

TEST(FixedOrderSelector, FirstNotRuledOutInTheTrial)
{
  Fixture f;
  auto sel = std::make_shared<selectors::FixedOrderSelector>();
  sel->initialize("fixed", "adaptive_bt/FixedOrderSelector",
                  ParameterMap(std::map<std::string, std::string> { { "order", "low;high" } }), ResourceRegistry());
  SelectionRequest r = f.request(1.0);
  EXPECT_EQ(sel->select(r).strategy, "low");
  // A bounded motion or a regrasp does not rule low torque out; an effort limit does.
  r.trial_attempts.push_back({ "low", AttemptOutcome::STRATEGY_FINISHED, ReattemptCause::NOT_COUNTED, "", 1, 0.5 });
  r.trial_attempts.push_back({ "low", AttemptOutcome::CONDITION_FIRED, ReattemptCause::REGRASP, "pose", 1, 0.5 });
  EXPECT_EQ(sel->select(r).strategy, "low");
  r.trial_attempts.push_back(
      { "low", AttemptOutcome::CONDITION_FIRED, ReattemptCause::STRATEGY_SWITCH, "effort_limit", 1, 0.5 });
  const Selection s = sel->select(r);
  EXPECT_EQ(s.strategy, "high");
  EXPECT_THAT(s.assessments[0].note, HasSubstr("ruled out in this trial by 'effort_limit'"));
  r.trial_attempts.push_back(
      { "high", AttemptOutcome::CONDITION_FIRED, ReattemptCause::STRATEGY_SWITCH, "effort_limit", 1, 0.5 });
  EXPECT_FALSE(sel->select(r).feasible);

  auto bad = std::make_shared<selectors::FixedOrderSelector>();
  bad->initialize("fixed", "adaptive_bt/FixedOrderSelector",
                  ParameterMap(std::map<std::string, std::string> { { "order", "low;medium" } }), ResourceRegistry());
  EXPECT_THROW(bad->select(f.request(1.0)), RuntimeError);
}

TEST(PluginParameters, UnknownAndMalformedParametersAreRejected)
{
  auto s = std::make_shared<selectors::CostMinimizingSelector>();
  try
  {
    s->initialize("sel", "adaptive_bt/CostMinimizingSelector",
                  ParameterMap(std::map<std::string, std::string> { { "speed_alpha", "1" } }), ResourceRegistry());
    FAIL();
  }
  catch (const RuntimeError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("selector 'sel' (adaptive_bt/CostMinimizingSelector): unknown parameter "
                                    "'speed_alpha'; known parameters: speed_alphas"));
  }
  auto t = std::make_shared<selectors::CostMinimizingSelector>();
  EXPECT_THROW(
      t->initialize("sel", "x", ParameterMap(std::map<std::string, std::string> { { "speed_alphas", "0.1;abc" } }),
                    ResourceRegistry()),
      RuntimeError);
}
