// The traces recorded from BehaviorTree.CPP 4.10 in shared/design/BT_SEMANTICS_EXAMPLES.md,
// reproduced exactly.
#include <gtest/gtest.h>

#include "trace_helpers.h"

using namespace abt_test;

TEST(SemanticsExamples, E1_SequenceWithMemoryInsideReactiveFallback)
{
  TraceRunner r;
  r.load(wrapMain(R"(
    <ReactiveFallback>
      <TestCondition name="Done" script="F,F,F,S"/>
      <SequenceWithMemory>
        <TestAction name="A" script="S"/>
        <TestAction name="B" script="R,S"/>
        <TestAction name="C" script="R"/>
      </SequenceWithMemory>
    </ReactiveFallback>)"));
  EXPECT_EQ(r.run("t,t,t,t,t"), lines({ "tick 1 -> RUNNING | Done:F A:S", "tick 2 -> RUNNING | Done:F B:R",
                                        "tick 3 -> RUNNING | Done:F B:S C:R", "tick 4 -> SUCCESS | Done:S halt(C)",
                                        "tick 5 -> SUCCESS | Done:S" }));
}

TEST(SemanticsExamples, E2_RetryUntilSuccessfulWithAsyncChild)
{
  TraceRunner r;
  r.load(wrapMain(
      R"(<RetryUntilSuccessful num_attempts="3"><TestAction name="A" script="R,F,R,S"/></RetryUntilSuccessful>)"));
  EXPECT_EQ(r.run("t,t,t,t,t"),
            lines({ "tick 1 -> RUNNING | A:R", "tick 2 -> RUNNING | A:F A:R", "tick 3 -> SUCCESS | A:S",
                    "tick 4 -> SUCCESS | A:S", "tick 5 -> SUCCESS | A:S" }));
}

TEST(SemanticsExamples, E3_RepeatYieldsWithTickExactlyOnce)
{
  TraceRunner r;
  r.load(wrapMain(R"(<Repeat num_cycles="2"><TestAction name="A" script="S"/></Repeat>)"));
  EXPECT_EQ(r.run("t,t,t"), lines({ "tick 1 -> RUNNING | A:S", "tick 2 -> SUCCESS | A:S", "tick 3 -> RUNNING | A:S" }));
}

TEST(SemanticsExamples, E3b_RepeatWithTickOnceTicksAgainAtOnce)
{
  TraceRunner r;
  r.load(wrapMain(R"(<Repeat num_cycles="2"><TestAction name="A" script="S"/></Repeat>)"));
  EXPECT_EQ(r.run("T,T"), lines({ "tick 1 -> SUCCESS | A:S A:S", "tick 2 -> SUCCESS | A:S A:S" }));
}

TEST(SemanticsExamples, E4_ParallelFirstSuccessHaltsOthers)
{
  TraceRunner r;
  r.load(wrapMain(R"(
    <Parallel success_count="1" failure_count="3">
      <TestAction name="A" script="R,R,S"/>
      <TestAction name="B" script="R"/>
      <TestAction name="C" script="R,F"/>
    </Parallel>)"));
  EXPECT_EQ(r.run("t,t,t"), lines({ "tick 1 -> RUNNING | A:R B:R C:R", "tick 2 -> RUNNING | A:R B:R C:F",
                                    "tick 3 -> SUCCESS | A:S halt(B)" }));
}

TEST(SemanticsExamples, E5_PreconditionElseSuccessStrategyDatabase)
{
  TraceRunner r;
  r.load(wrapMain(R"(
    <Sequence>
      <Script code="strategy:=2"/>
      <Precondition if="strategy==1" else="SUCCESS"> <TestAction name="S1" script="S"/> </Precondition>
      <Precondition if="strategy==2" else="SUCCESS"> <TestAction name="S2" script="R,S"/> </Precondition>
    </Sequence>)"));
  EXPECT_EQ(r.run("t,t"), lines({ "tick 1 -> RUNNING | S2:R", "tick 2 -> SUCCESS | S2:S" }));
}

TEST(SemanticsExamples, E6_SuccessIfFailureIfAndOnSuccess)
{
  TraceRunner r;
  r.load(wrapMain(R"(
    <Sequence>
      <Script code="n:=0"/>
      <TestAction name="A" script="F" _successIf="n==0" _onSuccess="n:=5"/>
      <TestAction name="B" script="S" _failureIf="n==5"/>
    </Sequence>)"));
  EXPECT_EQ(r.run("t"), lines({ "tick 1 -> FAILURE | -" }));
  EXPECT_EQ(r.tree.rootBlackboard()->get<int>("n"), 5);
}

TEST(SemanticsExamples, E7_ReactiveSequenceOfConditionsAndFallback)
{
  TraceRunner r;
  r.load(wrapMain(R"(
    <ReactiveSequence>
      <TestCondition name="C1" script="S"/>
      <TestCondition name="C2" script="S,S,F"/>
      <Fallback>
        <TestAction name="A" script="F"/>
        <TestAction name="B" script="R"/>
      </Fallback>
    </ReactiveSequence>)"));
  EXPECT_EQ(r.run("t,t,t"), lines({ "tick 1 -> RUNNING | C1:S C2:S A:F B:R", "tick 2 -> RUNNING | C1:S C2:S B:R",
                                    "tick 3 -> FAILURE | C1:S C2:F halt(B)" }));
}
