// The ROS-free core of the executor: goals on a tree document, their parameters, feedback and
// result, cancel as stop-with-recovery, preemption by a newer goal, and failing closed.

#include "adaptive_bt/executor/task_executor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "adaptive_bt/executor/joined_names.h"
#include "plugin_test_kit.h"

using namespace adaptive_bt;
using namespace adaptive_bt::test;
using ::testing::HasSubstr;
using ::testing::Not;

namespace
{
/// Records the known initial state of each trial it begins.
class KnownStateEstimator : public TaskStateEstimator
{
public:
  static std::vector<std::optional<double>>& trials()
  {
    static std::vector<std::optional<double>> seen;
    return seen;
  }

protected:
  void onInitialize(const ParameterMap&, const ResourceRegistry&) override {}
  void onBeginTrial(const std::optional<double>& known) override { trials().push_back(known); }
  TaskState onEstimate() const override
  {
    TaskState s;
    s.value = 0.0;
    s.goal = 1.0;
    return s;
  }
};

/// The runtime's harness, a task executor over it and a few plain nodes.
struct ExecutorKit
{
  Kit kit;
  std::vector<int> read_values;        // what ReadTarget saw on each tick
  std::vector<std::string> read_text;  // what ReadText saw
  int long_action_halts = 0;
  std::vector<RuntimeEvent> events;
  std::unique_ptr<TaskExecutor> executor;

  /// `prepare` runs before the document is loaded: to add resources and node libraries.
  explicit ExecutorKit(const std::string& trees, bool with_resources = true,
                       const std::function<void(Kit&)>& prepare = {})
  {
    if (prepare)
      prepare(kit);
    kit.catalog->add<TaskStateEstimator, KnownStateEstimator>("test/KnownState");
    kit.factory->registerSimpleCondition("ReadTarget",
                                         [this](TreeNode& node)
                                         {
                                           read_values.push_back(node.getInput<int>("value").value());
                                           return NodeStatus::SUCCESS;
                                         },
                                         { InputPort<int>("value") });
    kit.factory->registerSimpleCondition("ReadText",
                                         [this](TreeNode& node)
                                         {
                                           read_text.push_back(node.getInput<std::string>("value").value());
                                           return NodeStatus::SUCCESS;
                                         },
                                         { InputPort<std::string>("value") });
    kit.factory->registerSimpleAction(
        "Throw", [](TreeNode&) -> NodeStatus { throw std::runtime_error("the gripper driver vanished"); });
    // Non-owning handles: the kit owns the runtime and the factory.
    std::shared_ptr<AdaptiveRuntime> runtime(std::shared_ptr<void>(), kit.runtime.get());
    std::shared_ptr<NodeFactory> factory(std::shared_ptr<void>(), kit.factory.get());
    TreeDocument doc;
    doc.text = "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">" + trees + "</root>";
    doc.name = "goals.xml";
    executor = std::make_unique<TaskExecutor>(runtime, factory, doc, with_resources ? kit.resources : nullptr);
    executor->setEventListener([this](const RuntimeEvent& e) { events.push_back(e); });
  }

  NodeStatus tick()
  {
    kit.journal->tick++;
    kit.clock->advance(std::chrono::milliseconds(10));
    return executor->tick();
  }

  /// Ticks until a goal ends (at most `max_ticks`); returns the ended goals.
  std::vector<GoalResult> runUntilEnded(int max_ticks = 2000)
  {
    for (int i = 0; i < max_ticks; ++i)
    {
      tick();
      auto ended = executor->takeEndedGoals();
      if (!ended.empty())
        return ended;
    }
    return {};
  }
};

const char* const kCompletingTask = R"(<BehaviorTree ID="Main"><AdaptiveTask name="t" max_attempts="3">
      <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
      <Strategy name="a" type="test/Misbehaving" ticks="100"/>
      <TaskCondition name="done" type="test/Misbehaving" task="true" after="4"/>
    </AdaptiveTask></BehaviorTree>)";

/// A task whose strategy moves the arm until stopped, with a recovery of three ticks.
const char* const kEndlessTask = R"(<BehaviorTree ID="Main"><AdaptiveTask name="t" max_attempts="3">
      <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
      <Strategy name="a" type="test/Misbehaving" ticks="1000000"/>
      <Recovery><Recover/></Recovery></AdaptiveTask></BehaviorTree>)";

}  // namespace

TEST(TaskExecutor, AnUnknownTreeIsRejectedWithTheKnownIds)
{
  ExecutorKit k(std::string(kCompletingTask) + R"(<BehaviorTree ID="Other"><AlwaysSuccess/></BehaviorTree>)");
  EXPECT_EQ(k.executor->treeIds(), (std::vector<std::string> { "Main", "Other" }));
  EXPECT_EQ(k.executor->mainTreeId(), "Main");
  const auto r = k.executor->start("Mian", {});
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.message, "unknown tree 'Mian'; goals.xml defines: Main, Other");
  // The strategies' subtrees are registered too, but are not goals.
  EXPECT_THAT(r.message, Not(HasSubstr("Strategy.a")));
  EXPECT_FALSE(k.executor->activeGoal());

  const auto other = k.executor->start("Other", {});
  ASSERT_TRUE(other.accepted) << other.message;
  const auto ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].tree_id, "Other");
  EXPECT_EQ(ended[0].state, GoalState::SUCCEEDED);
}

TEST(TaskExecutor, ADocumentWithoutAMainTreeNeedsAnId)
{
  Kit kit;
  TreeDocument doc;
  doc.text = R"(<root BTCPP_format="4"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree>
                <BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree></root>)";
  doc.name = "two.xml";
  TaskExecutor executor(std::shared_ptr<AdaptiveRuntime>(std::shared_ptr<void>(), kit.runtime.get()),
                        std::shared_ptr<NodeFactory>(std::shared_ptr<void>(), kit.factory.get()), doc);
  EXPECT_EQ(executor.mainTreeId(), "");
  const auto r = executor.start("", {});
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.message, "two.xml names no main tree (main_tree_to_execute) and defines several; name one of: A, B");
  EXPECT_TRUE(executor.start("B", {}).accepted);
}

TEST(TaskExecutor, ATreeThatDoesNotLoadFailsAtConstructionWithItsLine)
{
  Kit kit;
  TreeDocument doc;
  doc.text = "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n  <Sequnce/>\n</BehaviorTree></root>";
  doc.name = "bad.xml";
  try
  {
    TaskExecutor executor(std::shared_ptr<AdaptiveRuntime>(std::shared_ptr<void>(), kit.runtime.get()),
                          std::shared_ptr<NodeFactory>(std::shared_ptr<void>(), kit.factory.get()), doc);
    FAIL() << "loaded a tree with an unknown node";
  }
  catch (const LoadError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("bad.xml:3: unknown node ID 'Sequnce'"));
  }
}

TEST(TaskExecutor, ParametersAreOnTheRootBlackboardBeforeTheFirstTick)
{
  ExecutorKit k(R"(<BehaviorTree ID="Main"><Sequence><ReadTarget value="{target}"/><ReadText value="{order}"/>
                   </Sequence></BehaviorTree>)");
  const auto r = k.executor->start("", { "target=42", "order=apple;milk=2" });
  ASSERT_TRUE(r.accepted) << r.message;
  const auto ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].state, GoalState::SUCCEEDED);
  EXPECT_EQ(k.read_values, (std::vector<int> { 42 }));
  // Only the first '=' separates the key.
  EXPECT_EQ(k.read_text, (std::vector<std::string> { "apple;milk=2" }));
}

TEST(TaskExecutor, MalformedParametersAreRejectedNamingThem)
{
  ExecutorKit k { std::string(kCompletingTask) };
  auto r = k.executor->start("", { "target=1", "novalue" });
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.message, "parameter 2 'novalue': expected key=value");
  r = k.executor->start("", { "my key=1" });
  EXPECT_FALSE(r.accepted);
  EXPECT_THAT(r.message, HasSubstr("'my key' is not a blackboard key"));
  r = k.executor->start("", { "known_state:nope=1" });
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.message,
            "parameter 1 'known_state:nope=1': known_state:TASK=VALUE names no adaptive task of the "
            "document; its tasks: t");
  r = k.executor->start("", { "known_state:t=fast" });
  EXPECT_FALSE(r.accepted);
  EXPECT_THAT(r.message, HasSubstr("the known state of task 't' must be a finite number, not 'fast'"));
  EXPECT_FALSE(k.executor->activeGoal());
}

TEST(TaskExecutor, AValueThatDoesNotConvertToItsPortTypeIsRejected)
{
  ExecutorKit k(R"(<BehaviorTree ID="Main"><ReadTarget value="{target}"/></BehaviorTree>)");
  const auto r = k.executor->start("", { "target=forty-two" });
  // Either refused when written (a typed entry) or when the node reads it: never run as 0.
  if (r.accepted)
  {
    const auto ended = k.runUntilEnded();
    ASSERT_EQ(ended.size(), 1u);
    EXPECT_EQ(ended[0].state, GoalState::ABORTED);
    EXPECT_THAT(ended[0].exit_reason, HasSubstr("forty-two"));
  }
  else
  {
    EXPECT_THAT(r.message, HasSubstr("target=forty-two"));
  }
  EXPECT_TRUE(k.read_values.empty());
}

TEST(TaskExecutor, AKnownStateReachesTheEstimatorForThatGoalOnly)
{
  KnownStateEstimator::trials().clear();
  ExecutorKit k(R"(<BehaviorTree ID="Main"><AdaptiveTask name="t" max_attempts="3">
      <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
      <Estimator name="est" type="test/KnownState"/>
      <Strategy name="a" type="test/Misbehaving" ticks="3"/>
    </AdaptiveTask></BehaviorTree>)");
  ASSERT_TRUE(k.executor->start("", { "known_state:t=0.35" }).accepted);
  ASSERT_EQ(k.runUntilEnded().size(), 1u);
  ASSERT_TRUE(k.executor->start("", {}).accepted);
  ASSERT_EQ(k.runUntilEnded().size(), 1u);
  ASSERT_EQ(KnownStateEstimator::trials().size(), 2u);
  EXPECT_EQ(KnownStateEstimator::trials()[0], std::optional<double>(0.35));
  EXPECT_EQ(KnownStateEstimator::trials()[1], std::nullopt);
}

TEST(TaskExecutor, FeedbackAndResultComeFromTheRuntimeEvents)
{
  ExecutorKit k(kCompletingTask);
  const auto r = k.executor->start("", {});
  ASSERT_TRUE(r.accepted) << r.message;
  // Before the first tick the tree's tasks are listed, not started.
  ASSERT_EQ(k.executor->progress().size(), 1u);
  EXPECT_EQ(k.executor->progress()[0].task, "t");
  EXPECT_FALSE(k.executor->progress()[0].started);
  const uint64_t revision = k.executor->progressRevision();
  k.tick();
  EXPECT_GT(k.executor->progressRevision(), revision);
  const AdaptiveTaskProgress p = k.executor->progress()[0];
  EXPECT_TRUE(p.started);
  EXPECT_TRUE(p.running);
  EXPECT_EQ(p.attempt, 1);
  EXPECT_EQ(p.strategy, "a");
  EXPECT_FALSE(p.explanation.empty());
  const RuntimeEvent* selected = nullptr;
  for (const auto& e : k.events)
    if (e.type == RuntimeEvent::Type::STRATEGY_SELECTED)
      selected = &e;
  ASSERT_NE(selected, nullptr);
  EXPECT_EQ(p.explanation, selected->selection.reason);
  // The tree state is taken after each tick.
  EXPECT_FALSE(k.executor->treeState().empty());
  EXPECT_EQ(k.executor->treeState().front().path.rfind("Main/", 0), 0u);

  const auto ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  const GoalResult& g = ended[0];
  EXPECT_EQ(g.goal, r.goal);
  EXPECT_EQ(g.state, GoalState::SUCCEEDED);
  EXPECT_TRUE(g.success);
  EXPECT_EQ(g.exit_reason, "");
  ASSERT_EQ(g.tasks.size(), 1u);
  EXPECT_EQ(g.tasks[0].task, "t");
  EXPECT_TRUE(g.tasks[0].success);
  EXPECT_EQ(g.tasks[0].counted_attempts, 1);
  EXPECT_EQ(g.tasks[0].attempts, 1);
  ASSERT_EQ(g.progress.size(), 1u);  // the final feedback: the last attempt's end
  EXPECT_FALSE(g.progress[0].running);
  EXPECT_EQ(g.progress[0].ended_attempt, 1);
  EXPECT_EQ(g.progress[0].ended_outcome, "task_complete");
  EXPECT_FALSE(k.executor->activeGoal());
  EXPECT_TRUE(k.executor->treeState().empty());
  EXPECT_EQ(k.executor->tick(), NodeStatus::IDLE);
  // The listener saw every event the runtime emitted.
  ASSERT_FALSE(k.events.empty());
  EXPECT_EQ(k.events.front().type, RuntimeEvent::Type::TASK_STARTED);
  EXPECT_EQ(k.events.back().type, RuntimeEvent::Type::TASK_ENDED);
}

TEST(TaskExecutor, AFailedTaskAbortsTheGoalWithItsReasonAndCountedAttempts)
{
  ExecutorKit k(R"(<BehaviorTree ID="Main"><AdaptiveTask name="t" max_attempts="2">
      <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
      <Strategy name="a" type="test/Misbehaving" ticks="100"/>
      <StrategyCondition name="limit" type="test/Misbehaving" after="3" reattempt="counted"/>
    </AdaptiveTask></BehaviorTree>)");
  ASSERT_TRUE(k.executor->start("", {}).accepted);
  const auto ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  const GoalResult& g = ended[0];
  EXPECT_EQ(g.state, GoalState::ABORTED);
  EXPECT_FALSE(g.success);
  ASSERT_EQ(g.tasks.size(), 1u);
  EXPECT_EQ(g.tasks[0].counted_attempts, 2);
  EXPECT_FALSE(g.tasks[0].success);
  EXPECT_THAT(g.exit_reason, HasSubstr("tree 'Main' returned FAILURE; task 't': " + g.tasks[0].exit_reason));
  const AdaptiveTaskProgress& p = k.executor->progress()[0];
  EXPECT_EQ(p.ended_attempt, 2);
  EXPECT_EQ(p.ended_outcome, "condition_fired");
  EXPECT_EQ(p.ended_by, "limit");
  EXPECT_FALSE(p.end_reason.empty());
  EXPECT_FALSE(p.running);
}

TEST(TaskExecutor, CancelStopsWithRecoveryAndIsPreemptedOnlyAfterIt)
{
  ExecutorKit k(kEndlessTask);
  const auto r = k.executor->start("", {});
  ASSERT_TRUE(r.accepted);
  for (int i = 0; i < 10; ++i)
    ASSERT_EQ(k.tick(), NodeStatus::RUNNING);
  ASSERT_TRUE(k.kit.journal->arm_moving);
  EXPECT_FALSE(k.executor->cancel(r.goal + 100, "no such goal"));
  ASSERT_TRUE(k.executor->cancel(r.goal, "operator pressed Ctrl-C"));
  EXPECT_EQ(k.executor->goalState(r.goal), GoalState::STOPPING);
  EXPECT_TRUE(k.executor->takeEndedGoals().empty());
  k.tick();
  EXPECT_FALSE(k.kit.journal->arm_moving);  // halted in the next tick
  EXPECT_EQ(k.executor->progress()[0].stop_reason, "operator pressed Ctrl-C");
  std::vector<GoalResult> ended;
  for (int i = 0; i < 20 && ended.empty(); ++i)
  {
    k.tick();
    ended = k.executor->takeEndedGoals();
    if (ended.empty())
    {
      EXPECT_FALSE(k.kit.journal->has("recovered")) << "the recovery finished but the goal did not end";
    }
  }
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_TRUE(k.kit.journal->has("recovered"));  // reported only after the recovery completed
  EXPECT_EQ(ended[0].state, GoalState::PREEMPTED);
  EXPECT_FALSE(ended[0].success);
  EXPECT_THAT(ended[0].exit_reason, HasSubstr("cancelled: operator pressed Ctrl-C"));
  ASSERT_EQ(ended[0].tasks.size(), 1u);
  EXPECT_TRUE(ended[0].tasks[0].stopped);
  EXPECT_EQ(ended[0].tasks[0].counted_attempts, 0);
  const TaskReport& report = *k.kit.runtime->report("t");
  ASSERT_EQ(report.attempts.size(), 1u);
  EXPECT_EQ(report.attempts[0].record.outcome, AttemptOutcome::HALTED);
  EXPECT_EQ(k.kit.store->counts().attempts, 1u);
  EXPECT_FALSE(k.executor->activeGoal());
}

TEST(TaskExecutor, WhatFollowsAStoppedTaskDoesNotMakeTheGoalASuccessNorKeepsRunning)
{
  // In the tick where the stopped task ends, its parent Fallback goes on to the next child:
  // a synchronous one completes (the root succeeds), an asynchronous one is halted at once.
  for (const std::string next : { R"(<ReadTarget value="7"/>)", R"(<Sleep msec="100000"/>)" })
  {
    ExecutorKit k(R"(<BehaviorTree ID="Main"><Fallback>)" + std::string(R"(<AdaptiveTask name="t" max_attempts="3">
      <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
      <Strategy name="a" type="test/Misbehaving" ticks="1000000"/>
      <Recovery><Recover/></Recovery></AdaptiveTask>)") +
                  next + R"(</Fallback></BehaviorTree>)");
    const auto r = k.executor->start("", {});
    for (int i = 0; i < 5; ++i)
      k.tick();
    ASSERT_TRUE(k.executor->cancel(r.goal, "stop"));
    const auto ended = k.runUntilEnded();
    ASSERT_EQ(ended.size(), 1u) << next;
    EXPECT_EQ(ended[0].state, GoalState::PREEMPTED) << next;
    EXPECT_FALSE(ended[0].success) << next;
    EXPECT_TRUE(k.kit.journal->has("recovered")) << next;
    EXPECT_FALSE(k.executor->activeGoal()) << next;
    EXPECT_TRUE(k.executor->treeState().empty()) << next;
  }
}

TEST(TaskExecutor, CancelWithoutARunningTaskHaltsAtOnce)
{
  ExecutorKit k(R"(<BehaviorTree ID="Main"><Sequence><Sleep msec="100000"/><ReadTarget value="1"/></Sequence>
                   </BehaviorTree>)");
  const auto r = k.executor->start("", {});
  ASSERT_TRUE(r.accepted);
  k.tick();
  ASSERT_EQ(k.executor->goalState(r.goal), GoalState::ACTIVE);
  ASSERT_TRUE(k.executor->cancel(r.goal, "not needed"));
  const auto ended = k.executor->takeEndedGoals();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].state, GoalState::PREEMPTED);
  EXPECT_EQ(ended[0].exit_reason, "cancelled: not needed");
  EXPECT_FALSE(k.executor->activeGoal());
}

TEST(TaskExecutor, ANewGoalPreemptsTheRunningOneWithRecovery)
{
  ExecutorKit k(std::string(kEndlessTask) +
                R"(<BehaviorTree ID="Other"><ReadTarget value="{target}"/></BehaviorTree>)");
  const auto first = k.executor->start("", {});
  for (int i = 0; i < 5; ++i)
    k.tick();
  ASSERT_TRUE(k.kit.journal->arm_moving);
  const auto second = k.executor->start("Other", { "target=5" });
  ASSERT_TRUE(second.accepted) << second.message;
  EXPECT_EQ(k.executor->goalState(first.goal), GoalState::STOPPING);
  EXPECT_EQ(k.executor->goalState(second.goal), GoalState::PENDING);
  EXPECT_EQ(k.executor->pendingGoal(), std::optional<uint64_t>(second.goal));
  // A third goal replaces the pending second, which never runs.
  const auto third = k.executor->start("Other", { "target=6" });
  ASSERT_TRUE(third.accepted);
  auto ended = k.executor->takeEndedGoals();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].goal, second.goal);
  EXPECT_EQ(ended[0].state, GoalState::PREEMPTED);
  EXPECT_EQ(ended[0].exit_reason, "replaced by a newer goal before it started");

  ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].goal, first.goal);
  EXPECT_EQ(ended[0].state, GoalState::PREEMPTED);
  EXPECT_THAT(ended[0].exit_reason, HasSubstr("preempted by a newer goal"));
  EXPECT_TRUE(k.kit.journal->has("recovered"));
  EXPECT_EQ(k.executor->activeGoal(), std::optional<uint64_t>(third.goal));
  ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].goal, third.goal);
  EXPECT_EQ(ended[0].state, GoalState::SUCCEEDED);
  EXPECT_EQ(k.read_values, (std::vector<int> { 6 }));
}

TEST(TaskExecutor, CancellingThePendingGoalEndsItWithoutRunning)
{
  ExecutorKit k(std::string(kEndlessTask) + R"(<BehaviorTree ID="Other"><ReadTarget value="1"/></BehaviorTree>)");
  const auto first = k.executor->start("", {});
  k.tick();
  const auto second = k.executor->start("Other", {});
  ASSERT_TRUE(k.executor->cancel(second.goal, "changed my mind"));
  auto ended = k.executor->takeEndedGoals();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].goal, second.goal);
  EXPECT_EQ(ended[0].exit_reason, "cancelled before it started: changed my mind");
  // The first goal still stops (it was preempted when the second arrived) and nothing follows.
  ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].goal, first.goal);
  EXPECT_FALSE(k.executor->activeGoal());
  EXPECT_TRUE(k.read_values.empty());
}

// A hardware fault (haltNow, aborted) ends the waiting goal as it ends the running one:
// aborted with the fault, not "cancelled" (before the fix it ended PREEMPTED).
TEST(TaskExecutor, AHardwareFaultAbortsThePendingGoalToo)
{
  ExecutorKit k(std::string(kEndlessTask) + R"(<BehaviorTree ID="Other"><ReadTarget value="1"/></BehaviorTree>)");
  const auto first = k.executor->start("", {});
  k.tick();
  const auto second = k.executor->start("Other", {});
  k.executor->haltNow("hardware fault: write() threw", true);
  const auto ended = k.executor->takeEndedGoals();
  ASSERT_EQ(ended.size(), 2u);
  for (const auto& g : ended)
  {
    EXPECT_EQ(g.state, GoalState::ABORTED) << g.goal << ": " << g.exit_reason;
    EXPECT_THAT(g.exit_reason, HasSubstr("hardware fault: write() threw")) << g.goal;
  }
  EXPECT_TRUE(ended[0].goal == second.goal || ended[1].goal == second.goal);
  EXPECT_TRUE(ended[0].goal == first.goal || ended[1].goal == first.goal);
}

TEST(TaskExecutor, AStrategyThatThrowsFailsClosedAndIsReported)
{
  ExecutorKit k(R"(<BehaviorTree ID="Main"><AdaptiveTask name="t" max_attempts="1">
      <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
      <Strategy name="a" type="test/Misbehaving" ticks="100" throw_in_attempt="1" throw_on_tick="2"/>
    </AdaptiveTask></BehaviorTree>)");
  ASSERT_TRUE(k.executor->start("", {}).accepted);
  const auto ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].state, GoalState::ABORTED);
  ASSERT_EQ(ended[0].plugin_errors.size(), 1u);
  EXPECT_THAT(ended[0].plugin_errors[0], HasSubstr("strategy 'a' (test/Misbehaving)"));
  EXPECT_THAT(ended[0].plugin_errors[0], HasSubstr("motion planner crashed"));
  EXPECT_THAT(ended[0].exit_reason, HasSubstr("plugin error: strategy 'a' (test/Misbehaving)"));
  EXPECT_FALSE(k.kit.journal->arm_moving);
  EXPECT_GE(k.kit.journal->arm_cancels, 1);
}

TEST(TaskExecutor, ANodeThatThrowsOutsideATaskHaltsTheTreeAndStopsTheArm)
{
  ExecutorKit k(R"(<BehaviorTree ID="Main"><Parallel success_count="2" failure_count="1">)" +
                std::string(R"(<AdaptiveTask name="t" max_attempts="3">
      <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
      <Strategy name="a" type="test/Misbehaving" ticks="1000000"/></AdaptiveTask>)") +
                R"(<Sequence><Sleep msec="50"/><Throw/></Sequence></Parallel></BehaviorTree>)");
  ASSERT_TRUE(k.executor->start("", {}).accepted);
  const auto ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].state, GoalState::ABORTED);
  EXPECT_THAT(ended[0].exit_reason, HasSubstr("tree 'Main': a tick threw in node 'Throw' (Throw) at "));
  EXPECT_THAT(ended[0].exit_reason, HasSubstr("the gripper driver vanished"));
  EXPECT_THAT(ended[0].exit_reason, HasSubstr("the tree was halted, the arm and the base were stopped"));
  EXPECT_FALSE(k.kit.journal->arm_moving);
  EXPECT_FALSE(k.kit.runtime->report("t")->running);
  // The executor takes the next goal.
  EXPECT_TRUE(k.executor->start("", {}).accepted);
}

TEST(TaskExecutor, ANodeThatThrowsIsNamedInTheResultAndInAPluginErrorEvent)
{
  ExecutorKit k(R"(<BehaviorTree ID="Main"><Sequence name="grasp"><AlwaysSuccess/><Throw name="close_gripper"/>
                   </Sequence></BehaviorTree>)");
  ASSERT_TRUE(k.executor->start("", {}).accepted);
  const auto ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  const std::string node = "node 'close_gripper' (Throw) at Main/close_gripper";
  EXPECT_EQ(ended[0].state, GoalState::ABORTED);
  EXPECT_THAT(ended[0].exit_reason,
              HasSubstr("tree 'Main': a tick threw in " + node + ": the gripper driver vanished; the tree was halted"));
  // Stated once: the exit reason does not repeat it as a plugin error.
  EXPECT_THAT(ended[0].exit_reason, Not(HasSubstr("plugin error")));
  ASSERT_EQ(ended[0].plugin_errors.size(), 1u);
  EXPECT_EQ(ended[0].plugin_errors[0], node + ": the gripper driver vanished");
  std::vector<const RuntimeEvent*> errors;
  for (const RuntimeEvent& e : k.events)
    if (e.type == RuntimeEvent::Type::PLUGIN_ERROR)
      errors.push_back(&e);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0]->plugin, node);
  EXPECT_EQ(errors[0]->reason, "the gripper driver vanished");
  EXPECT_EQ(errors[0]->task, "");
  // An event of no task adds no task to the feedback.
  EXPECT_TRUE(ended[0].progress.empty());
}

namespace
{
/// A base whose every walk the hardware aborts, with its words (what RosBaseMotion reports from
/// the base action's goal status and text).
class AbortingBase : public BaseMotion
{
public:
  std::string start(double, double, double) override
  {
    status_.state = MotionStatus::State::FAILED;
    status_.message = "the base action /base/navigate ended ABORTED: the left hind leg is faulted";
    return "";
  }
  MotionStatus status() const override { return status_; }
  void cancel() override {}

private:
  MotionStatus status_;
};

void addRobotActionsWithAnAbortingBase(Kit& kit)
{
  kit.resources->add<BaseMotion>(std::make_shared<AbortingBase>());
  std::shared_ptr<NodeLibrary> library = createShippedNodeLibrary("adaptive_bt/RobotActionsLibrary");
  library->registerNodes(*kit.factory, "adaptive_bt/RobotActionsLibrary", *kit.resources);
  kit.factory->addKeepAlive(library);
}
}  // namespace

TEST(TaskExecutor, ARobotActionTheHardwareAbortsInsideATaskEndsTheGoalWithTheHardwaresWords)
{
  // The setup of the task's only attempt walks the base; the hardware aborts the walk, so the
  // attempt, the task and the goal fail in that tick.
  ExecutorKit k(R"(<BehaviorTree ID="Main"><AdaptiveTask name="t" max_attempts="1">
      <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
      <Strategy name="a" type="test/Misbehaving" ticks="100"/>
      <Setup><adaptive_bt.WalkBaseTo name="walk_to_valve" x_m="1" y_m="0"/></Setup>
    </AdaptiveTask></BehaviorTree>)",
                true, addRobotActionsWithAnAbortingBase);
  ASSERT_TRUE(k.executor->start("", {}).accepted);
  const auto ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].state, GoalState::ABORTED);
  const std::string words = "the base action /base/navigate ended ABORTED: the left hind leg is faulted";
  EXPECT_THAT(ended[0].exit_reason, HasSubstr("node 'walk_to_valve' (adaptive_bt.WalkBaseTo) at "));
  EXPECT_THAT(ended[0].exit_reason, HasSubstr("failed: the base's walk failed: " + words));
  const RuntimeEvent* failed = nullptr;
  for (const RuntimeEvent& e : k.events)
    if (std::string(toStr(e.type)) == "node_failed")
      failed = &e;
  ASSERT_NE(failed, nullptr) << "no node_failed event";
  EXPECT_THAT(failed->plugin, HasSubstr("node 'walk_to_valve' (adaptive_bt.WalkBaseTo)"));
  EXPECT_THAT(failed->reason, HasSubstr(words));
  EXPECT_THAT(failed->toJson(), HasSubstr("the left hind leg is faulted"));
}

TEST(TaskExecutor, TheTrialIndexAdvancesOnlyForGoalsInWhichATaskRan)
{
  ExecutorKit k(std::string(kEndlessTask) + R"(<BehaviorTree ID="Plain"><ReadTarget value="1"/></BehaviorTree>)");
  const auto trialIndex = [&] { return k.kit.runtime->options().trial_index; };
  ASSERT_EQ(trialIndex(), 0);
  // Rejected at start, and a goal whose tree has no adaptive task: no trial.
  EXPECT_FALSE(k.executor->start("Mian", {}).accepted);
  EXPECT_FALSE(k.executor->start("", { "known_state:nope=1" }).accepted);
  ASSERT_TRUE(k.executor->start("Plain", {}).accepted);
  auto ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  ASSERT_EQ(ended[0].state, GoalState::SUCCEEDED);
  EXPECT_EQ(trialIndex(), 0) << "a goal without an adaptive task advanced the trial index";

  // A goal whose task ran (then preempted) recorded trial 0; the goals replaced or cancelled
  // while pending never ran.
  const auto first = k.executor->start("", {});
  for (int i = 0; i < 5; ++i)
    k.tick();
  ASSERT_TRUE(k.kit.journal->arm_moving);
  const auto replaced = k.executor->start("Plain", {});
  const auto cancelled = k.executor->start("Plain", {});
  ASSERT_TRUE(replaced.accepted && cancelled.accepted);
  ASSERT_TRUE(k.executor->cancel(cancelled.goal, "changed my mind"));
  ended = k.executor->takeEndedGoals();
  ASSERT_EQ(ended.size(), 2u);
  EXPECT_EQ(trialIndex(), 0) << "goals that never started advanced the trial index";
  ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].goal, first.goal);
  ASSERT_EQ(ended[0].tasks.size(), 1u);
  EXPECT_EQ(trialIndex(), 1);

  // The next goal with a task is trial 1, and its end makes the next one 2.
  const auto second = k.executor->start("", {});
  for (int i = 0; i < 5; ++i)
    k.tick();
  ASSERT_TRUE(k.executor->cancel(second.goal, "done"));
  ended = k.runUntilEnded();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(trialIndex(), 2);
}

TEST(JoinedNames, ListsTheNamesOrSaysNone)
{
  EXPECT_EQ(joinedNames({ "Main", "Other" }), "Main, Other");
  EXPECT_EQ(joinedNames({}), "(none)");
}
