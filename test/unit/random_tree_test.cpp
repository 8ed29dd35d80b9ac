// Randomized cross-check of tree execution invariants on generated trees:
// - a halt reaches every RUNNING descendant (none is RUNNING once its ancestor is halted);
// - no node is ticked after an ancestor halted it, within the same root tick;
// - a root tick that completes leaves no node RUNNING, and neither does haltTree();
// - every RUNNING test leaf that is halted reports exactly one halt event.
#include <gtest/gtest.h>

#include <random>
#include <unordered_map>
#include <unordered_set>

#include "trace_helpers.h"

using namespace abt_test;

namespace
{
class TreeGenerator
{
public:
  explicit TreeGenerator(uint32_t seed) : rng_(seed) {}

  std::string tree() { return wrapMain(node(0)); }

private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  std::string script(bool allow_running)
  {
    static const char* letters_action[] = { "S", "F", "R" };
    std::string s;
    const int len = 1 + pick(4);
    for (int i = 0; i < len; ++i)
      s += std::string(i ? "," : "") + letters_action[pick(allow_running ? 3 : 2)];
    return s;
  }

  std::string leaf()
  {
    const std::string name = "L" + std::to_string(next_leaf_++);
    if (pick(3) == 0)
      return "<TestCondition name=\"" + name + "\" script=\"" + script(false) + "\"/>";
    return "<TestAction name=\"" + name + "\" script=\"" + script(true) + "\"/>";
  }

  std::string children(int depth, int n)
  {
    std::string out;
    for (int i = 0; i < n; ++i)
      out += node(depth + 1);
    return out;
  }

  std::string node(int depth)
  {
    if (depth >= 4 || pick(10) < 3 + depth)
      return leaf();
    const int kind = pick(16);
    const int n = 1 + pick(4);
    switch (kind)
    {
      case 0:
        return "<Sequence>" + children(depth, n) + "</Sequence>";
      case 1:
        return "<SequenceWithMemory>" + children(depth, n) + "</SequenceWithMemory>";
      case 2:
        return "<ReactiveSequence>" + children(depth, n) + "</ReactiveSequence>";
      case 3:
        return "<Fallback>" + children(depth, n) + "</Fallback>";
      case 4:
        return "<ReactiveFallback>" + children(depth, n) + "</ReactiveFallback>";
      case 5:
        return "<Parallel success_count=\"" + std::to_string(1 + pick(n)) + "\" failure_count=\"" +
               std::to_string(1 + pick(n)) + "\">" + children(depth, n) + "</Parallel>";
      case 6:
        return "<AsyncSequence>" + children(depth, n) + "</AsyncSequence>";
      case 7:
        return "<IfThenElse>" + children(depth, 3) + "</IfThenElse>";
      case 8:
        return "<WhileDoElse>" + children(depth, 3) + "</WhileDoElse>";
      case 9:
        return "<Inverter>" + node(depth + 1) + "</Inverter>";
      case 10:
        return "<ForceSuccess>" + node(depth + 1) + "</ForceSuccess>";
      case 11:
        return "<RetryUntilSuccessful num_attempts=\"" + std::to_string(1 + pick(3)) + "\">" + node(depth + 1) +
               "</RetryUntilSuccessful>";
      case 12:
        return "<Repeat num_cycles=\"" + std::to_string(1 + pick(3)) + "\">" + node(depth + 1) + "</Repeat>";
      case 13:
        return "<KeepRunningUntilFailure>" + node(depth + 1) + "</KeepRunningUntilFailure>";
      case 14:
        return "<ParallelAll max_failures=\"" + std::to_string(1 + pick(n)) + "\">" + children(depth, n) +
               "</ParallelAll>";
      default:
        return "<ForceFailure>" + node(depth + 1) + "</ForceFailure>";
    }
  }

  std::mt19937 rng_;
  int next_leaf_ = 0;
};

class InvariantChecker : public StatusObserver
{
public:
  explicit InvariantChecker(const Tree& tree)
  {
    tree.applyVisitor(
        [this](TreeNode& n)
        {
          if (n.type() == NodeType::CONTROL)
            for (TreeNode* c : static_cast<ControlNode&>(n).children())
              parent_[c] = &n;
          if (n.type() == NodeType::DECORATOR || n.type() == NodeType::SUBTREE)
            parent_[static_cast<DecoratorNode&>(n).child()] = &n;
        });
    tree.applyVisitor([this](TreeNode& n) { all_.push_back(&n); });
  }

  void startRootTick() { halted_this_tick_.clear(); }

  void onStatusChange(const TreeNode& node, NodeStatus prev, NodeStatus cur) override
  {
    if (prev == NodeStatus::RUNNING && cur == NodeStatus::IDLE)
    {
      if (node.registrationName() == "TestAction")
        ++leaf_halts;
      for (const TreeNode* d : all_)
        if (d != &node && isAncestor(&node, d) && d->status() == NodeStatus::RUNNING)
          violations.push_back("halted " + node.fullPath() + " but its descendant " + d->fullPath() + " is RUNNING");
      halted_this_tick_.insert(&node);
    }
    else if (cur != NodeStatus::IDLE)
    {
      for (const TreeNode* a = parentOf(&node); a; a = parentOf(a))
        if (halted_this_tick_.count(a) && a->status() == NodeStatus::IDLE)
          violations.push_back(node.fullPath() + " ticked after its ancestor " + a->fullPath() + " was halted");
      halted_this_tick_.erase(&node);
    }
  }

  void expectNothingRunning(const std::string& when)
  {
    for (const TreeNode* n : all_)
      if (n->status() == NodeStatus::RUNNING)
        violations.push_back(when + ": " + n->fullPath() + " is still RUNNING");
  }

  std::vector<std::string> violations;
  int leaf_halts = 0;

private:
  const TreeNode* parentOf(const TreeNode* n) const
  {
    auto it = parent_.find(n);
    return it == parent_.end() ? nullptr : it->second;
  }
  bool isAncestor(const TreeNode* a, const TreeNode* d) const
  {
    for (const TreeNode* p = parentOf(d); p; p = parentOf(p))
      if (p == a)
        return true;
    return false;
  }

  std::unordered_map<const TreeNode*, const TreeNode*> parent_;
  std::unordered_set<const TreeNode*> halted_this_tick_;
  std::vector<const TreeNode*> all_;
};

int countHaltEvents(const std::vector<std::string>& events)
{
  int n = 0;
  for (const auto& e : events)
    n += e.rfind("halt(", 0) == 0;
  return n;
}
}  // namespace

TEST(RandomTrees, ExecutionInvariantsHold)
{
  int trees = 0, ticks = 0;
  for (uint32_t seed = 1; seed <= 400; ++seed)
  {
    TreeGenerator gen(seed);
    const std::string xml = gen.tree();
    SCOPED_TRACE("seed " + std::to_string(seed) + ": " + xml);
    TraceRunner r;
    r.load(xml);
    InvariantChecker checker(r.tree);
    r.tree.setStatusObserver(&checker);
    std::mt19937 steps(seed * 7919u);
    for (int s = 0; s < 30; ++s)
    {
      const int what = std::uniform_int_distribution<int>(0, 9)(steps);
      if (what == 0)
      {
        r.tree.haltTree();
        checker.expectNothingRunning("after haltTree()");
      }
      else
      {
        checker.startRootTick();
        const NodeStatus st = what < 6 ? r.tree.tickExactlyOnce() : r.tree.tickOnce();
        ++ticks;
        if (st != NodeStatus::RUNNING)
          checker.expectNothingRunning("after a root tick returning " + std::string(toStr(st)));
      }
    }
    r.tree.setStatusObserver(nullptr);
    EXPECT_EQ(checker.leaf_halts, countHaltEvents(r.recorder.events()));
    EXPECT_TRUE(checker.violations.empty()) << checker.violations.front();
    if (!checker.violations.empty())
      break;
    ++trees;
  }
  EXPECT_EQ(trees, 400);
  EXPECT_GT(ticks, 8000);
}
