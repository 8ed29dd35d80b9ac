#pragma once

#include <set>
#include <string>
#include <vector>

#include "adaptive_bt/core/tree_node.h"

/// The built-in nodes. Each follows BehaviorTree.CPP 4.10; the bullets give the rules that
/// matter when composing them.
namespace adaptive_bt
{
class NodeFactory;

/// Registers every node of this header under its BehaviorTree.CPP name.
void registerBuiltinNodes(NodeFactory& factory);

//---------------------------------------------------------------------------------- controls
/// Sequence (AsyncSequence when `asynch`).
/// - ticks children in order; a RUNNING child is resumed on the next tick (earlier children
///   are not ticked again); FAILURE halts every child and restarts from the first next time;
/// - the asynchronous variant yields (returns RUNNING and requests a wake-up) after a child
///   that completed within its first tick, so it can be interrupted;
/// - SKIPPED when every child was skipped.
class SequenceNode : public ControlNode
{
public:
  SequenceNode(const std::string& name, const NodeConfig& config, bool asynch = false)
      : ControlNode(name, config), asynch_(asynch)
  {
  }

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  size_t current_child_idx_ = 0;
  size_t skipped_count_ = 0;
  bool asynch_;
};

/// SequenceWithMemory.
/// - like Sequence, but a FAILURE does not restart it: the next tick resumes at the failed
///   child (only the failed child and those after it are halted);
/// - always yields after a child that completed within its first tick.
class SequenceWithMemoryNode : public ControlNode
{
public:
  using ControlNode::ControlNode;

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  size_t current_child_idx_ = 0;
  size_t skipped_count_ = 0;
};

/// ReactiveSequence.
/// - ticks every child from the first on every tick; when a child is RUNNING every other
///   child is halted; a FAILURE halts them all (a condition that turns false preempts the
///   running action within the same tick).
class ReactiveSequenceNode : public ControlNode
{
public:
  using ControlNode::ControlNode;

protected:
  NodeStatus tick() override;
};

/// Fallback (AsyncFallback when `asynch`): the dual of Sequence.
class FallbackNode : public ControlNode
{
public:
  FallbackNode(const std::string& name, const NodeConfig& config, bool asynch = false)
      : ControlNode(name, config), asynch_(asynch)
  {
  }

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  size_t current_child_idx_ = 0;
  size_t skipped_count_ = 0;
  bool asynch_;
};

/// ReactiveFallback: the dual of ReactiveSequence (the first SUCCESS halts the others).
class ReactiveFallbackNode : public ControlNode
{
public:
  using ControlNode::ControlNode;

protected:
  NodeStatus tick() override;
};

/// Parallel(success_count = -1, failure_count = 1).
/// - ticks every child that has not completed; completed children are not ticked again;
/// - SUCCESS once success_count children succeeded, FAILURE once failure_count failed or
///   success is out of reach; either halts the children still RUNNING;
/// - negative thresholds count from the number of children (-1 = all).
class ParallelNode : public ControlNode
{
public:
  using ControlNode::ControlNode;
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  size_t threshold(int value) const;
  void clear();
  std::set<size_t> completed_list_;
  size_t success_count_ = 0;
  size_t failure_count_ = 0;
};

/// ParallelAll(max_failures = 1): runs every child to completion, then FAILURE if at least
/// max_failures failed, else SUCCESS.
class ParallelAllNode : public ControlNode
{
public:
  using ControlNode::ControlNode;
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  std::set<size_t> completed_list_;
  size_t failure_count_ = 0;
};

/// IfThenElse: 2 or 3 children. The first is the condition, evaluated once; then the second
/// (SUCCESS) or third (FAILURE; without a third, FAILURE) runs to completion.
class IfThenElseNode : public ControlNode
{
public:
  using ControlNode::ControlNode;

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  size_t child_idx_ = 0;
};

/// WhileDoElse: 2 or 3 children. The condition is re-evaluated on every tick; when it changes,
/// the branch that was running is halted.
class WhileDoElseNode : public ControlNode
{
public:
  using ControlNode::ControlNode;

protected:
  NodeStatus tick() override;
};

/// SwitchN: `variable` compared with case_1..case_N (as strings, integers, reals or enum
/// names); N+1 children, the last is the default.
class SwitchNodeBase : public ControlNode
{
public:
  SwitchNodeBase(const std::string& name, const NodeConfig& config, size_t num_cases);
  static PortsList makePorts(size_t num_cases);

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  size_t num_cases_;
  std::vector<std::string> case_keys_;
  int running_child_ = -1;
};

template <size_t N>
class SwitchNode : public SwitchNodeBase
{
public:
  SwitchNode(const std::string& name, const NodeConfig& config) : SwitchNodeBase(name, config, N) {}
  static PortsList providedPorts() { return makePorts(N); }
};

//-------------------------------------------------------------------------------- decorators
/// Inverter: SUCCESS <-> FAILURE; RUNNING and SKIPPED pass through.
class InverterNode : public DecoratorNode
{
public:
  using DecoratorNode::DecoratorNode;

protected:
  NodeStatus tick() override;
};

class ForceSuccessNode : public DecoratorNode
{
public:
  using DecoratorNode::DecoratorNode;

protected:
  NodeStatus tick() override;
};

class ForceFailureNode : public DecoratorNode
{
public:
  using DecoratorNode::DecoratorNode;

protected:
  NodeStatus tick() override;
};

/// RetryUntilSuccessful(num_attempts; -1 = forever).
/// - a FAILURE is retried within the same tick, except after a child that completed within
///   its first tick: then it yields (RUNNING + wake-up) before the retry.
class RetryNode : public DecoratorNode
{
public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  int try_count_ = 0;
};

/// Repeat(num_cycles; -1 = forever): repeats a successful child; yields like RetryUntilSuccessful.
class RepeatNode : public DecoratorNode
{
public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  int repeat_count_ = 0;
};

/// KeepRunningUntilFailure: RUNNING while the child succeeds; FAILURE when it fails.
class KeepRunningUntilFailureNode : public DecoratorNode
{
public:
  using DecoratorNode::DecoratorNode;

protected:
  NodeStatus tick() override;
};

/// RunOnce(then_skip = true): ticks the child until it completes once; afterwards SKIPPED
/// (or, with then_skip=false, the status it returned).
class RunOnceNode : public DecoratorNode
{
public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;

private:
  bool already_ticked_ = false;
  NodeStatus returned_status_ = NodeStatus::IDLE;
};

/// Timeout(msec): halts a child still RUNNING msec after it started and returns FAILURE.
/// The halt happens when the tree's timer queue fires (see TimerQueue).
class TimeoutNode : public DecoratorNode
{
public:
  using DecoratorNode::DecoratorNode;
  ~TimeoutNode() override;
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  void cancelTimer();
  uint64_t timer_id_ = 0;
  bool timeout_started_ = false;
  bool child_halted_ = false;
};

/// Delay(delay_msec): RUNNING for delay_msec, then ticks the child.
class DelayNode : public DecoratorNode
{
public:
  using DecoratorNode::DecoratorNode;
  ~DelayNode() override;
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  void cancelTimer();
  uint64_t timer_id_ = 0;
  bool delay_started_ = false;
  bool delay_complete_ = false;
};

/// Precondition(if, else = FAILURE): ticks the child when the script `if` is true, else
/// returns `else`. Once the child is RUNNING the script is not re-evaluated until it completes.
class PreconditionNode : public DecoratorNode
{
public:
  PreconditionNode(const std::string& name, const NodeConfig& config);
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;

private:
  void loadScript();
  std::string source_;
  Script script_;
  bool children_running_ = false;
};

/// SubTree: the root of an instantiated <BehaviorTree>, with its own blackboard scope.
class SubTreeNode : public DecoratorNode
{
public:
  SubTreeNode(const std::string& name, const NodeConfig& config, std::string subtree_id)
      : DecoratorNode(name, config), subtree_id_(std::move(subtree_id))
  {
  }
  NodeType type() const override { return NodeType::SUBTREE; }
  const std::string& subtreeID() const { return subtree_id_; }
  /// The blackboard the subtree's nodes use.
  const Blackboard::Ptr& subtreeBlackboard() const { return subtree_blackboard_; }
  void setSubtreeBlackboard(Blackboard::Ptr bb) { subtree_blackboard_ = std::move(bb); }
  /// The attributes of the <SubTree> element (port remapping), as written.
  PortsRemapping remapping;

protected:
  NodeStatus tick() override;

private:
  std::string subtree_id_;
  Blackboard::Ptr subtree_blackboard_;
};

//----------------------------------------------------------------------------------- actions
class AlwaysSuccessNode : public SyncActionNode
{
public:
  using SyncActionNode::SyncActionNode;

protected:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

class AlwaysFailureNode : public SyncActionNode
{
public:
  using SyncActionNode::SyncActionNode;

protected:
  NodeStatus tick() override { return NodeStatus::FAILURE; }
};

/// Script(code): runs the script; SUCCESS. Parsed at load.
class ScriptNode : public SyncActionNode
{
public:
  ScriptNode(const std::string& name, const NodeConfig& config);
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;

private:
  void loadScript();
  std::string source_;
  Script script_;
};

/// ScriptCondition(code): SUCCESS when the script evaluates to true, else FAILURE.
class ScriptConditionNode : public ConditionNode
{
public:
  ScriptConditionNode(const std::string& name, const NodeConfig& config);
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;

private:
  void loadScript();
  std::string source_;
  Script script_;
};

/// SetBlackboard(value, output_key): writes `value` (a literal or a {key} to copy) into the
/// entry named by output_key.
class SetBlackboardNode : public SyncActionNode
{
public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;
};

/// UnsetBlackboard(key): removes the entry.
class UnsetBlackboardNode : public SyncActionNode
{
public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;
};

/// Sleep(msec): RUNNING for msec of the tree's clock, then SUCCESS.
class SleepNode : public StatefulActionNode
{
public:
  using StatefulActionNode::StatefulActionNode;
  ~SleepNode() override;
  static PortsList providedPorts();
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override;

private:
  uint64_t timer_id_ = 0;
  bool timer_waiting_ = false;
};

}  // namespace adaptive_bt
