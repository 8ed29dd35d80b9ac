// Leaf bases, built-in actions, and the pre/post-condition attributes.
#include <gtest/gtest.h>

#include "trace_helpers.h"

using namespace abt_test;

namespace
{
struct Counters
{
  int start = 0, running = 0, halted = 0;
};

class CountingAction : public StatefulActionNode
{
public:
  CountingAction(const std::string& name, const NodeConfig& config, Counters* c)
      : StatefulActionNode(name, config), c_(c)
  {
  }
  static PortsList providedPorts() { return { InputPort<int>("ticks_to_finish", 2, "") }; }
  NodeStatus onStart() override
  {
    ++c_->start;
    remaining_ = getInput<int>("ticks_to_finish").value();
    return remaining_ > 0 ? NodeStatus::RUNNING : NodeStatus::SUCCESS;
  }
  NodeStatus onRunning() override
  {
    ++c_->running;
    return --remaining_ > 0 ? NodeStatus::RUNNING : NodeStatus::SUCCESS;
  }
  void onHalted() override { ++c_->halted; }

private:
  Counters* c_;
  int remaining_ = 0;
};

class BadSyncAction : public SyncActionNode
{
public:
  using SyncActionNode::SyncActionNode;

protected:
  NodeStatus tick() override { return NodeStatus::RUNNING; }
};

void registerCounting(NodeFactory& f, Counters* c)
{
  f.registerBuilder(makeManifest<CountingAction>("Counting"), [c](const std::string& n, const NodeConfig& cfg)
                    { return std::make_unique<CountingAction>(n, cfg, c); });
}
}  // namespace

TEST(StatefulActionNode, StartRunningHaltedLifecycle)
{
  TraceRunner r;
  Counters c;
  registerCounting(r.factory, &c);
  r.load(wrapMain(
      R"(<ReactiveSequence><TestCondition name="C" script="S,S,F,S"/><Counting ticks_to_finish="3"/></ReactiveSequence>)"));
  r.run("t,t");
  EXPECT_EQ(c.start, 1);
  EXPECT_EQ(c.running, 1);
  r.run("t");  // condition fails: the action is halted in the same tick
  EXPECT_EQ(c.halted, 1);
  r.run("t,t,t");
  EXPECT_EQ(c.start, 2);
  EXPECT_EQ(c.running, 3);
  EXPECT_EQ(c.halted, 1);
}

TEST(StatefulActionNode, HaltOfAnIdleActionDoesNotCallOnHalted)
{
  TraceRunner r;
  Counters c;
  registerCounting(r.factory, &c);
  r.load(wrapMain(R"(<Counting ticks_to_finish="0"/>)"));
  r.run("t,halt");
  EXPECT_EQ(c.start, 1);
  EXPECT_EQ(c.halted, 0);
}

TEST(SyncActionNode, ReturningRunningIsAnError)
{
  TraceRunner r;
  r.factory.registerNodeType<BadSyncAction>("BadSync");
  r.load(wrapMain("<BadSync/>"));
  try
  {
    r.tree.tickOnce();
    FAIL() << "expected an exception";
  }
  catch (const NodeExecutionError& ex)
  {
    EXPECT_NE(std::string(ex.what()).find("must never return RUNNING"), std::string::npos) << ex.what();
    EXPECT_NE(std::string(ex.what()).find("BadSync"), std::string::npos) << ex.what();
  }
}

TEST(NodeExecutionError, NamesTheNodeThatThrewAndKeepsItsCause)
{
  TraceRunner r;
  r.factory.registerSimpleAction("ThrowingGripper",
                                 [](TreeNode&) -> NodeStatus { throw std::runtime_error("the driver vanished"); });
  r.load(wrapMain(R"(<Sequence name="grasp"><AlwaysSuccess/><ThrowingGripper name="close"/></Sequence>)"));
  try
  {
    r.tree.tickOnce();
    FAIL() << "expected an exception";
  }
  catch (const NodeExecutionError& ex)
  {
    // The innermost node is named, not the Sequence the exception passed through.
    EXPECT_EQ(ex.nodeName(), "close");
    EXPECT_EQ(ex.nodeId(), "ThrowingGripper");
    EXPECT_EQ(ex.nodePath(), "Main/close");
    EXPECT_EQ(ex.cause(), "the driver vanished");
    EXPECT_EQ(std::string(ex.what()), "in node 'Main/close' (ThrowingGripper): the driver vanished");
  }
}

TEST(BuiltinActions, AlwaysSuccessFailureScriptAndSetBlackboard)
{
  TraceRunner r;
  r.load(wrapMain(R"(<Sequence>
      <AlwaysSuccess/>
      <Script code="a := 3; b := a * 2 + 1; msg := 'x' .. b"/>
      <SetBlackboard value="42" output_key="answer"/>
      <SetBlackboard value="{b}" output_key="copy"/>
      <ScriptCondition code="b == 7 &amp;&amp; copy == 7"/>
      <Inverter><AlwaysFailure/></Inverter>
    </Sequence>)"));
  EXPECT_EQ(r.tree.tickOnce(), NodeStatus::SUCCESS);
  const auto& bb = *r.tree.rootBlackboard();
  EXPECT_DOUBLE_EQ(bb.get<double>("b"), 7.0);
  EXPECT_EQ(bb.get<std::string>("msg"), "x7");
  EXPECT_EQ(bb.get<int>("answer"), 42);
  EXPECT_EQ(bb.get<int>("copy"), 7);
}

TEST(BuiltinActions, ScriptConditionFailsOnFalse)
{
  TraceRunner r;
  r.load(wrapMain(R"(<ScriptCondition code="1 > 2"/>)"));
  EXPECT_EQ(r.tree.tickOnce(), NodeStatus::FAILURE);
}

TEST(BuiltinActions, SleepRunsForItsDurationOnTheTreeClock)
{
  ManualTraceRunner r;
  r.load(wrapMain(R"(<Sequence><Sleep msec="100"/><TestAction name="A" script="S"/></Sequence>)"));
  EXPECT_EQ(r.run("t,sleep:99,t,sleep:1,t"),
            lines({ "tick 1 -> RUNNING | -", "sleep 99 ms | events during sleep: -", "tick 2 -> RUNNING | -",
                    "sleep 1 ms | events during sleep: -", "tick 3 -> SUCCESS | A:S" }));
}

TEST(PreConditions, WhileFalseHaltsARunningNodeAndSkipsIt)
{
  TraceRunner r;
  r.load(wrapMain(R"(<Sequence><TestAction name="A" script="R" _while="go"/></Sequence>)"));
  EXPECT_EQ(r.run("set:go=true,t,set:go=false,t"),
            lines({ "set go := true", "tick 1 -> RUNNING | A:R", "set go := false", "tick 2 -> SKIPPED | halt(A)" }));
}

TEST(PreConditions, SkipIfIsCheckedOnlyWhenIdle)
{
  TraceRunner r;
  r.load(wrapMain(R"(<TestAction name="A" script="R,S" _skipIf="skip"/>)"));
  EXPECT_EQ(r.run("set:skip=false,t,set:skip=true,t,t"),
            lines({ "set skip := false", "tick 1 -> RUNNING | A:R", "set skip := true", "tick 2 -> SUCCESS | A:S",
                    "tick 3 -> SKIPPED | -" }));
}

TEST(PostConditions, OnSuccessOnFailurePostAndOnHalted)
{
  TraceRunner r;
  r.load(wrapMain(R"(<Sequence>
      <Script code="s:=0; f:=0; p:=0; h:=0"/>
      <TestAction name="A" script="S" _onSuccess="s += 1" _post="p += 1"/>
      <ForceSuccess><TestAction name="B" script="F" _onFailure="f += 1" _post="p += 1"/></ForceSuccess>
      <ReactiveSequence>
        <TestCondition name="C" script="S,F"/>
        <TestAction name="D" script="R" _onHalted="h += 1" _post="p += 10"/>
      </ReactiveSequence>
    </Sequence>)"));
  EXPECT_EQ(r.run("t,t"), lines({ "tick 1 -> RUNNING | A:S B:F C:S D:R", "tick 2 -> FAILURE | C:F halt(D)" }));
  const auto& bb = *r.tree.rootBlackboard();
  EXPECT_EQ(bb.get<int>("s"), 1);
  EXPECT_EQ(bb.get<int>("f"), 1);
  EXPECT_EQ(bb.get<int>("p"), 2);  // _post runs on completion only, not on halt
  EXPECT_EQ(bb.get<int>("h"), 1);
}

TEST(PreConditions, ScriptErrorAtTickNamesTheNode)
{
  TraceRunner r;
  r.load(wrapMain(R"(<TestAction name="A" script="S" _skipIf="undefined_key == 1"/>)"));
  try
  {
    r.tree.tickOnce();
    FAIL();
  }
  catch (const NodeExecutionError& ex)
  {
    const std::string msg = ex.what();
    EXPECT_NE(msg.find("Main/A"), std::string::npos) << msg;
    EXPECT_NE(msg.find("undefined_key"), std::string::npos) << msg;
  }
}
