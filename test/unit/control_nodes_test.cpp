// Control nodes: statuses, halts, resets and tick counts in both root tick modes.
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
}  // namespace

TEST(Sequence, ResumesRunningChildWithoutRetickingEarlierOnes)
{
  EXPECT_EQ(trace(R"(<Sequence><TestAction name="A" script="S"/><TestAction name="B" script="R,S"/>
                     <TestAction name="C" script="S"/></Sequence>)",
                  "t,t,t"),
            lines({ "tick 1 -> RUNNING | A:S B:R", "tick 2 -> SUCCESS | B:S C:S", "tick 3 -> SUCCESS | A:S B:S C:S" }));
}

TEST(Sequence, FailureRestartsFromFirstChild)
{
  EXPECT_EQ(
      trace(R"(<Sequence><TestAction name="A" script="S"/><TestAction name="B" script="F,S"/></Sequence>)", "t,t"),
      lines({ "tick 1 -> FAILURE | A:S B:F", "tick 2 -> SUCCESS | A:S B:S" }));
}

TEST(Sequence, HaltTreeHaltsRunningChildAndRestarts)
{
  EXPECT_EQ(
      trace(R"(<Sequence><TestAction name="A" script="S"/><TestAction name="B" script="R"/></Sequence>)", "t,halt,t"),
      lines({ "tick 1 -> RUNNING | A:S B:R", "haltTree() | halt(B)", "tick 2 -> RUNNING | A:S B:R" }));
}

TEST(Sequence, DoesNotYieldAfterSynchronousChildInEitherMode)
{
  const std::string body = R"(<Sequence><TestAction name="A" script="S"/><TestAction name="B" script="S"/></Sequence>)";
  EXPECT_EQ(trace(body, "t"), lines({ "tick 1 -> SUCCESS | A:S B:S" }));
  EXPECT_EQ(trace(body, "T"), lines({ "tick 1 -> SUCCESS | A:S B:S" }));
}

TEST(Sequence, AllChildrenSkippedIsSkipped)
{
  EXPECT_EQ(trace(R"(<Sequence><TestAction name="A" script="S" _skipIf="true"/></Sequence>)", "t"),
            lines({ "tick 1 -> SKIPPED | -" }));
  EXPECT_EQ(
      trace(R"(<Sequence><TestAction name="A" script="S" _skipIf="true"/><TestAction name="B" script="S"/></Sequence>)",
            "t"),
      lines({ "tick 1 -> SUCCESS | B:S" }));
}

TEST(AsyncSequence, YieldsAfterSynchronousChild)
{
  const std::string body =
      R"(<AsyncSequence><TestAction name="A" script="S"/><TestAction name="B" script="S"/></AsyncSequence>)";
  EXPECT_EQ(trace(body, "t,t"), lines({ "tick 1 -> RUNNING | A:S", "tick 2 -> SUCCESS | B:S" }));
  EXPECT_EQ(trace(body, "T"), lines({ "tick 1 -> SUCCESS | A:S B:S" }));
}

TEST(SequenceWithMemory, FailureResumesAtTheFailedChild)
{
  const std::string body =
      R"(<SequenceWithMemory><TestAction name="A" script="S"/><TestAction name="B" script="F,S"/></SequenceWithMemory>)";
  EXPECT_EQ(trace(body, "t,t,t"),
            lines({ "tick 1 -> RUNNING | A:S", "tick 2 -> FAILURE | B:F", "tick 3 -> SUCCESS | B:S" }));
  EXPECT_EQ(trace(body, "T,T"), lines({ "tick 1 -> FAILURE | A:S B:F", "tick 2 -> SUCCESS | B:S" }));
}

TEST(ReactiveSequence, RunningChildHaltsTheOthers)
{
  EXPECT_EQ(
      trace(R"(<ReactiveSequence><TestCondition name="C" script="S"/><TestAction name="A" script="R,S"/>
                     <TestAction name="B" script="R"/></ReactiveSequence>)",
            "t,t,t"),
      lines({ "tick 1 -> RUNNING | C:S A:R", "tick 2 -> RUNNING | C:S A:S B:R", "tick 3 -> RUNNING | C:S A:S B:R" }));
}

TEST(ReactiveSequence, EarlierChildRunningAgainHaltsLaterRunningChild)
{
  EXPECT_EQ(
      trace(
          R"(<ReactiveSequence><TestAction name="A" script="S,R"/><TestAction name="B" script="R"/></ReactiveSequence>)",
          "t,t"),
      lines({ "tick 1 -> RUNNING | A:S B:R", "tick 2 -> RUNNING | A:R halt(B)" }));
}

TEST(Fallback, TicksUntilASuccess)
{
  EXPECT_EQ(
      trace(R"(<Fallback><TestAction name="A" script="F"/><TestAction name="B" script="R,S"/></Fallback>)", "t,t"),
      lines({ "tick 1 -> RUNNING | A:F B:R", "tick 2 -> SUCCESS | B:S" }));
  EXPECT_EQ(trace(R"(<Fallback><TestAction name="A" script="F"/><TestAction name="B" script="F"/></Fallback>)", "t"),
            lines({ "tick 1 -> FAILURE | A:F B:F" }));
}

TEST(AsyncFallback, YieldsAfterSynchronousFailure)
{
  const std::string body =
      R"(<AsyncFallback><TestAction name="A" script="F"/><TestAction name="B" script="S"/></AsyncFallback>)";
  EXPECT_EQ(trace(body, "t,t"), lines({ "tick 1 -> RUNNING | A:F", "tick 2 -> SUCCESS | B:S" }));
  EXPECT_EQ(trace(body, "T"), lines({ "tick 1 -> SUCCESS | A:F B:S" }));
}

TEST(ReactiveFallback, ConditionSuccessPreemptsRunningAction)
{
  EXPECT_EQ(
      trace(
          R"(<ReactiveFallback><TestCondition name="C" script="F,F,S"/><TestAction name="A" script="R"/></ReactiveFallback>)",
          "t,t,t"),
      lines({ "tick 1 -> RUNNING | C:F A:R", "tick 2 -> RUNNING | C:F A:R", "tick 3 -> SUCCESS | C:S halt(A)" }));
}

TEST(Parallel, DefaultNeedsAllSuccessesAndDoesNotRetickCompletedChildren)
{
  EXPECT_EQ(
      trace(R"(<Parallel><TestAction name="A" script="R,S"/><TestAction name="B" script="S"/></Parallel>)", "t,t"),
      lines({ "tick 1 -> RUNNING | A:R B:S", "tick 2 -> SUCCESS | A:S" }));
}

TEST(Parallel, FailureThresholdHaltsRunningChildren)
{
  EXPECT_EQ(trace(R"(<Parallel><TestAction name="A" script="R"/><TestAction name="B" script="F"/></Parallel>)", "t"),
            lines({ "tick 1 -> FAILURE | A:R B:F halt(A)" }));
}

TEST(Parallel, FailsAsSoonAsSuccessIsOutOfReach)
{
  EXPECT_EQ(trace(R"(<Parallel success_count="2" failure_count="3"><TestAction name="A" script="F"/>
                     <TestAction name="B" script="F"/><TestAction name="C" script="R"/></Parallel>)",
                  "t"),
            lines({ "tick 1 -> FAILURE | A:F B:F" }));
}

TEST(ParallelAll, RunsEveryChildToCompletion)
{
  const std::string body =
      R"(<ParallelAll max_failures="MF"><TestAction name="A" script="R,S"/><TestAction name="B" script="F"/></ParallelAll>)";
  auto with = [&](const char* mf)
  {
    std::string b = body;
    b.replace(b.find("MF"), 2, mf);
    return trace(b, "t,t");
  };
  EXPECT_EQ(with("1"), lines({ "tick 1 -> RUNNING | A:R B:F", "tick 2 -> FAILURE | A:S" }));
  EXPECT_EQ(with("2"), lines({ "tick 1 -> RUNNING | A:R B:F", "tick 2 -> SUCCESS | A:S" }));
}

TEST(IfThenElse, ConditionEvaluatedOnceThenBranchRunsToCompletion)
{
  EXPECT_EQ(trace(R"(<IfThenElse><TestCondition name="C" script="S,F"/><TestAction name="A" script="R,S"/>
                     <TestAction name="B" script="S"/></IfThenElse>)",
                  "t,t,t"),
            lines({ "tick 1 -> RUNNING | C:S A:R", "tick 2 -> SUCCESS | A:S", "tick 3 -> SUCCESS | C:F B:S" }));
  EXPECT_EQ(
      trace(R"(<IfThenElse><TestCondition name="C" script="F"/><TestAction name="A" script="S"/></IfThenElse>)", "t"),
      lines({ "tick 1 -> FAILURE | C:F" }));
}

TEST(WhileDoElse, ConditionChangeHaltsTheRunningBranch)
{
  EXPECT_EQ(
      trace(R"(<WhileDoElse><TestCondition name="C" script="S,S,F"/><TestAction name="A" script="R"/>
                     <TestAction name="B" script="R"/></WhileDoElse>)",
            "t,t,t"),
      lines({ "tick 1 -> RUNNING | C:S A:R", "tick 2 -> RUNNING | C:S A:R", "tick 3 -> RUNNING | C:F halt(A) B:R" }));
}

TEST(Switch, SelectsMatchingCaseAndHaltsThePreviousOne)
{
  TraceRunner r;
  r.load(wrapMain(R"(<Switch2 variable="{v}" case_1="a" case_2="b">
      <TestAction name="A" script="R"/><TestAction name="B" script="R"/><TestAction name="D" script="S"/></Switch2>)"));
  r.tree.rootBlackboard()->set("v", std::string("a"));
  EXPECT_EQ(r.run("t"), lines({ "tick 1 -> RUNNING | A:R" }));
  r.tree.rootBlackboard()->set("v", std::string("b"));
  EXPECT_EQ(r.run("t"), lines({ "tick 2 -> RUNNING | halt(A) B:R" }));
  r.tree.rootBlackboard()->set("v", std::string("zzz"));
  EXPECT_EQ(r.run("t"), lines({ "tick 3 -> SUCCESS | halt(B) D:S" }));
}

TEST(Switch, ComparesNumbersAndEnums)
{
  TraceRunner r;
  r.factory.registerScriptingEnum("BLUE", 2);
  r.load(wrapMain(R"(<Sequence><Script code="v:=2"/><Switch3 variable="{v}" case_1="1" case_2="BLUE" case_3="3">
      <TestAction name="A" script="S"/><TestAction name="B" script="S"/><TestAction name="C" script="S"/>
      <TestAction name="D" script="S"/></Switch3></Sequence>)"));
  EXPECT_EQ(r.run("t"), lines({ "tick 1 -> SUCCESS | B:S" }));
}

TEST(RootTick, CompletedRootIsResetSoTheNextTickRestarts)
{
  TraceRunner r;
  r.load(wrapMain(R"(<Sequence><TestAction name="A" script="S"/></Sequence>)"));
  r.run("t");
  EXPECT_EQ(r.tree.rootNode()->status(), NodeStatus::IDLE);
}

TEST(RootTick, WakeUpFromExactlyOnceTickIsConsumedByALaterTickOnce)
{
  // BT.CPP keeps the wake-up flag until a tickOnce() reads it: a yield during a tickExactlyOnce
  // makes the next tickOnce tick twice when the tree is still RUNNING.
  TraceRunner r;
  r.load(wrapMain(R"(<SequenceWithMemory><TestAction name="A" script="S"/><TestAction name="B" script="R"/>
                       <TestAction name="C" script="S"/></SequenceWithMemory>)"));
  EXPECT_EQ(r.run("t,T"), lines({ "tick 1 -> RUNNING | A:S", "tick 2 -> RUNNING | B:R B:R" }));
}
