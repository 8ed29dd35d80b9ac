#include "adaptive_bt/core/builtin_nodes.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "adaptive_bt/core/factory.h"

namespace adaptive_bt
{
namespace
{
[[noreturn]] void throwChildIdle(const TreeNode& node)
{
  throw LogicError("node '" + node.fullPath() + "': a child returned IDLE");
}

template <typename T>
T requireInput(const TreeNode& node, StringView port)
{
  auto res = node.getInput<T>(port);
  if (!res)
    throw RuntimeError(res.error());
  return res.value();
}

TimerQueue& requireTimers(const TreeNode& node)
{
  TimerQueue* t = node.timers();
  if (!t)
    throw LogicError("node '" + node.fullPath() + "' (" + node.registrationName() +
                     ") needs the timer queue of a tree; create it through a NodeFactory");
  return *t;
}
}  // namespace

//------------------------------------------------------------------------------ SequenceNode
NodeStatus SequenceNode::tick()
{
  const size_t children_count = children_nodes_.size();
  if (!isStatusActive(status()))
    skipped_count_ = 0;
  setStatus(NodeStatus::RUNNING);

  while (current_child_idx_ < children_count)
  {
    TreeNode* current = children_nodes_[current_child_idx_];
    const NodeStatus prev_status = current->status();
    const NodeStatus child_status = current->executeTick();
    switch (child_status)
    {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        resetChildren();
        current_child_idx_ = 0;
        return child_status;
      case NodeStatus::SUCCESS:
        current_child_idx_++;
        if (asynch_ && requiresWakeUp() && prev_status == NodeStatus::IDLE && current_child_idx_ < children_count)
        {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::SKIPPED:
        current_child_idx_++;
        skipped_count_++;
        break;
      case NodeStatus::IDLE:
        throwChildIdle(*this);
    }
  }
  const bool all_skipped = (skipped_count_ == children_count);
  if (current_child_idx_ == children_count)
  {
    resetChildren();
    current_child_idx_ = 0;
    skipped_count_ = 0;
  }
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

void SequenceNode::halt()
{
  current_child_idx_ = 0;
  skipped_count_ = 0;
  ControlNode::halt();
}

//-------------------------------------------------------------------- SequenceWithMemoryNode
NodeStatus SequenceWithMemoryNode::tick()
{
  const size_t children_count = children_nodes_.size();
  if (!isStatusActive(status()))
    skipped_count_ = 0;
  setStatus(NodeStatus::RUNNING);

  while (current_child_idx_ < children_count)
  {
    TreeNode* current = children_nodes_[current_child_idx_];
    const NodeStatus prev_status = current->status();
    const NodeStatus child_status = current->executeTick();
    switch (child_status)
    {
      case NodeStatus::RUNNING:
        return child_status;
      case NodeStatus::FAILURE:
        // The index is kept: the next tick resumes at the child that failed.
        for (size_t i = current_child_idx_; i < children_count; ++i)
          haltChild(i);
        return child_status;
      case NodeStatus::SUCCESS:
        current_child_idx_++;
        if (requiresWakeUp() && prev_status == NodeStatus::IDLE && current_child_idx_ < children_count)
        {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::SKIPPED:
        current_child_idx_++;
        skipped_count_++;
        break;
      case NodeStatus::IDLE:
        throwChildIdle(*this);
    }
  }
  const bool all_skipped = (skipped_count_ == children_count);
  if (current_child_idx_ == children_count)
  {
    resetChildren();
    current_child_idx_ = 0;
    skipped_count_ = 0;
  }
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

void SequenceWithMemoryNode::halt()
{
  // As in BT.CPP, a halt does not rewind the index: memory survives a preemption.
  ControlNode::halt();
}

//---------------------------------------------------------------------- ReactiveSequenceNode
NodeStatus ReactiveSequenceNode::tick()
{
  bool all_skipped = true;
  setStatus(NodeStatus::RUNNING);

  const size_t n = children_nodes_.size();
  for (size_t index = 0; index < n; ++index)
  {
    const NodeStatus child_status = children_nodes_[index]->executeTick();
    all_skipped &= (child_status == NodeStatus::SKIPPED);
    switch (child_status)
    {
      case NodeStatus::RUNNING:
        for (size_t i = 0; i < n; ++i)
          if (i != index)
            haltChild(i);
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        resetChildren();
        return NodeStatus::FAILURE;
      case NodeStatus::SUCCESS:
        break;
      case NodeStatus::SKIPPED:
        haltChild(index);
        break;
      case NodeStatus::IDLE:
        throwChildIdle(*this);
    }
  }
  resetChildren();
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

//------------------------------------------------------------------------------ FallbackNode
NodeStatus FallbackNode::tick()
{
  const size_t children_count = children_nodes_.size();
  if (!isStatusActive(status()))
    skipped_count_ = 0;
  setStatus(NodeStatus::RUNNING);

  while (current_child_idx_ < children_count)
  {
    TreeNode* current = children_nodes_[current_child_idx_];
    const NodeStatus prev_status = current->status();
    const NodeStatus child_status = current->executeTick();
    switch (child_status)
    {
      case NodeStatus::RUNNING:
        return child_status;
      case NodeStatus::SUCCESS:
        resetChildren();
        current_child_idx_ = 0;
        return child_status;
      case NodeStatus::FAILURE:
        current_child_idx_++;
        if (asynch_ && requiresWakeUp() && prev_status == NodeStatus::IDLE && current_child_idx_ < children_count)
        {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::SKIPPED:
        current_child_idx_++;
        skipped_count_++;
        break;
      case NodeStatus::IDLE:
        throwChildIdle(*this);
    }
  }
  const bool all_skipped = (skipped_count_ == children_count);
  if (current_child_idx_ == children_count)
  {
    resetChildren();
    current_child_idx_ = 0;
    skipped_count_ = 0;
  }
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
}

void FallbackNode::halt()
{
  current_child_idx_ = 0;
  skipped_count_ = 0;
  ControlNode::halt();
}

//---------------------------------------------------------------------- ReactiveFallbackNode
NodeStatus ReactiveFallbackNode::tick()
{
  bool all_skipped = true;
  setStatus(NodeStatus::RUNNING);

  const size_t n = children_nodes_.size();
  for (size_t index = 0; index < n; ++index)
  {
    const NodeStatus child_status = children_nodes_[index]->executeTick();
    all_skipped &= (child_status == NodeStatus::SKIPPED);
    switch (child_status)
    {
      case NodeStatus::RUNNING:
        for (size_t i = 0; i < n; ++i)
          if (i != index)
            haltChild(i);
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        break;
      case NodeStatus::SUCCESS:
        resetChildren();
        return NodeStatus::SUCCESS;
      case NodeStatus::SKIPPED:
        haltChild(index);
        break;
      case NodeStatus::IDLE:
        throwChildIdle(*this);
    }
  }
  resetChildren();
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
}

//------------------------------------------------------------------------------ ParallelNode
PortsList ParallelNode::providedPorts()
{
  return { InputPort<int>("success_count", -1, "number of children that must succeed (-1 = all)"),
           InputPort<int>("failure_count", 1, "number of children whose failure fails the node (-1 = all)") };
}

size_t ParallelNode::threshold(int value) const
{
  if (value < 0)
    return size_t(std::max(int(children_nodes_.size()) + value + 1, 0));
  return size_t(value);
}

void ParallelNode::clear()
{
  completed_list_.clear();
  success_count_ = 0;
  failure_count_ = 0;
}

NodeStatus ParallelNode::tick()
{
  const int success_threshold = requireInput<int>(*this, "success_count");
  const int failure_threshold = requireInput<int>(*this, "failure_count");
  const size_t children_count = children_nodes_.size();
  const size_t required_success = threshold(success_threshold);
  const size_t required_failure = threshold(failure_threshold);
  if (children_count < required_success)
    throw LogicError("Parallel: success_count " + std::to_string(required_success) + " exceeds the " +
                     std::to_string(children_count) + " children; it can never succeed");
  if (children_count < required_failure)
    throw LogicError("Parallel: failure_count " + std::to_string(required_failure) + " exceeds the " +
                     std::to_string(children_count) + " children; it can never fail");

  setStatus(NodeStatus::RUNNING);
  size_t skipped_count = 0;
  for (size_t i = 0; i < children_count; ++i)
  {
    if (completed_list_.count(i) == 0)
    {
      const NodeStatus child_status = children_nodes_[i]->executeTick();
      switch (child_status)
      {
        case NodeStatus::SKIPPED:
          skipped_count++;
          break;
        case NodeStatus::SUCCESS:
          completed_list_.insert(i);
          success_count_++;
          break;
        case NodeStatus::FAILURE:
          completed_list_.insert(i);
          failure_count_++;
          break;
        case NodeStatus::RUNNING:
          break;
        case NodeStatus::IDLE:
          throwChildIdle(*this);
      }
    }
    // Checked after every child, so the first decisive result halts the rest at once.
    if (success_count_ >= required_success ||
        (success_threshold < 0 && (success_count_ + skipped_count) >= required_success))
    {
      clear();
      resetChildren();
      return NodeStatus::SUCCESS;
    }
    if ((children_count - failure_count_) < required_success || failure_count_ == required_failure)
    {
      clear();
      resetChildren();
      return NodeStatus::FAILURE;
    }
  }
  return skipped_count == children_count ? NodeStatus::SKIPPED : NodeStatus::RUNNING;
}

void ParallelNode::halt()
{
  clear();
  ControlNode::halt();
}

//--------------------------------------------------------------------------- ParallelAllNode
PortsList ParallelAllNode::providedPorts()
{
  return { InputPort<int>("max_failures", 1, "failures at which the node fails (-1 = all children)") };
}

NodeStatus ParallelAllNode::tick()
{
  const int max_failures = requireInput<int>(*this, "max_failures");
  const size_t children_count = children_nodes_.size();
  const size_t failure_threshold =
      max_failures < 0 ? size_t(std::max(int(children_count) + max_failures + 1, 0)) : size_t(max_failures);
  if (children_count < failure_threshold)
    throw LogicError("ParallelAll: max_failures exceeds the number of children; it can never fail");

  setStatus(NodeStatus::RUNNING);
  size_t skipped_count = 0;
  for (size_t index = 0; index < children_count; ++index)
  {
    if (completed_list_.count(index) != 0)
      continue;
    const NodeStatus child_status = children_nodes_[index]->executeTick();
    switch (child_status)
    {
      case NodeStatus::SUCCESS:
        completed_list_.insert(index);
        break;
      case NodeStatus::FAILURE:
        completed_list_.insert(index);
        failure_count_++;
        break;
      case NodeStatus::RUNNING:
        break;
      case NodeStatus::SKIPPED:
        skipped_count++;
        break;
      case NodeStatus::IDLE:
        throwChildIdle(*this);
    }
  }
  if (skipped_count == children_count)
    return NodeStatus::SKIPPED;
  if (skipped_count + completed_list_.size() >= children_count)
  {
    haltChildren();
    completed_list_.clear();
    const NodeStatus status = failure_count_ >= failure_threshold ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
    failure_count_ = 0;
    return status;
  }
  return NodeStatus::RUNNING;
}

void ParallelAllNode::halt()
{
  completed_list_.clear();
  failure_count_ = 0;
  ControlNode::halt();
}

//---------------------------------------------------------------------------- IfThenElseNode
NodeStatus IfThenElseNode::tick()
{
  const size_t children_count = children_nodes_.size();
  if (children_count != 2 && children_count != 3)
    throw LogicError("IfThenElse must have 2 or 3 children");
  setStatus(NodeStatus::RUNNING);

  if (child_idx_ == 0)
  {
    const NodeStatus condition_status = children_nodes_[0]->executeTick();
    if (condition_status == NodeStatus::RUNNING)
      return condition_status;
    if (condition_status == NodeStatus::SUCCESS)
      child_idx_ = 1;
    else if (condition_status == NodeStatus::FAILURE)
    {
      if (children_count == 3)
        child_idx_ = 2;
      else
        return condition_status;
    }
  }
  if (child_idx_ > 0)
  {
    const NodeStatus status = children_nodes_[child_idx_]->executeTick();
    if (status == NodeStatus::RUNNING)
      return NodeStatus::RUNNING;
    resetChildren();
    child_idx_ = 0;
    return status;
  }
  throw LogicError("IfThenElse: the condition child returned " + std::string(toStr(NodeStatus::SKIPPED)) +
                   "; it must return SUCCESS, FAILURE or RUNNING");
}

void IfThenElseNode::halt()
{
  child_idx_ = 0;
  ControlNode::halt();
}

//--------------------------------------------------------------------------- WhileDoElseNode
NodeStatus WhileDoElseNode::tick()
{
  const size_t children_count = children_nodes_.size();
  if (children_count != 2 && children_count != 3)
    throw LogicError("WhileDoElse must have 2 or 3 children");
  setStatus(NodeStatus::RUNNING);

  const NodeStatus condition_status = children_nodes_[0]->executeTick();
  if (condition_status == NodeStatus::RUNNING)
    return condition_status;

  NodeStatus status = NodeStatus::IDLE;
  if (condition_status == NodeStatus::SUCCESS)
  {
    if (children_count == 3)
      haltChild(2);
    status = children_nodes_[1]->executeTick();
  }
  else if (condition_status == NodeStatus::FAILURE)
  {
    if (children_count == 3)
    {
      haltChild(1);
      status = children_nodes_[2]->executeTick();
    }
    else
    {
      status = NodeStatus::FAILURE;
    }
  }
  if (status == NodeStatus::RUNNING)
    return NodeStatus::RUNNING;
  resetChildren();
  if (status == NodeStatus::IDLE)
    throw LogicError("WhileDoElse: the condition child returned SKIPPED; it must return SUCCESS, FAILURE or RUNNING");
  return status;
}

//---------------------------------------------------------------------------- SwitchNodeBase
namespace
{
bool toInt(const std::string& str, const ScriptingEnums* enums, int& out)
{
  if (enums)
  {
    auto it = enums->find(str);
    if (it != enums->end())
    {
      out = it->second;
      return true;
    }
  }
  auto [ptr, ec] = std::from_chars(str.data(), str.data() + str.size(), out);
  return ec == std::errc() && ptr == str.data() + str.size();
}

bool toReal(const std::string& str, double& out)
{
  auto [ptr, ec] = std::from_chars(str.data(), str.data() + str.size(), out);
  return ec == std::errc() && ptr == str.data() + str.size();
}

/// Equal as text, as integers (enum names allowed) or as reals within float epsilon.
bool switchCaseMatches(const std::string& a, const std::string& b, const ScriptingEnums* enums)
{
  if (a == b)
    return true;
  int ai = 0, bi = 0;
  if (toInt(a, enums, ai) && toInt(b, enums, bi) && ai == bi)
    return true;
  double ad = 0, bd = 0;
  return toReal(a, ad) && toReal(b, bd) &&
         std::abs(ad - bd) <= static_cast<double>(std::numeric_limits<float>::epsilon());
}
}  // namespace

SwitchNodeBase::SwitchNodeBase(const std::string& name, const NodeConfig& config, size_t num_cases)
    : ControlNode(name, config), num_cases_(num_cases)
{
  for (size_t i = 1; i <= num_cases; ++i)
    case_keys_.push_back("case_" + std::to_string(i));
}

PortsList SwitchNodeBase::makePorts(size_t num_cases)
{
  PortsList ports { InputPort<std::string>("variable", "the value compared with each case") };
  for (size_t i = 1; i <= num_cases; ++i)
    ports.push_back(InputPort<std::string>("case_" + std::to_string(i), "a value of `variable`"));
  return ports;
}

NodeStatus SwitchNodeBase::tick()
{
  if (childrenCount() != num_cases_ + 1)
    throw LogicError("Switch" + std::to_string(num_cases_) + " needs " + std::to_string(num_cases_ + 1) +
                     " children (one per case plus the default)");
  int match_index = int(num_cases_);
  std::string variable;
  if (getInput<std::string>("variable", variable))
  {
    for (size_t index = 0; index < num_cases_; ++index)
    {
      std::string value;
      if (getInput<std::string>(case_keys_[index], value) && switchCaseMatches(variable, value, config().enums))
      {
        match_index = int(index);
        break;
      }
    }
  }
  if (running_child_ != -1 && running_child_ != match_index)
    haltChild(size_t(running_child_));

  const NodeStatus ret = children_nodes_[size_t(match_index)]->executeTick();
  if (ret == NodeStatus::SKIPPED)
  {
    running_child_ = -1;
    return NodeStatus::SKIPPED;
  }
  if (ret == NodeStatus::RUNNING)
  {
    running_child_ = match_index;
  }
  else
  {
    resetChildren();
    running_child_ = -1;
  }
  return ret;
}

void SwitchNodeBase::halt()
{
  running_child_ = -1;
  ControlNode::halt();
}

//-------------------------------------------------------------------------------- decorators
NodeStatus InverterNode::tick()
{
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_node_->executeTick();
  switch (child_status)
  {
    case NodeStatus::SUCCESS:
      resetChild();
      return NodeStatus::FAILURE;
    case NodeStatus::FAILURE:
      resetChild();
      return NodeStatus::SUCCESS;
    case NodeStatus::RUNNING:
    case NodeStatus::SKIPPED:
      return child_status;
    case NodeStatus::IDLE:
      break;
  }
  throwChildIdle(*this);
}

NodeStatus ForceSuccessNode::tick()
{
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_node_->executeTick();
  if (isStatusCompleted(child_status))
  {
    resetChild();
    return NodeStatus::SUCCESS;
  }
  return child_status;
}

NodeStatus ForceFailureNode::tick()
{
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_node_->executeTick();
  if (isStatusCompleted(child_status))
  {
    resetChild();
    return NodeStatus::FAILURE;
  }
  return child_status;
}

PortsList RetryNode::providedPorts()
{
  return { InputPort<int>("num_attempts", "how many times the child may fail before this node fails (-1 = forever)") };
}

NodeStatus RetryNode::tick()
{
  int max_attempts = requireInput<int>(*this, "num_attempts");
  bool do_loop = try_count_ < max_attempts || max_attempts == -1;
  setStatus(NodeStatus::RUNNING);

  while (do_loop)
  {
    const NodeStatus prev_status = child_node_->status();
    const NodeStatus child_status = child_node_->executeTick();
    switch (child_status)
    {
      case NodeStatus::SUCCESS:
        try_count_ = 0;
        resetChild();
        return NodeStatus::SUCCESS;
      case NodeStatus::FAILURE:
      {
        try_count_++;
        // The child may have changed num_attempts through the blackboard.
        auto refreshed = getInput<int>("num_attempts");
        if (refreshed)
          max_attempts = refreshed.value();
        do_loop = try_count_ < max_attempts || max_attempts == -1;
        resetChild();
        if (requiresWakeUp() && prev_status == NodeStatus::IDLE && do_loop)
        {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      }
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SKIPPED:
        resetChild();
        return NodeStatus::SKIPPED;
      case NodeStatus::IDLE:
        throwChildIdle(*this);
    }
  }
  try_count_ = 0;
  return NodeStatus::FAILURE;
}

void RetryNode::halt()
{
  try_count_ = 0;
  DecoratorNode::halt();
}

PortsList RepeatNode::providedPorts()
{
  return { InputPort<int>("num_cycles", "how many successes of the child end this node (-1 = forever)") };
}

NodeStatus RepeatNode::tick()
{
  const int num_cycles = requireInput<int>(*this, "num_cycles");
  bool do_loop = repeat_count_ < num_cycles || num_cycles == -1;
  setStatus(NodeStatus::RUNNING);

  while (do_loop)
  {
    const NodeStatus prev_status = child_node_->status();
    const NodeStatus child_status = child_node_->executeTick();
    switch (child_status)
    {
      case NodeStatus::SUCCESS:
        repeat_count_++;
        do_loop = repeat_count_ < num_cycles || num_cycles == -1;
        resetChild();
        if (requiresWakeUp() && prev_status == NodeStatus::IDLE && do_loop)
        {
          emitWakeUpSignal();
          return NodeStatus::RUNNING;
        }
        break;
      case NodeStatus::FAILURE:
        repeat_count_ = 0;
        resetChild();
        return NodeStatus::FAILURE;
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SKIPPED:
        // The counter is kept: a skipped child does not restart the repetition.
        resetChild();
        return NodeStatus::SKIPPED;
      case NodeStatus::IDLE:
        throwChildIdle(*this);
    }
  }
  repeat_count_ = 0;
  return NodeStatus::SUCCESS;
}

void RepeatNode::halt()
{
  repeat_count_ = 0;
  DecoratorNode::halt();
}

NodeStatus KeepRunningUntilFailureNode::tick()
{
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_state = child_node_->executeTick();
  switch (child_state)
  {
    case NodeStatus::FAILURE:
      resetChild();
      return NodeStatus::FAILURE;
    case NodeStatus::SUCCESS:
      resetChild();
      return NodeStatus::RUNNING;
    case NodeStatus::RUNNING:
      return NodeStatus::RUNNING;
    default:
      break;
  }
  return status();
}

PortsList RunOnceNode::providedPorts()
{
  return { InputPort<bool>("then_skip", true,
                           "true: SKIPPED after the first execution; false: repeat the status it returned") };
}

NodeStatus RunOnceNode::tick()
{
  bool skip = true;
  if (auto res = getInput<bool>("then_skip"))
    skip = res.value();
  if (already_ticked_)
    return skip ? NodeStatus::SKIPPED : returned_status_;

  setStatus(NodeStatus::RUNNING);
  const NodeStatus status = child_node_->executeTick();
  if (isStatusCompleted(status))
  {
    already_ticked_ = true;
    returned_status_ = status;
    resetChild();
  }
  return status;
}

PortsList TimeoutNode::providedPorts()
{
  return { InputPort<unsigned>("msec", "after this time (ms) halt the child if it is still running") };
}

TimeoutNode::~TimeoutNode()
{
  cancelTimer();
}

void TimeoutNode::cancelTimer()
{
  if (timer_id_ != 0 && timers())
    timers()->cancel(timer_id_);
  timer_id_ = 0;
}

NodeStatus TimeoutNode::tick()
{
  const unsigned msec = requireInput<unsigned>(*this, "msec");
  if (!timeout_started_)
  {
    timeout_started_ = true;
    setStatus(NodeStatus::RUNNING);
    child_halted_ = false;
    if (msec > 0)
    {
      cancelTimer();
      timer_id_ = requireTimers(*this).add(std::chrono::milliseconds(msec),
                                           [this]()
                                           {
                                             timer_id_ = 0;
                                             if (child()->status() == NodeStatus::RUNNING)
                                             {
                                               child_halted_ = true;
                                               haltChild();
                                               emitWakeUpSignal();
                                             }
                                           });
    }
  }
  if (child_halted_)
  {
    timeout_started_ = false;
    return NodeStatus::FAILURE;
  }
  const NodeStatus child_status = child()->executeTick();
  if (isStatusCompleted(child_status))
  {
    timeout_started_ = false;
    cancelTimer();
    resetChild();
  }
  return child_status;
}

void TimeoutNode::halt()
{
  timeout_started_ = false;
  cancelTimer();
  DecoratorNode::halt();
}

PortsList DelayNode::providedPorts()
{
  return { InputPort<unsigned>("delay_msec", "time (ms) to wait before ticking the child") };
}

DelayNode::~DelayNode()
{
  cancelTimer();
}

void DelayNode::cancelTimer()
{
  if (timer_id_ != 0 && timers())
    timers()->cancel(timer_id_);
  timer_id_ = 0;
}

NodeStatus DelayNode::tick()
{
  const unsigned msec = requireInput<unsigned>(*this, "delay_msec");
  if (!delay_started_)
  {
    delay_complete_ = false;
    delay_started_ = true;
    setStatus(NodeStatus::RUNNING);
    cancelTimer();
    timer_id_ = requireTimers(*this).add(std::chrono::milliseconds(msec),
                                         [this]()
                                         {
                                           timer_id_ = 0;
                                           delay_complete_ = true;
                                           emitWakeUpSignal();
                                         });
  }
  if (delay_complete_)
  {
    const NodeStatus child_status = child()->executeTick();
    if (isStatusCompleted(child_status))
    {
      delay_started_ = false;
      resetChild();
    }
    return child_status;
  }
  return NodeStatus::RUNNING;
}

void DelayNode::halt()
{
  delay_started_ = false;
  cancelTimer();
  DecoratorNode::halt();
}

PreconditionNode::PreconditionNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config)
{
  loadScript();
}

PortsList PreconditionNode::providedPorts()
{
  return { InputPort<std::string>("if", "script: tick the child when it is true"),
           InputPort<NodeStatus>("else", NodeStatus::FAILURE, "status returned when the script is false") };
}

void PreconditionNode::loadScript()
{
  const std::string source = requireInput<std::string>(*this, "if");
  if (source == source_ && !script_.empty())
    return;
  script_ = Script::parse(source);
  source_ = source;
}

NodeStatus PreconditionNode::tick()
{
  loadScript();
  const NodeStatus else_return = requireInput<NodeStatus>(*this, "else");
  // Once the child runs, the condition is not re-checked until the child completes.
  const bool tick_child = children_running_ || (children_running_ = script_.evaluateBool(scriptEnvironment()));
  if (!tick_child)
    return else_return;
  const NodeStatus child_status = child_node_->executeTick();
  if (isStatusCompleted(child_status))
  {
    resetChild();
    children_running_ = false;
  }
  return child_status;
}

NodeStatus SubTreeNode::tick()
{
  if (status() == NodeStatus::IDLE)
    setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_node_->executeTick();
  if (isStatusCompleted(child_status))
    resetChild();
  return child_status;
}

//----------------------------------------------------------------------------------- actions
ScriptNode::ScriptNode(const std::string& name, const NodeConfig& config) : SyncActionNode(name, config)
{
  loadScript();
}

PortsList ScriptNode::providedPorts()
{
  return { InputPort<std::string>("code", "the script to run") };
}

void ScriptNode::loadScript()
{
  const std::string source = requireInput<std::string>(*this, "code");
  if (source == source_ && !script_.empty())
    return;
  script_ = Script::parse(source);
  source_ = source;
}

NodeStatus ScriptNode::tick()
{
  loadScript();
  script_.evaluate(scriptEnvironment());
  return NodeStatus::SUCCESS;
}

ScriptConditionNode::ScriptConditionNode(const std::string& name, const NodeConfig& config)
    : ConditionNode(name, config)
{
  loadScript();
}

PortsList ScriptConditionNode::providedPorts()
{
  return { InputPort<std::string>("code", "a script returning a boolean") };
}

void ScriptConditionNode::loadScript()
{
  const std::string source = requireInput<std::string>(*this, "code");
  if (source == source_ && !script_.empty())
    return;
  script_ = Script::parse(source);
  source_ = source;
}

NodeStatus ScriptConditionNode::tick()
{
  loadScript();
  return script_.evaluateBool(scriptEnvironment()) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

PortsList SetBlackboardNode::providedPorts()
{
  return { InputPort("value", "value written into output_key: a literal, or {key} to copy an entry"),
           BidirectionalPort("output_key", "name of the blackboard entry to write") };
}

NodeStatus SetBlackboardNode::tick()
{
  const std::string output_key = requireInput<std::string>(*this, "output_key");
  const std::string* value_text = findRemap(config().input_ports, "value");
  if (!value_text)
    throw RuntimeError("SetBlackboard: the port [value] is missing");
  Blackboard& bb = *config().blackboard;
  Any out_value;
  Blackboard::Entry* dst = bb.getEntry(output_key);
  StringView src_key;
  if (isBlackboardPointer(*value_text, &src_key))
  {
    const Blackboard::Entry* src = bb.getEntry(src_key);
    if (!src)
      throw RuntimeError("SetBlackboard: the entry [" + std::string(src_key) + "] named by [value] does not exist");
    if (!dst)
      dst = bb.createEntry(output_key, src->info);
    out_value = src->value;
  }
  else
  {
    out_value = Any(*value_text);
  }
  if (out_value.empty())
    return NodeStatus::FAILURE;
  bb.setAny(output_key, out_value);
  return NodeStatus::SUCCESS;
}

PortsList UnsetBlackboardNode::providedPorts()
{
  return { InputPort<std::string>("key", "the entry to remove") };
}

NodeStatus UnsetBlackboardNode::tick()
{
  config().blackboard->unset(requireInput<std::string>(*this, "key"));
  return NodeStatus::SUCCESS;
}

PortsList SleepNode::providedPorts()
{
  return { InputPort<unsigned>("msec", "time to sleep (ms)") };
}

SleepNode::~SleepNode()
{
  if (timer_waiting_ && timers())
    timers()->cancel(timer_id_);
}

NodeStatus SleepNode::onStart()
{
  const unsigned msec = requireInput<unsigned>(*this, "msec");
  if (msec == 0)
    return NodeStatus::SUCCESS;
  setStatus(NodeStatus::RUNNING);
  timer_waiting_ = true;
  timer_id_ = requireTimers(*this).add(std::chrono::milliseconds(msec),
                                       [this]()
                                       {
                                         timer_waiting_ = false;
                                         emitWakeUpSignal();
                                       });
  return NodeStatus::RUNNING;
}

NodeStatus SleepNode::onRunning()
{
  return timer_waiting_ ? NodeStatus::RUNNING : NodeStatus::SUCCESS;
}

void SleepNode::onHalted()
{
  if (timer_waiting_ && timers())
    timers()->cancel(timer_id_);
  timer_waiting_ = false;
}

//------------------------------------------------------------------------------ registration
namespace
{
template <size_t N>
void registerSwitch(NodeFactory& factory)
{
  auto m = makeManifest<SwitchNode<N>>("Switch" + std::to_string(N), "ticks the child whose case matches variable");
  m.min_children = int(N) + 1;
  m.max_children = int(N) + 1;
  factory.registerNodeType<SwitchNode<N>>(m);
}
}  // namespace

void registerBuiltinNodes(NodeFactory& factory)
{
  factory.registerNodeType<SequenceNode>("Sequence", "ticks children in order until one fails");
  factory.registerBuilder(
      makeManifest<SequenceNode>("AsyncSequence", "Sequence that yields after each synchronous child"),
      [](const std::string& name, const NodeConfig& cfg) { return std::make_unique<SequenceNode>(name, cfg, true); });
  factory.registerNodeType<SequenceWithMemoryNode>("SequenceWithMemory", "Sequence that resumes at a failed child");
  factory.registerNodeType<ReactiveSequenceNode>("ReactiveSequence",
                                                 "Sequence that re-checks every child on every tick");
  factory.registerNodeType<FallbackNode>("Fallback", "ticks children in order until one succeeds");
  factory.registerBuilder(
      makeManifest<FallbackNode>("AsyncFallback", "Fallback that yields after each synchronous child"),
      [](const std::string& name, const NodeConfig& cfg) { return std::make_unique<FallbackNode>(name, cfg, true); });
  factory.registerNodeType<ReactiveFallbackNode>("ReactiveFallback",
                                                 "Fallback that re-checks every child on every tick");
  factory.registerNodeType<ParallelNode>("Parallel", "ticks all children; success/failure thresholds");
  factory.registerNodeType<ParallelAllNode>("ParallelAll", "runs all children to completion");
  {
    auto m = makeManifest<IfThenElseNode>("IfThenElse", "if (child 1) then child 2 else child 3");
    m.min_children = 2;
    m.max_children = 3;
    factory.registerNodeType<IfThenElseNode>(m);
  }
  {
    auto m = makeManifest<WhileDoElseNode>("WhileDoElse", "while (child 1) child 2 else child 3, re-checked each tick");
    m.min_children = 2;
    m.max_children = 3;
    factory.registerNodeType<WhileDoElseNode>(m);
  }
  registerSwitch<2>(factory);
  registerSwitch<3>(factory);
  registerSwitch<4>(factory);
  registerSwitch<5>(factory);
  registerSwitch<6>(factory);

  factory.registerNodeType<InverterNode>("Inverter", "SUCCESS <-> FAILURE");
  factory.registerNodeType<ForceSuccessNode>("ForceSuccess", "a completed child gives SUCCESS");
  factory.registerNodeType<ForceFailureNode>("ForceFailure", "a completed child gives FAILURE");
  factory.registerNodeType<RetryNode>("RetryUntilSuccessful", "retries a failing child");
  factory.registerNodeType<RepeatNode>("Repeat", "repeats a successful child");
  factory.registerNodeType<KeepRunningUntilFailureNode>("KeepRunningUntilFailure", "RUNNING until the child fails");
  factory.registerNodeType<RunOnceNode>("RunOnce", "ticks the child to completion once");
  factory.registerNodeType<TimeoutNode>("Timeout", "halts a child running longer than msec");
  factory.registerNodeType<DelayNode>("Delay", "waits delay_msec before ticking the child");
  factory.registerNodeType<PreconditionNode>("Precondition", "ticks the child when a script is true");

  factory.registerNodeType<AlwaysSuccessNode>("AlwaysSuccess", "returns SUCCESS");
  factory.registerNodeType<AlwaysFailureNode>("AlwaysFailure", "returns FAILURE");
  factory.registerNodeType<ScriptNode>("Script", "runs a script");
  factory.registerNodeType<ScriptConditionNode>("ScriptCondition", "SUCCESS when a script is true");
  factory.registerNodeType<SetBlackboardNode>("SetBlackboard", "writes a blackboard entry");
  factory.registerNodeType<UnsetBlackboardNode>("UnsetBlackboard", "removes a blackboard entry");
  factory.registerNodeType<SleepNode>("Sleep", "RUNNING for msec");
}

}  // namespace adaptive_bt
