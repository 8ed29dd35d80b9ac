// Stopping a task with recovery (what an operator's cancel does): the running strategy halts in
// the tick that sees the request (the arm stops), the recovery runs to completion on the
// following ticks, and the task ends stopped with the attempt recorded as halted and not
// counted. A plain haltTree() keeps BehaviorTree.CPP's meaning.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "adaptive_bt/core/tree_state_observer.h"
#include "plugin_test_kit.h"

using namespace adaptive_bt;
using namespace adaptive_bt::test;
using ::testing::HasSubstr;

namespace
{
const char* const kTask = R"(<AdaptiveTask name="t" max_attempts="3">
    <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
    <Strategy name="a" type="test/Misbehaving" ticks="100"/>
    <StrategyCondition name="limit" type="test/Misbehaving" after="LIMIT"/>
    <Recovery><Recover/></Recovery></AdaptiveTask>)";

std::string taskWithLimit(int after)
{
  std::string s = kTask;
  s.replace(s.find("LIMIT"), 5, std::to_string(after));
  return s;
}

NodeStatus tick(Kit& k, Tree& tree)
{
  k.journal->tick++;
  k.clock->advance(std::chrono::milliseconds(10));
  return tree.tickOnce();
}

}  // namespace

TEST(StopWithRecovery, HaltsTheStrategyInTheNextTickThenRecoversThenEndsStopped)
{
  Kit k;
  Tree tree = k.load(taskWithLimit(1000000));
  for (int i = 0; i < 10; ++i)
    ASSERT_EQ(tick(k, tree), NodeStatus::RUNNING);
  ASSERT_TRUE(k.journal->arm_moving);
  EXPECT_FALSE(k.runtime->requestStop("nope", "x"));  // no such task
  ASSERT_TRUE(k.runtime->requestStop("t", "operator cancelled"));
  const int stop_tick = k.journal->tick + 1;
  ASSERT_EQ(tick(k, tree), NodeStatus::RUNNING);
  // Halted in that tick: the arm stopped, no strategy tick after it, the recovery not yet begun.
  EXPECT_EQ(k.journal->tickOf("halt(a)"), stop_tick);
  EXPECT_FALSE(k.journal->arm_moving);
  EXPECT_FALSE(k.journal->has("recover@"));
  NodeStatus s = NodeStatus::RUNNING;
  for (int i = 0; i < 20 && s == NodeStatus::RUNNING; ++i)
    s = tick(k, tree);
  EXPECT_EQ(s, NodeStatus::FAILURE);
  EXPECT_EQ(k.journal->tickOf("recover"), stop_tick + 1);
  EXPECT_TRUE(k.journal->has("recovered"));
  for (const auto& l : k.journal->log)
  {
    if (l.rfind("run(a)", 0) == 0)
    {
      EXPECT_LT(std::stoi(l.substr(l.find('@') + 1)), stop_tick) << l;
    }
  }

  const TaskReport& r = *k.runtime->report("t");
  EXPECT_FALSE(r.running);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.exit_reason, "stopped: operator cancelled");
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_EQ(r.attempts[0].record.outcome, AttemptOutcome::HALTED);
  EXPECT_FALSE(r.attempts[0].counted);
  EXPECT_TRUE(r.attempts[0].counted_decided);
  EXPECT_EQ(r.counted_attempts, 0);
  EXPECT_EQ(k.eventsOf(RuntimeEvent::Type::STOP_REQUESTED).size(), 1u);
  EXPECT_EQ(k.store->counts().attempts, 1u);

  // The task can run again afterwards.
  k.journal->log.clear();
  s = k.run(tree);
  EXPECT_EQ(s, NodeStatus::SUCCESS);
  EXPECT_FALSE(k.runtime->report("t")->stopped);
}

TEST(StopWithRecovery, ARecoveryAlreadyRunningFinishesFirst)
{
  // The condition fires at its 3rd check: the attempt's recovery runs; a stop then arrives.
  Kit k;
  Tree tree = k.load(taskWithLimit(3));
  while (!k.journal->has("recover"))
    ASSERT_EQ(tick(k, tree), NodeStatus::RUNNING);
  ASSERT_TRUE(k.runtime->requestStop("t", "operator cancelled"));
  NodeStatus s = NodeStatus::RUNNING;
  for (int i = 0; i < 20 && s == NodeStatus::RUNNING; ++i)
    s = tick(k, tree);
  EXPECT_EQ(s, NodeStatus::FAILURE);
  EXPECT_FALSE(k.journal->has("recover_halted"));
  EXPECT_EQ(std::count_if(k.journal->log.begin(), k.journal->log.end(),
                          [](const std::string& l) { return l.rfind("recover@", 0) == 0; }),
            1);
  const TaskReport& r = *k.runtime->report("t");
  EXPECT_TRUE(r.stopped);
  ASSERT_EQ(r.attempts.size(), 1u);  // no re-attempt after the stop
  EXPECT_EQ(r.attempts[0].record.ended_by, "limit");
}

TEST(StopWithRecovery, HaltTreeDuringTheRecoveryEndsTheTaskHalted)
{
  Kit k;
  Tree tree = k.load(taskWithLimit(1000000));
  for (int i = 0; i < 5; ++i)
    tick(k, tree);
  k.runtime->requestStop("t", "operator cancelled");
  tick(k, tree);  // halts the strategy
  tick(k, tree);  // the recovery starts
  tree.haltTree();
  EXPECT_TRUE(k.journal->has("recover_halted"));
  const TaskReport& r = *k.runtime->report("t");
  EXPECT_FALSE(r.running);
  EXPECT_EQ(r.exit_reason, "halted from outside");
  ASSERT_EQ(r.attempts.size(), 1u);
  EXPECT_EQ(r.attempts[0].record.outcome, AttemptOutcome::HALTED);
}

TEST(StopWithRecovery, PlainHaltKeepsBehaviorTreeCppMeaning)
{
  Kit k;
  Tree tree = k.load(taskWithLimit(1000000));
  for (int i = 0; i < 5; ++i)
    tick(k, tree);
  tree.haltTree();
  EXPECT_FALSE(k.journal->has("recover"));  // no recovery: everything stops at once
  EXPECT_FALSE(k.journal->arm_moving);
  EXPECT_EQ(k.runtime->report("t")->exit_reason, "halted from outside");
  EXPECT_FALSE(k.runtime->report("t")->stopped);
}

TEST(StopWithRecovery, StopAllReachesEveryRunningTask)
{
  Kit k;
  Tree tree = k.load(taskWithLimit(1000000));
  EXPECT_EQ(k.runtime->requestStopAll("shutdown"), 0);  // nothing runs yet
  tick(k, tree);
  EXPECT_EQ(k.runtime->requestStopAll("shutdown"), 1);
}

TEST(RuntimeHooks, HeadroomOfTheRunningStrategy)
{
  struct Joints : public JointStateSource
  {
    JointStateReading r;
    const JointStateReading& latest() const override { return r; }
  };
  Kit k;
  auto joints = std::make_shared<Joints>();
  joints->r.names = { "elbow", "wrist" };
  joints->r.effort_nm = { 1.0, -7.5 };
  joints->r.stamp_s = 0.0;
  k.resources->add<JointStateSource>(joints);
  // A runtime that sees the joint source (resources are read when it is made).
  k.runtime = std::make_unique<AdaptiveRuntime>(k.resources, k.catalog, k.store);
  k.factory = std::make_unique<NodeFactory>();
  k.factory->setClock(k.clock);
  k.runtime->install(*k.factory);
  auto j = k.journal;
  k.factory->registerBuilder(makeManifest<RecoverNode>("Recover"), [j](const std::string& n, const NodeConfig& c)
                             { return std::make_unique<RecoverNode>(n, c, j); });
  std::string xml = taskWithLimit(1000000);
  xml.replace(xml.find("ticks=\"100\""), 11, "ticks=\"100\" joints=\"wrist\" effort_limits_nm=\"10\"");
  Tree tree = k.load(xml);
  EXPECT_TRUE(k.runtime->headroom("t").empty());  // nothing runs
  tick(k, tree);
  const auto h = k.runtime->headroom("t");
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].joint, "wrist");
  EXPECT_DOUBLE_EQ(h[0].limit_nm, 10.0);
  EXPECT_DOUBLE_EQ(h[0].effort_nm, -7.5);
  EXPECT_DOUBLE_EQ(h[0].headroom_nm, 2.5);
  EXPECT_DOUBLE_EQ(h[0].ratio, 0.75);
}

TEST(RuntimeHooks, TreeStateObserverShowsEachNodesStatusByPath)
{
  Kit k;
  Tree tree = k.load(taskWithLimit(1000000));
  TreeStateObserver observer(tree);
  tick(k, tree);
  const auto states = observer.takeSnapshot();
  auto find = [&](const std::string& suffix) -> NodeStatus
  {
    for (const auto& s : states)
      if (s.path.size() >= suffix.size() && s.path.compare(s.path.size() - suffix.size(), suffix.size(), suffix) == 0)
        return s.status;
    ADD_FAILURE() << "no node path ends with " << suffix;
    return NodeStatus::IDLE;
  };
  EXPECT_EQ(states.front().status, NodeStatus::RUNNING);  // the attempt loop
  // SelectStrategy completed in the tick and was reset by its parent: it still shows SUCCESS.
  bool select_succeeded = false;
  for (const auto& s : states)
    if (s.path.find("SelectStrategy") != std::string::npos)
      select_succeeded = s.status == NodeStatus::SUCCESS;
  EXPECT_TRUE(select_succeeded);
  EXPECT_EQ(find("t.StrategyDatabase"), NodeStatus::RUNNING);
  // The next interval: the strategy still runs; SelectStrategy keeps the SUCCESS it returned
  // (its Sequence resets it when the Sequence completes, as in BT.CPP).
  tick(k, tree);
  for (const auto& s : observer.takeSnapshot())
  {
    if (s.path.find("SelectStrategy") != std::string::npos)
    {
      EXPECT_EQ(s.status, NodeStatus::SUCCESS) << s.path;
    }
    if (s.path.find("a.Move") != std::string::npos)
    {
      EXPECT_EQ(s.status, NodeStatus::RUNNING) << s.path;
    }
  }
}
