// TreeStateObserver: each node's status by path after a tick.

#include "adaptive_bt/core/tree_state_observer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>

#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/core/test_leaves.h"

using namespace adaptive_bt;

namespace
{
NodeStatus statusOf(const std::vector<TreeStateObserver::NodeState>& states, const std::string& name)
{
  for (const auto& s : states)
    if (s.path.find(name) != std::string::npos)
      return s.status;
  ADD_FAILURE() << "no node " << name;
  return NodeStatus::IDLE;
}

}  // namespace

TEST(TreeStateObserver, CompletedChildrenKeepTheirStatusUntilTheSnapshot)
{
  NodeFactory factory;
  registerTestLeaves(factory, nullptr);
  Tree tree = factory.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence name="seq"><TestAction name="first" script="S"/><TestAction name="second" script="R,S"/>
      <TestCondition name="never" script="F"/></Sequence></BehaviorTree></root>)");
  TreeStateObserver observer(tree);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  auto states = observer.takeSnapshot();
  ASSERT_EQ(states.size(), 4u);
  EXPECT_EQ(states[0].status, NodeStatus::RUNNING);  // the sequence, parents first
  EXPECT_EQ(statusOf(states, "first"), NodeStatus::SUCCESS);
  EXPECT_EQ(statusOf(states, "second"), NodeStatus::RUNNING);
  EXPECT_EQ(statusOf(states, "never"), NodeStatus::IDLE);

  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::FAILURE);
  states = observer.takeSnapshot();
  EXPECT_EQ(states[0].status, NodeStatus::FAILURE);        // reset to IDLE by the tree, shown as returned
  EXPECT_EQ(statusOf(states, "first"), NodeStatus::IDLE);  // not ticked: Sequence resumes at its running child
  EXPECT_EQ(statusOf(states, "second"), NodeStatus::SUCCESS);
  EXPECT_EQ(statusOf(states, "never"), NodeStatus::FAILURE);
}

TEST(TreeStateObserver, DetachesWhenDestroyed)
{
  NodeFactory factory;
  registerTestLeaves(factory, nullptr);
  Tree tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><TestAction name="a" script="S"/></BehaviorTree></root>)");
  {
    TreeStateObserver observer(tree);
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);  // no dangling observer
}

TEST(TreeStateObserver, ANodeHaltedSinceTheLastSnapshotIsNotShownRunning)
{
  NodeFactory factory;
  registerTestLeaves(factory, nullptr);
  Tree tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><TestAction name="long" script="R,R,R"/></BehaviorTree></root>)");
  TreeStateObserver observer(tree);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(statusOf(observer.takeSnapshot(), "long"), NodeStatus::IDLE);
}

TEST(TreeStateObserver, FollowsTheTreeWhenItIsMoved)
{
  NodeFactory factory;
  registerTestLeaves(factory, nullptr);
  Tree first = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><TestAction name="a" script="R,S"/></BehaviorTree></root>)");
  auto observer = std::make_unique<TreeStateObserver>(first);
  Tree moved = std::move(first);
  EXPECT_EQ(moved.tickExactlyOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(statusOf(observer->takeSnapshot(), "a"), NodeStatus::RUNNING);
  observer.reset();  // detaches from the moved tree's context, not the moved-from Tree
  EXPECT_EQ(moved.tickExactlyOnce(), NodeStatus::SUCCESS);
}

TEST(TreeStateObserver, LeavesTheSlotToAnObserverAttachedAfterIt)
{
  struct Counter : StatusObserver
  {
    int changes = 0;
    void onStatusChange(const TreeNode&, NodeStatus, NodeStatus) override { ++changes; }
  };
  NodeFactory factory;
  registerTestLeaves(factory, nullptr);
  Tree tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><TestAction name="a" script="S"/></BehaviorTree></root>)");
  Counter counter;
  {
    TreeStateObserver observer(tree);
    tree.setStatusObserver(&counter);
  }
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::SUCCESS);
  EXPECT_GT(counter.changes, 0) << "the observer's destructor detached an observer it did not attach";
}

// Moving trees (the executor keeps one per goal and replaces it): nothing is halted twice or
// after it was destroyed, and a replaced running tree is halted first.
TEST(TreeMove, AMovedFromTreeHaltsNothingAndAReplacedRunningTreeIsHalted)
{
  NodeFactory factory;
  TestEventRecorder events;
  registerTestLeaves(factory, &events);
  const char* xml =
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><TestAction name="long" script="R"/></BehaviorTree></root>)";
  {
    Tree first = factory.createTreeFromText(xml);
    EXPECT_EQ(first.tickExactlyOnce(), NodeStatus::RUNNING);
    Tree moved = std::move(first);
    events.take();
  }  // `moved` is destroyed (halting its running action) before `first`, which owns nothing now
  EXPECT_EQ(events.take(), "halt(long)");

  Tree running = factory.createTreeFromText(xml);
  EXPECT_EQ(running.tickExactlyOnce(), NodeStatus::RUNNING);
  events.take();
  running = factory.createTreeFromText(xml);
  EXPECT_EQ(events.take(), "halt(long)") << "the replaced tree's running action was not halted";
  EXPECT_EQ(running.tickExactlyOnce(), NodeStatus::RUNNING);
}
