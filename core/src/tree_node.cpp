#include "adaptive_bt/core/tree_node.h"

#include "adaptive_bt/core/node_manifest.h"

namespace adaptive_bt
{
const char* toStr(PreCond c)
{
  switch (c)
  {
    case PreCond::FAILURE_IF:
      return "_failureIf";
    case PreCond::SUCCESS_IF:
      return "_successIf";
    case PreCond::SKIP_IF:
      return "_skipIf";
    case PreCond::WHILE_TRUE:
      return "_while";
    case PreCond::COUNT_:
      break;
  }
  return "";
}

const char* toStr(PostCond c)
{
  switch (c)
  {
    case PostCond::ON_HALTED:
      return "_onHalted";
    case PostCond::ON_FAILURE:
      return "_onFailure";
    case PostCond::ON_SUCCESS:
      return "_onSuccess";
    case PostCond::ALWAYS:
      return "_post";
    case PostCond::COUNT_:
      break;
  }
  return "";
}

/// Compiled pre/post-condition scripts; allocated only for nodes that have any, so the tick
/// of a node without them is a single pointer test.
struct TreeNode::ConditionScripts
{
  std::array<std::unique_ptr<Script>, size_t(PreCond::COUNT_)> pre;
  std::array<std::unique_ptr<Script>, size_t(PostCond::COUNT_)> post;
};

TreeNode::TreeNode(const std::string& name, const NodeConfig& config) : name_(name), config_(config)
{
  compileConditionScripts();
}

TreeNode::TreeNode(std::string&& name, NodeConfig&& config) : name_(std::move(name)), config_(std::move(config))
{
  compileConditionScripts();
}

void TreeNode::compileConditionScripts()
{
  for (size_t i = 0; i < config_.pre_conditions.size(); ++i)
  {
    if (config_.pre_conditions[i].empty())
      continue;
    if (!scripts_)
      scripts_ = std::make_unique<ConditionScripts>();
    try
    {
      scripts_->pre[i] = std::make_unique<Script>(Script::parse(config_.pre_conditions[i]));
    }
    catch (const std::exception& ex)
    {
      throw RuntimeError(std::string("in attribute ") + toStr(PreCond(i)) + ": " + ex.what());
    }
  }
  for (size_t i = 0; i < config_.post_conditions.size(); ++i)
  {
    if (config_.post_conditions[i].empty())
      continue;
    if (!scripts_)
      scripts_ = std::make_unique<ConditionScripts>();
    try
    {
      scripts_->post[i] = std::make_unique<Script>(Script::parse(config_.post_conditions[i]));
    }
    catch (const std::exception& ex)
    {
      throw RuntimeError(std::string("in attribute ") + toStr(PostCond(i)) + ": " + ex.what());
    }
  }
}

TreeNode::~TreeNode() = default;

const std::string& TreeNode::registrationName() const
{
  static const std::string unknown;
  return config_.manifest ? config_.manifest->registration_id : unknown;
}

void TreeNode::throwSetIdle() const
{
  throw LogicError("node '" + config_.path + "': the status cannot be set to IDLE; use resetStatus()");
}

void TreeNode::resetStatus()
{
  const NodeStatus prev = status_;
  status_ = NodeStatus::IDLE;
  if (prev != NodeStatus::IDLE && config_.context && config_.context->observer)
    config_.context->observer->onStatusChange(*this, prev, NodeStatus::IDLE);
}

NodeStatus TreeNode::executeTick()
{
  NodeStatus new_status;
  try
  {
    if (scripts_)
      return executeTickWithScripts();
    new_status = tick();
  }
  catch (const NodeExecutionError&)
  {
    throw;
  }
  catch (const std::exception& ex)
  {
    throw NodeExecutionError(*this, ex.what());
  }
  if (new_status != NodeStatus::SKIPPED)
    setStatus(new_status);
  return new_status;
}

NodeStatus TreeNode::executeTickWithScripts()
{
  NodeStatus new_status;
  if (!checkPreConditions(new_status))
    new_status = tick();
  if (isStatusCompleted(new_status))
    checkPostConditions(new_status);
  // A skipped node keeps its IDLE status; the parent still sees SKIPPED.
  if (new_status != NodeStatus::SKIPPED)
    setStatus(new_status);
  return new_status;
}

bool TreeNode::checkPreConditions(NodeStatus& result)
{
  const ScriptEnvironment env = scriptEnvironment();
  for (size_t index = 0; index < size_t(PreCond::COUNT_); ++index)
  {
    const auto& script = scripts_->pre[index];
    if (!script)
      continue;
    const PreCond id = PreCond(index);
    // _failureIf, _successIf and _skipIf are checked only when the node is not running yet;
    // _while is checked on every tick and halts a running node when it turns false.
    if (status_ == NodeStatus::IDLE || status_ == NodeStatus::SKIPPED)
    {
      if (script->evaluateBool(env))
      {
        if (id == PreCond::FAILURE_IF)
        {
          result = NodeStatus::FAILURE;
          return true;
        }
        if (id == PreCond::SUCCESS_IF)
        {
          result = NodeStatus::SUCCESS;
          return true;
        }
        if (id == PreCond::SKIP_IF)
        {
          result = NodeStatus::SKIPPED;
          return true;
        }
      }
      else if (id == PreCond::WHILE_TRUE)
      {
        result = NodeStatus::SKIPPED;
        return true;
      }
    }
    else if (status_ == NodeStatus::RUNNING && id == PreCond::WHILE_TRUE)
    {
      if (!script->evaluateBool(env))
      {
        haltNode();
        result = NodeStatus::SKIPPED;
        return true;
      }
    }
  }
  return false;
}

void TreeNode::checkPostConditions(NodeStatus status)
{
  const ScriptEnvironment env = scriptEnvironment();
  const auto run = [&](PostCond c)
  {
    if (const auto& script = scripts_->post[size_t(c)])
      script->evaluate(env);
  };
  if (status == NodeStatus::SUCCESS)
    run(PostCond::ON_SUCCESS);
  else if (status == NodeStatus::FAILURE)
    run(PostCond::ON_FAILURE);
  run(PostCond::ALWAYS);
}

void TreeNode::haltNode()
{
  halt();
  if (scripts_ && scripts_->post[size_t(PostCond::ON_HALTED)])
    scripts_->post[size_t(PostCond::ON_HALTED)]->evaluate(scriptEnvironment());
}

std::optional<StringView> TreeNode::getRemappedKey(StringView port_name, StringView remapped_port)
{
  if (remapped_port == "{=}" || remapped_port == "=")
    return port_name;
  StringView key;
  if (isBlackboardPointer(remapped_port, &key))
    return key;
  return std::nullopt;
}

//----------------------------------------------------------------------------------------------
void ControlNode::haltChild(size_t i)
{
  TreeNode* c = children_nodes_[i];
  if (c->status() == NodeStatus::RUNNING)
    c->haltNode();
  c->resetStatus();
}

void ControlNode::haltChildren()
{
  for (size_t i = 0; i < children_nodes_.size(); ++i)
    haltChild(i);
}

NodeStatus DecoratorNode::executeTick()
{
  const NodeStatus status = TreeNode::executeTick();
  if (child_node_ && isStatusCompleted(child_node_->status()))
    child_node_->resetStatus();
  return status;
}

void DecoratorNode::resetChild()
{
  if (!child_node_)
    return;
  if (child_node_->status() == NodeStatus::RUNNING)
    child_node_->haltNode();
  child_node_->resetStatus();
}

NodeStatus SyncActionNode::executeTick()
{
  const NodeStatus status = ActionNodeBase::executeTick();
  if (status == NodeStatus::RUNNING)
    throw NodeExecutionError(*this, "a synchronous action must never return RUNNING");
  return status;
}

NodeStatus StatefulActionNode::tick()
{
  const NodeStatus prev = status();
  if (prev == NodeStatus::IDLE)
  {
    halt_requested_ = false;
    const NodeStatus s = onStart();
    if (s == NodeStatus::IDLE)
      throw LogicError("onStart() must not return IDLE");
    return s;
  }
  if (prev == NodeStatus::RUNNING)
  {
    const NodeStatus s = onRunning();
    if (s == NodeStatus::IDLE)
      throw LogicError("onRunning() must not return IDLE");
    return s;
  }
  return prev;
}

void StatefulActionNode::halt()
{
  halt_requested_ = true;
  if (status() == NodeStatus::RUNNING)
    onHalted();
  resetStatus();
}

}  // namespace adaptive_bt
