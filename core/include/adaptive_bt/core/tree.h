#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/core/blackboard.h"
#include "adaptive_bt/core/clock.h"
#include "adaptive_bt/core/log_sink.h"
#include "adaptive_bt/core/node_manifest.h"
#include "adaptive_bt/core/tree_node.h"

namespace adaptive_bt
{
struct XmlElement;

/// An instantiated tree: owns its nodes, blackboards, timer queue and the clock it runs on.
///
/// Root tick modes, as in BehaviorTree.CPP 4:
/// - tickExactlyOnce(): one root tick;
/// - tickOnce(): one root tick, repeated at once while the tree is RUNNING and a node asked
///   for a wake-up (SequenceWithMemory, Repeat and RetryUntilSuccessful yield after a
///   synchronous child; timers wake the tree when they fire), at most wakeUpBudget() times:
///   a tree that never stops asking (Repeat num_cycles="-1" over a child that completes at
///   once) makes tickOnce() return RUNNING with the wake-up still pending, and the node that
///   asked last is named in the log; the next tickOnce() continues where this one stopped.
///   BehaviorTree.CPP 4.10 has no such bound and loops forever;
/// - tickWhileRunning(): tickOnce() until the root completes, sleeping between ticks (the
///   budget applies to each of its tickOnce() passes).
/// A root that completes is set back to IDLE, so the next tick starts it again.
///
/// Threading: a tree is used from one thread at a time.
class Tree
{
public:
  Tree();
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;
  ~Tree();

  NodeStatus tickExactlyOnce() { return tickRoot(TickOption::EXACTLY_ONCE, {}); }
  NodeStatus tickOnce() { return tickRoot(TickOption::ONCE_UNLESS_WOKEN_UP, {}); }
  NodeStatus tickWhileRunning(std::chrono::milliseconds sleep_time = std::chrono::milliseconds(10))
  {
    return tickRoot(TickOption::WHILE_RUNNING, sleep_time);
  }

  /// Halts the root (and so every RUNNING node), then calls haltNode() on every node as
  /// BehaviorTree.CPP's haltTree() does, and sets the root IDLE.
  void haltTree();

  TreeNode* rootNode() const { return root_; }
  const Blackboard::Ptr& rootBlackboard() const { return root_blackboard_; }
  const std::vector<std::unique_ptr<TreeNode>>& nodes() const { return nodes_; }
  /// Nodes whose name is `name`.
  std::vector<TreeNode*> findNodes(StringView name) const;
  /// Calls `visitor` for every node, parents before children, in tick order.
  void applyVisitor(const std::function<void(TreeNode&)>& visitor) const;

  TimerQueue& timers() { return context_->timers; }
  const Clock& clock() const { return *context_->clock; }

  /// Attaches an observer of every status change (nullptr detaches). Not owned.
  void setStatusObserver(StatusObserver* observer) { context_->observer = observer; }

  /// Waits up to `duration` of wall-clock time, firing timers at their deadlines so a Timeout
  /// halts its child while the caller waits. Returns early only if the tree's clock is not
  /// the steady clock (a simulated clock does not move while waiting).
  void sleep(Clock::Duration duration);

  /// True when a node requested a wake-up that no tickOnce() has consumed yet.
  bool wakeUpPending() const { return context_->wake_up; }

  /// Default of wakeUpBudget(). Legitimate trees need far fewer in one tick: a
  /// SequenceWithMemory of N synchronous children re-ticks N-1 times, Repeat num_cycles=N over
  /// a synchronous child N-1 times, every BT.CPP trace of BT_SEMANTICS_EXAMPLES.md at most
  /// once. And 1000 root ticks of a 100-node tree take about 0.8 ms (flat_sequence_100 bench),
  /// within one 2 ms control step: a tree that never yields delays a safety monitor by about
  /// one step, not forever.
  static constexpr size_t kDefaultWakeUpBudget = 1000;
  /// How many times one tickOnce() may tick the root again at once because a node asked for
  /// a wake-up (the first tick is not counted). 0 makes tickOnce() tick the root once, like
  /// tickExactlyOnce(), and report each wake-up it leaves pending.
  void setWakeUpBudget(size_t max_immediate_reticks) { wake_up_budget_ = max_immediate_reticks; }
  size_t wakeUpBudget() const { return wake_up_budget_; }

  /// Receives the tree's diagnostics (default: logToStderr). An empty function drops them.
  void setLogSink(LogSink sink) { log_sink_ = std::move(sink); }

  /// The tree written back as BT.CPP-format XML (one <BehaviorTree> per SubTree used).
  std::string toXml() const;

  /// Identifier of the <BehaviorTree> that is the root.
  const std::string& mainTreeID() const { return main_tree_id_; }

private:
  friend class TreeBuilder;
  enum class TickOption
  {
    EXACTLY_ONCE,
    ONCE_UNLESS_WOKEN_UP,
    WHILE_RUNNING
  };
  NodeStatus tickRoot(TickOption option, std::chrono::milliseconds sleep_time);
  NodeStatus tickRootNode();
  void reportSpentWakeUpBudget() const;

  // Destroyed last: shared libraries whose code the nodes run (plugins).
  std::vector<std::shared_ptr<void>> keep_alive_;
  std::shared_ptr<const Clock> clock_;
  std::unique_ptr<TreeContext> context_;
  // Declared after context_: nodes cancel their timers in their destructors.
  std::vector<std::shared_ptr<const NodeManifest>> manifests_;
  std::vector<Blackboard::Ptr> blackboards_;
  std::vector<std::unique_ptr<TreeNode>> nodes_;
  TreeNode* root_ = nullptr;
  Blackboard::Ptr root_blackboard_;
  std::string main_tree_id_;
  size_t wake_up_budget_ = kDefaultWakeUpBudget;
  LogSink log_sink_ = logToStderr;
};

}  // namespace adaptive_bt
