// Decorators: statuses, halts, retries within a tick, yields and timers (on a simulated clock).
#include <gtest/gtest.h>

#include "trace_helpers.h"

using namespace abt_test;

namespace
{
std::vector<std::string> trace(const std::string& body, const std::string& steps)
{
  TraceRunner r;
  r.load(wrapMain(body));
  return r.run(steps);
}
std::vector<std::string> timedTrace(const std::string& body, const std::string& steps)
{
  ManualTraceRunner r;
  r.load(wrapMain(body));
  return r.run(steps);
}
}  // namespace

TEST(Inverter, SwapsSuccessAndFailurePassesRunning)
{
  EXPECT_EQ(trace(R"(<Inverter><TestAction name="A" script="S,F,R"/></Inverter>)", "t,t,t"),
            lines({ "tick 1 -> FAILURE | A:S", "tick 2 -> SUCCESS | A:F", "tick 3 -> RUNNING | A:R" }));
}

TEST(ForceSuccessFailure, OverrideCompletedChildOnly)
{
  EXPECT_EQ(trace(R"(<ForceSuccess><TestAction name="A" script="F,R"/></ForceSuccess>)", "t,t"),
            lines({ "tick 1 -> SUCCESS | A:F", "tick 2 -> RUNNING | A:R" }));
  EXPECT_EQ(trace(R"(<ForceFailure><TestAction name="A" script="S"/></ForceFailure>)", "t"),
            lines({ "tick 1 -> FAILURE | A:S" }));
}

TEST(RetryUntilSuccessful, YieldsAfterSynchronousFailureWithTickExactlyOnce)
{
  const std::string body =
      R"(<RetryUntilSuccessful num_attempts="3"><TestAction name="A" script="F,F,S"/></RetryUntilSuccessful>)";
  EXPECT_EQ(trace(body, "t,t,t"),
            lines({ "tick 1 -> RUNNING | A:F", "tick 2 -> RUNNING | A:F", "tick 3 -> SUCCESS | A:S" }));
  EXPECT_EQ(trace(body, "T"), lines({ "tick 1 -> SUCCESS | A:F A:F A:S" }));
}

TEST(RetryUntilSuccessful, ExhaustedAttemptsFail)
{
  EXPECT_EQ(trace(R"(<RetryUntilSuccessful num_attempts="2"><TestAction name="A" script="F"/></RetryUntilSuccessful>)",
                  "T,T"),
            lines({ "tick 1 -> FAILURE | A:F A:F", "tick 2 -> FAILURE | A:F A:F" }));
}

TEST(RetryUntilSuccessful, HaltResetsTheAttemptCounter)
{
  EXPECT_EQ(
      trace(R"(<RetryUntilSuccessful num_attempts="2"><TestAction name="A" script="F,R,F,F"/></RetryUntilSuccessful>)",
            "t,t,halt,T"),
      lines({ "tick 1 -> RUNNING | A:F", "tick 2 -> RUNNING | A:R", "haltTree() | halt(A)",
              "tick 3 -> FAILURE | A:F A:F" }));
}

TEST(Repeat, FailureStopsAndResets)
{
  EXPECT_EQ(trace(R"(<Repeat num_cycles="3"><TestAction name="A" script="S,F,S"/></Repeat>)", "T,T"),
            lines({ "tick 1 -> FAILURE | A:S A:F", "tick 2 -> SUCCESS | A:S A:S A:S" }));
}

TEST(Repeat, AsyncChildIsNotRepeatedWithinTheTick)
{
  EXPECT_EQ(trace(R"(<Repeat num_cycles="2"><TestAction name="A" script="R,S,R,S"/></Repeat>)", "T,T,T,T"),
            lines({ "tick 1 -> RUNNING | A:R", "tick 2 -> RUNNING | A:S A:R", "tick 3 -> SUCCESS | A:S",
                    "tick 4 -> SUCCESS | A:S A:S" }));
}

TEST(KeepRunningUntilFailure, RunningUntilChildFails)
{
  EXPECT_EQ(
      trace(R"(<KeepRunningUntilFailure><TestAction name="A" script="S,S,F"/></KeepRunningUntilFailure>)", "t,t,t"),
      lines({ "tick 1 -> RUNNING | A:S", "tick 2 -> RUNNING | A:S", "tick 3 -> FAILURE | A:F" }));
}

TEST(RunOnce, SkipsAfterFirstCompletion)
{
  EXPECT_EQ(
      trace(
          R"(<Sequence><RunOnce><TestAction name="A" script="R,S"/></RunOnce><TestAction name="B" script="S"/></Sequence>)",
          "t,t,t"),
      lines({ "tick 1 -> RUNNING | A:R", "tick 2 -> SUCCESS | A:S B:S", "tick 3 -> SUCCESS | B:S" }));
  EXPECT_EQ(trace(R"(<RunOnce then_skip="false"><TestAction name="A" script="F,S"/></RunOnce>)", "t,t"),
            lines({ "tick 1 -> FAILURE | A:F", "tick 2 -> FAILURE | -" }));
}

TEST(Timeout, HaltsChildAtTheDeadlineThenFails)
{
  EXPECT_EQ(
      timedTrace(R"(<Timeout msec="100"><TestAction name="A" script="R"/></Timeout>)", "t,sleep:50,t,sleep:60,t,t"),
      lines({ "tick 1 -> RUNNING | A:R", "sleep 50 ms | events during sleep: -", "tick 2 -> RUNNING | A:R",
              "sleep 60 ms | events during sleep: halt(A)", "tick 3 -> FAILURE | -", "tick 4 -> RUNNING | A:R" }));
}

TEST(Timeout, ChildCompletingInTimeCancelsTheTimer)
{
  EXPECT_EQ(
      timedTrace(R"(<Timeout msec="100"><TestAction name="A" script="R,S,S"/></Timeout>)", "t,sleep:50,t,sleep:100,t"),
      lines({ "tick 1 -> RUNNING | A:R", "sleep 50 ms | events during sleep: -", "tick 2 -> SUCCESS | A:S",
              "sleep 100 ms | events during sleep: -", "tick 3 -> SUCCESS | A:S" }));
}

TEST(Timeout, FiresBeforeTheTickWhenTheDeadlinePassedBetweenTicks)
{
  ManualTraceRunner r;
  r.load(wrapMain(R"(<Timeout msec="100"><TestAction name="A" script="R"/></Timeout>)"));
  r.run("t");
  r.manual->advance(std::chrono::milliseconds(150));  // no sleep step: the tick fires the timer
  EXPECT_EQ(r.run("t"), lines({ "tick 2 -> FAILURE | halt(A)" }));
}

TEST(Delay, TicksChildAfterTheDelay)
{
  EXPECT_EQ(
      timedTrace(R"(<Delay delay_msec="100"><TestAction name="A" script="S"/></Delay>)", "t,sleep:50,t,sleep:60,t"),
      lines({ "tick 1 -> RUNNING | -", "sleep 50 ms | events during sleep: -", "tick 2 -> RUNNING | -",
              "sleep 60 ms | events during sleep: -", "tick 3 -> SUCCESS | A:S" }));
}

TEST(Delay, HaltCancelsTheDelay)
{
  EXPECT_EQ(timedTrace(R"(<Delay delay_msec="100"><TestAction name="A" script="S"/></Delay>)", "t,halt,sleep:150,t"),
            lines({ "tick 1 -> RUNNING | -", "haltTree() | -", "sleep 150 ms | events during sleep: -",
                    "tick 2 -> RUNNING | -" }));
}

TEST(Precondition, NotReEvaluatedWhileChildRuns)
{
  EXPECT_EQ(trace(R"(<Precondition if="go"><TestAction name="A" script="R,R,S"/></Precondition>)",
                  "set:go=true,t,set:go=false,t,t,t"),
            lines({ "set go := true", "tick 1 -> RUNNING | A:R", "set go := false", "tick 2 -> RUNNING | A:R",
                    "tick 3 -> SUCCESS | A:S", "tick 4 -> FAILURE | -" }));
}

TEST(Precondition, ElseStatusIsConfigurable)
{
  EXPECT_EQ(trace(R"(<Precondition if="1 == 2" else="SKIPPED"><TestAction name="A" script="S"/></Precondition>)", "t"),
            lines({ "tick 1 -> SKIPPED | -" }));
}

TEST(SubTreeNode, PassesChildStatusAndPropagatesHalt)
{
  TraceRunner r;
  r.load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main"><Sequence><SubTree ID="Sub"/><TestAction name="B" script="S"/></Sequence></BehaviorTree>
      <BehaviorTree ID="Sub"><TestAction name="A" script="R,S"/></BehaviorTree></root>)");
  EXPECT_EQ(r.run("t,halt,t,t"), lines({ "tick 1 -> RUNNING | A:R", "haltTree() | halt(A)",
                                         "tick 2 -> SUCCESS | A:S B:S", "tick 3 -> SUCCESS | A:S B:S" }));
}

//------------------------------------------------------------------------------ wake-up budget
namespace
{
struct LoggedRunner : TraceRunner
{
  void load(const std::string& xml)
  {
    TraceRunner::load(xml);
    tree.setLogSink([this](LogLevel level, const std::string& message)
                    { log.push_back(std::string(toStr(level)) + ": " + message); });
  }
  std::vector<std::string> log;
};

std::string repeated(const std::string& item, size_t n)
{
  std::string out;
  for (size_t i = 0; i < n; ++i)
    out += (i ? " " : "") + item;
  return out;
}
}  // namespace

TEST(WakeUpBudget, RepeatForeverOverASynchronousChildReturnsRunningAndNamesTheNode)
{
  LoggedRunner r;
  r.load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
<BehaviorTree ID="Main"><Sequence><SubTree ID="Inner"/></Sequence></BehaviorTree>
<BehaviorTree ID="Inner">
  <Repeat name="forever" num_cycles="-1"><TestAction name="A" script="S"/></Repeat>
</BehaviorTree></root>)");
  ASSERT_EQ(r.tree.wakeUpBudget(), Tree::kDefaultWakeUpBudget);
  // The first tick and kDefaultWakeUpBudget immediate re-ticks, each one success of A.
  const std::string events = repeated("A:S", Tree::kDefaultWakeUpBudget + 1);
  EXPECT_EQ(r.run("T"), lines({ ("tick 1 -> RUNNING | " + events).c_str() }));
  EXPECT_TRUE(r.tree.wakeUpPending());
  ASSERT_EQ(r.log.size(), 1u);
  EXPECT_EQ(r.log[0],
            "WARNING: tickOnce(): the wake-up budget of 1000 immediate re-ticks is spent and node "
            "'Main/Inner/forever' (Repeat, declared at <text>:4) still asks to be ticked again; returning RUNNING, "
            "the next tickOnce() continues. A loop whose child completes at once never yields (e.g. Repeat "
            "num_cycles=\"-1\" over a synchronous action); if the tree is meant to loop this long in one tick, raise "
            "Tree::setWakeUpBudget()");
  // The next tickOnce() goes on repeating, and is bounded the same way.
  EXPECT_EQ(r.run("T"), lines({ ("tick 2 -> RUNNING | " + events).c_str() }));
  EXPECT_EQ(r.log.size(), 2u);
}

TEST(WakeUpBudget, RetryForeverOverASynchronousChildContinuesInTheNextTickOnce)
{
  LoggedRunner r;
  r.load(wrapMain(R"(<RetryUntilSuccessful name="retry" num_attempts="-1">
    <TestAction name="A" script="F,F,F,F,F,F,S"/></RetryUntilSuccessful>)"));
  r.tree.setWakeUpBudget(4);
  EXPECT_EQ(r.run("T,T,T"), lines({ "tick 1 -> RUNNING | A:F A:F A:F A:F A:F", "tick 2 -> SUCCESS | A:F A:S",
                                    "tick 3 -> SUCCESS | A:S" }));
  ASSERT_EQ(r.log.size(), 1u);
  EXPECT_NE(r.log[0].find("the wake-up budget of 4 immediate re-ticks is spent and node 'Main/retry' "
                          "(RetryUntilSuccessful, declared at <text>:1)"),
            std::string::npos)
      << r.log[0];
}

TEST(WakeUpBudget, RetryForeverWithTheDefaultBudgetReturnsRunning)
{
  LoggedRunner r;
  r.load(
      wrapMain(R"(<RetryUntilSuccessful num_attempts="-1"><TestAction name="A" script="F"/></RetryUntilSuccessful>)"));
  EXPECT_EQ(r.run("T"), lines({ ("tick 1 -> RUNNING | " + repeated("A:F", Tree::kDefaultWakeUpBudget + 1)).c_str() }));
  ASSERT_EQ(r.log.size(), 1u);
  EXPECT_NE(r.log[0].find("node 'Main/RetryUntilSuccessful' (RetryUntilSuccessful"), std::string::npos) << r.log[0];
}

TEST(WakeUpBudget, ALoopThatFitsTheBudgetIsNotCut)
{
  LoggedRunner r;
  r.load(wrapMain(R"(<Repeat num_cycles="4"><TestAction name="A" script="S"/></Repeat>)"));
  r.tree.setWakeUpBudget(3);
  EXPECT_EQ(r.run("T"), lines({ "tick 1 -> SUCCESS | A:S A:S A:S A:S" }));
  EXPECT_TRUE(r.log.empty()) << r.log.front();
}

TEST(WakeUpBudget, CountsEveryReTickOfOneTickOnce)
{
  LoggedRunner r;
  r.load(wrapMain(R"(<Sequence>
    <Repeat num_cycles="4"><TestAction name="A" script="S"/></Repeat>
    <SequenceWithMemory><TestAction name="B" script="S"/><TestAction name="C" script="S"/>
      <TestAction name="D" script="S"/><TestAction name="E" script="S"/></SequenceWithMemory>
  </Sequence>)"));
  r.tree.setWakeUpBudget(3);
  // Three yields of Repeat, then three of SequenceWithMemory: each loop fits on its own, but
  // the budget is per tickOnce(), so the second loop is cut after its first child.
  EXPECT_EQ(r.run("T,T"), lines({ "tick 1 -> RUNNING | A:S A:S A:S A:S B:S", "tick 2 -> SUCCESS | C:S D:S E:S" }));
  ASSERT_EQ(r.log.size(), 1u);
  EXPECT_NE(r.log[0].find("node 'Main/SequenceWithMemory' (SequenceWithMemory, declared at <text>:3)"),
            std::string::npos)
      << r.log[0];
}

TEST(WakeUpBudget, AppliesToEachPassOfTickWhileRunning)
{
  LoggedRunner r;
  r.load(wrapMain(
      R"(<RetryUntilSuccessful num_attempts="-1"><TestAction name="A" script="F,F,F,F,F,S"/></RetryUntilSuccessful>)"));
  r.tree.setWakeUpBudget(2);
  EXPECT_EQ(r.tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_EQ(r.recorder.take(), "A:F A:F A:F A:F A:F A:S");
  EXPECT_EQ(r.log.size(), 1u);
}

TEST(WakeUpBudget, ZeroBudgetTicksOnceAndLeavesTheWakeUpPending)
{
  LoggedRunner r;
  r.load(wrapMain(R"(<Repeat num_cycles="2"><TestAction name="A" script="S"/></Repeat>)"));
  r.tree.setWakeUpBudget(0);
  EXPECT_EQ(r.run("T"), lines({ "tick 1 -> RUNNING | A:S" }));
  EXPECT_TRUE(r.tree.wakeUpPending());
  EXPECT_EQ(r.log.size(), 1u);
}

TEST(WakeUpBudget, DefaultSinkWritesTheWarningToStderr)
{
  TraceRunner r;
  r.load(wrapMain(R"(<Repeat name="forever" num_cycles="-1"><TestAction name="A" script="S"/></Repeat>)"));
  r.tree.setWakeUpBudget(1);
  testing::internal::CaptureStderr();
  EXPECT_EQ(r.tree.tickOnce(), NodeStatus::RUNNING);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.rfind("[adaptive_bt] WARNING: tickOnce(): the wake-up budget of 1 immediate re-ticks is spent and "
                      "node 'Main/forever' (Repeat",
                      0),
            0u)
      << err;
  EXPECT_EQ(err.back(), '\n');
}

namespace
{
/// Breaks the tick contract the way a faulty plugin could: its executeTick() returns IDLE.
class IdleReturningAction : public SyncActionNode
{
public:
  using SyncActionNode::SyncActionNode;
  NodeStatus executeTick() override { return NodeStatus::IDLE; }

protected:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};
}  // namespace

TEST(RootTick, ARootReturningIdleIsAnErrorNotAnEndlessLoop)
{
  // tickRoot() ticks the root again while the status is IDLE (BT.CPP does the same), so a root
  // that returns IDLE would hold every tick function forever.
  TraceRunner r;
  r.factory.registerNodeType<IdleReturningAction>("IdleReturning");
  r.load(wrapMain(R"(<IdleReturning name="broken"/>)"));
  for (const std::string steps : { "t", "T" })
  {
    try
    {
      r.run(steps);
      ADD_FAILURE() << "no error for " << steps;
    }
    catch (const LogicError& ex)
    {
      EXPECT_STREQ(ex.what(),
                   "the root node 'Main/broken' (IdleReturning) returned IDLE; a tick returns RUNNING, SUCCESS, "
                   "FAILURE or SKIPPED");
    }
  }
}
