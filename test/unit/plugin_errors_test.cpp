// A strategy, condition, selector or estimator that throws never takes the process down or
// leaves the arm moving: the runtime catches the exception where it calls the plugin, emits an
// event naming the plugin and its message, and fails closed (docs/adaptive.md).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plugin_test_kit.h"

using namespace adaptive_bt;
using namespace adaptive_bt::test;
using ::testing::HasSubstr;

namespace
{
const char* const kSelector = R"(<Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>)";

std::string task(const std::string& body, int max_attempts = 3)
{
  return "<AdaptiveTask name=\"t\" max_attempts=\"" + std::to_string(max_attempts) + "\">" + body +
         "<Recovery><Recover/></Recovery></AdaptiveTask>";
}

}  // namespace

TEST(PluginErrors, AStrategyThatThrowsEndsTheAttemptAsACountedFailureAndTheNextGoesAhead)
{
  Kit k;
  Tree tree = k.load(task(std::string(kSelector) +
                          R"(<Strategy name="a" type="test/Misbehaving" throw_in_attempt="1" throw_on_tick="2"/>)"));
  NodeStatus status = NodeStatus::IDLE;
  ASSERT_NO_THROW(status = k.run(tree));
  EXPECT_EQ(status, NodeStatus::SUCCESS);
  const TaskReport& r = *k.runtime->report("t");
  ASSERT_EQ(r.attempts.size(), 2u);
  EXPECT_EQ(r.attempts[0].record.outcome, AttemptOutcome::STRATEGY_FAILED);
  EXPECT_EQ(r.attempts[0].record.ended_by, "a");
  EXPECT_THAT(r.attempts[0].record.reason, HasSubstr("strategy 'a' threw: "));
  EXPECT_THAT(r.attempts[0].record.reason, HasSubstr("motion planner crashed"));
  EXPECT_TRUE(r.attempts[0].counted);
  EXPECT_EQ(r.attempts[1].record.outcome, AttemptOutcome::TASK_COMPLETE);
  EXPECT_EQ(r.counted_attempts, 2);
  // The event names the plugin; the arm was stopped; the recovery ran before the re-attempt.
  const auto errors = k.eventsOf(RuntimeEvent::Type::PLUGIN_ERROR);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0]->plugin, "strategy 'a' (test/Misbehaving)");
  EXPECT_THAT(errors[0]->reason, HasSubstr("motion planner crashed"));
  EXPECT_THAT(errors[0]->toJson(), HasSubstr("\"event\":\"plugin_error\""));
  EXPECT_GE(k.journal->arm_cancels, 1);
  EXPECT_FALSE(k.journal->arm_moving);
  const int threw_at = k.journal->tickOf("run(a)");
  EXPECT_GE(k.journal->tickOf("recover"), threw_at);
}

TEST(PluginErrors, AStrategyWhoseHaltThrowsStillHasItsArmStopped)
{
  // The strategy condition fires on its third check: the strategy is halted, and its halt throws.
  Kit k;
  Tree tree = k.load(task(std::string(kSelector) +
                              R"(<Strategy name="a" type="test/Misbehaving" ticks="50" throw_on_halt="true"/>
                                 <StrategyCondition name="limit" type="test/Misbehaving" after="3"/>)",
                          1));
  NodeStatus status = NodeStatus::IDLE;
  ASSERT_NO_THROW(status = k.run(tree));
  EXPECT_EQ(status, NodeStatus::FAILURE);  // the only attempt allowed was used up
  const TaskReport& r = *k.runtime->report("t");
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_EQ(r.attempts[0].record.ended_by, "limit");  // the condition ended it, the halt's error came after
  EXPECT_FALSE(k.journal->arm_moving);
  EXPECT_EQ(k.journal->arm_cancels, 1);  // the runtime's own cancel: the strategy's halt threw first
  const auto errors = k.eventsOf(RuntimeEvent::Type::PLUGIN_ERROR);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(errors[0]->reason, HasSubstr("while being halted: "));
  EXPECT_THAT(errors[0]->reason, HasSubstr("cannot stop"));
}

TEST(PluginErrors, AStrategyConditionThatThrowsIsViolatedAndHaltsTheStrategyInTheSameTick)
{
  Kit k;
  Tree tree = k.load(task(std::string(kSelector) + R"(<Strategy name="a" type="test/Misbehaving" ticks="20"/>
      <StrategyCondition name="limit" type="test/Misbehaving" throw_on_check="4" throw_in_attempt="1"/>)"));
  ASSERT_EQ(k.run(tree), NodeStatus::SUCCESS);
  const TaskReport& r = *k.runtime->report("t");
  ASSERT_EQ(r.attempts.size(), 2u);
  EXPECT_EQ(r.attempts[0].record.outcome, AttemptOutcome::CONDITION_FIRED);
  EXPECT_EQ(r.attempts[0].record.ended_by, "limit");
  EXPECT_THAT(r.attempts[0].record.reason, HasSubstr("condition 'limit' check() threw: sensor driver crashed"));
  EXPECT_TRUE(r.attempts[0].counted);  // fail closed, and counted: a broken sensor must not loop for ever
  EXPECT_EQ(k.journal->tickOf("halt(a)"), k.journal->tickOf("throw(limit)"));
  ASSERT_EQ(k.eventsOf(RuntimeEvent::Type::PLUGIN_ERROR).size(), 1u);
  EXPECT_EQ(k.eventsOf(RuntimeEvent::Type::PLUGIN_ERROR)[0]->plugin, "condition 'limit' (test/Misbehaving)");
}

TEST(PluginErrors, ATaskConditionThatThrowsIsNotDoneAndEndsTheAttemptAsAFailure)
{
  Kit k;
  Tree tree = k.load(task(std::string(kSelector) + R"(<Strategy name="a" type="test/Misbehaving" ticks="20"/>
      <TaskCondition name="done" type="test/Misbehaving" task="true" after="6" throw_on_check="3"
                     throw_in_attempt="1"/>)"));
  ASSERT_EQ(k.run(tree), NodeStatus::SUCCESS);
  const TaskReport& r = *k.runtime->report("t");
  ASSERT_EQ(r.attempts.size(), 2u);
  // Not "task complete": nobody can tell. The strategy stopped in the tick the condition threw.
  EXPECT_EQ(r.attempts[0].record.outcome, AttemptOutcome::CONDITION_FIRED);
  EXPECT_EQ(r.attempts[0].record.ended_by, "done");
  EXPECT_THAT(r.attempts[0].record.reason, HasSubstr("task condition 'done' check() threw"));
  EXPECT_TRUE(r.attempts[0].counted);
  EXPECT_EQ(k.journal->tickOf("halt(a)"), k.journal->tickOf("throw(done)"));
  EXPECT_EQ(r.attempts[1].record.outcome, AttemptOutcome::TASK_COMPLETE);
}

TEST(PluginErrors, AConditionWhoseResetThrowsIsViolatedForThatAttempt)
{
  Kit k;
  Tree tree = k.load(task(std::string(kSelector) + R"(<Strategy name="a" type="test/Misbehaving"/>
      <StrategyCondition name="limit" type="test/Misbehaving" throw_on_reset="true" throw_in_attempt="1"/>)"));
  ASSERT_EQ(k.run(tree), NodeStatus::SUCCESS);
  const TaskReport& r = *k.runtime->report("t");
  ASSERT_EQ(r.attempts.size(), 2u);
  EXPECT_EQ(r.attempts[0].record.ended_by, "limit");
  EXPECT_THAT(r.attempts[0].record.reason, HasSubstr("its resetForAttempt() threw"));
  EXPECT_THAT(k.eventsOf(RuntimeEvent::Type::PLUGIN_ERROR)[0]->reason, HasSubstr("reset failed"));
}

TEST(PluginErrors, ASelectorThatThrowsFailsTheAttemptAndIsAskedAgain)
{
  Kit k;
  Tree tree = k.load(task(R"(<Selector name="sel" type="test/Misbehaving" throw_on_call="1"/>
      <Strategy name="a" type="test/Misbehaving"/>)"));
  ASSERT_EQ(k.run(tree), NodeStatus::SUCCESS);
  const TaskReport& r = *k.runtime->report("t");
  ASSERT_EQ(r.attempts.size(), 2u);
  EXPECT_EQ(r.attempts[0].record.outcome, AttemptOutcome::STRATEGY_FAILED);
  EXPECT_EQ(r.attempts[0].record.ended_by, "sel");
  EXPECT_EQ(r.attempts[0].record.strategy, "");
  EXPECT_THAT(r.attempts[0].record.reason, HasSubstr("selector 'sel' select() threw: selector database unreachable"));
  EXPECT_TRUE(r.attempts[0].counted);
  EXPECT_EQ(r.attempts[1].record.strategy, "a");
  EXPECT_EQ(k.last_selector->seen.size(), 2u);
  // No strategy ran in the failed attempt: the one start is the second attempt's.
  EXPECT_EQ(std::count_if(k.journal->log.begin(), k.journal->log.end(),
                          [](const std::string& l) { return l.rfind("start(a)", 0) == 0; }),
            1);
}

TEST(PluginErrors, ASelectorThatThrowsEveryTimeExhaustsTheAttempts)
{
  Kit k;
  Tree tree = k.load(task(R"(<Selector name="sel" type="test/Misbehaving" throw_on_call="1"/>
      <Strategy name="a" type="test/Misbehaving"/>)",
                          1));
  EXPECT_EQ(k.run(tree), NodeStatus::FAILURE);
  EXPECT_THAT(k.runtime->report("t")->exit_reason, HasSubstr("attempts exhausted"));
}

class EstimatorFailure : public ::testing::TestWithParam<std::string>
{
};

TEST_P(EstimatorFailure, LeavesTheStateUnknownForThatAttemptAndInventsNothing)
{
  // The first attempt's estimates fail (the selector's and the samples'); later ones work.
  Kit k;
  Tree tree = k.load(
      task(R"(<Selector name="sel" type="test/Misbehaving"/><Estimator name="est" type="test/Misbehaving" fail=")" +
           GetParam() + R"(" fail_from="1" fail_to="4"/>
      <Strategy name="a" type="test/Misbehaving" ticks="5" throw_in_attempt="1" throw_on_tick="4"/>)"));
  NodeStatus status = NodeStatus::IDLE;
  ASSERT_NO_THROW(status = k.run(tree));
  ASSERT_EQ(status, NodeStatus::SUCCESS);
  // The selector saw the state as unavailable, not as a number.
  ASSERT_GE(k.last_selector->seen.size(), 2u);
  EXPECT_FALSE(k.last_selector->seen[0].available);
  EXPECT_TRUE(std::isnan(k.last_selector->seen[0].value));
  EXPECT_TRUE(k.last_selector->seen[1].available);
  const TaskReport& r = *k.runtime->report("t");
  ASSERT_EQ(r.attempts.size(), 2u);
  EXPECT_FALSE(r.attempts[0].record.state_known);
  EXPECT_TRUE(r.attempts[1].record.state_known);
  EXPECT_DOUBLE_EQ(r.attempts[1].record.start_state, 0.0);
  // One event per attempt in which it failed, naming the estimator.
  const auto errors = k.eventsOf(RuntimeEvent::Type::PLUGIN_ERROR);
  ASSERT_GE(errors.size(), 1u);
  EXPECT_EQ(errors[0]->plugin, "estimator 'est' (test/Misbehaving)");
  EXPECT_THAT(errors[0]->reason, HasSubstr("the task state is unknown for this attempt"));
  EXPECT_THAT(k.eventsOf(RuntimeEvent::Type::ATTEMPT_ENDED)[0]->toJson(), HasSubstr("\"start_state\":null"));
  // Both attempts reached the store, the first with its state marked unknown.
  EXPECT_EQ(k.store->counts().attempts, 2u);
  for (const auto* e : errors)
    EXPECT_THAT(e->plugin, ::testing::Not(HasSubstr("experience store"))) << e->reason;
}

INSTANTIATE_TEST_SUITE_P(ThrowsOrNaN, EstimatorFailure, ::testing::Values("throw", "nan"));
