#pragma once

#include <array>
#include <charconv>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "adaptive_bt/core/basic_types.h"
#include "adaptive_bt/core/blackboard.h"
#include "adaptive_bt/core/clock.h"
#include "adaptive_bt/core/expected.h"
#include "adaptive_bt/core/ports.h"
#include "adaptive_bt/core/script.h"

namespace adaptive_bt
{
class TreeNode;

/// Receives every status change of every node of a tree. Attached only when wanted (loggers,
/// monitors), so a tree without an observer pays one pointer test per status change.
class StatusObserver
{
public:
  virtual ~StatusObserver() = default;
  virtual void onStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus current) = 0;
};

/// State shared by all nodes of one tree.
struct TreeContext
{
  explicit TreeContext(const Clock* c) : clock(c), timers(c) {}
  const Clock* clock;
  TimerQueue timers;
  StatusObserver* observer = nullptr;
  /// Set by emitWakeUpSignal(); consumed by Tree::tickOnce() to tick again at once.
  bool wake_up = false;
  /// The node that called emitWakeUpSignal() last, named when tickOnce() spends its
  /// wake-up budget (Tree::setWakeUpBudget()).
  const TreeNode* wake_up_requester = nullptr;
};

/// Order of the pre-condition attributes, as BehaviorTree.CPP evaluates them.
enum class PreCond : uint8_t
{
  FAILURE_IF = 0,  // _failureIf
  SUCCESS_IF,      // _successIf
  SKIP_IF,         // _skipIf
  WHILE_TRUE,      // _while
  COUNT_
};

enum class PostCond : uint8_t
{
  ON_HALTED = 0,  // _onHalted
  ON_FAILURE,     // _onFailure
  ON_SUCCESS,     // _onSuccess
  ALWAYS,         // _post
  COUNT_
};

const char* toStr(PreCond c);
const char* toStr(PostCond c);

/// Port name -> text as written in XML (a literal or a "{key}" reference).
using PortsRemapping = std::vector<std::pair<std::string, std::string>>;

inline const std::string* findRemap(const PortsRemapping& remap, StringView port)
{
  for (const auto& kv : remap)
    if (kv.first == port)
      return &kv.second;
  return nullptr;
}

struct NodeManifest;

/// Everything a node receives at construction.
struct NodeConfig
{
  Blackboard::Ptr blackboard;
  const ScriptingEnums* enums = nullptr;
  PortsRemapping input_ports;
  PortsRemapping output_ports;
  std::array<std::string, size_t(PreCond::COUNT_)> pre_conditions;
  std::array<std::string, size_t(PostCond::COUNT_)> post_conditions;
  const NodeManifest* manifest = nullptr;
  TreeContext* context = nullptr;
  uint16_t uid = 0;
  /// "Main/Sequence::3/A::5": where the node sits; shown in errors and logs.
  std::string path;
  /// Where the node was declared, for error messages: the file (shared by every node read
  /// from it; null when the tree was not read from XML) and the line.
  std::shared_ptr<const std::string> file;
  int line = 0;

  /// The file the node was declared in, or "" when unknown.
  const std::string& fileName() const
  {
    static const std::string none;
    return file ? *file : none;
  }
};

/// Base of every node. The tick and halt rules are those of BehaviorTree.CPP 4.10.
///
/// Lifecycle (non-virtual interface): the tree calls executeTick(), which evaluates the
/// _failureIf/_successIf/_skipIf/_while attributes, calls the node's tick(), runs the
/// _onSuccess/_onFailure/_post scripts and records the status; a parent stops a RUNNING child
/// with haltNode(), which calls halt() then the _onHalted script.
///
/// Threading: all methods run on the thread that ticks the tree; none may block.
class TreeNode
{
public:
  /// Builders receive the configuration by const reference (NodeBuilder): the first form
  /// copies it once into the node, the second takes it over.
  TreeNode(const std::string& name, const NodeConfig& config);
  TreeNode(std::string&& name, NodeConfig&& config);
  virtual ~TreeNode();
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  /// Ticks the node with its pre/post-condition scripts. A SKIPPED result leaves the status IDLE.
  virtual NodeStatus executeTick();

  /// Halts the node (halt()) then runs its _onHalted script.
  void haltNode();

  NodeStatus status() const { return status_; }
  /// Sets the status to IDLE (the only way to do so).
  void resetStatus();

  const std::string& name() const { return name_; }
  const std::string& registrationName() const;
  const std::string& fullPath() const { return config_.path; }
  uint16_t UID() const { return config_.uid; }
  virtual NodeType type() const = 0;

  const NodeConfig& config() const { return config_; }
  NodeConfig& config() { return config_; }

  /// Reads an input port: a literal is parsed into T, a "{key}" is read from the blackboard
  /// (and parsed when the entry holds text). The error names the port and what went wrong.
  template <typename T>
  Expected<T> getInput(StringView port) const;
  template <typename T>
  Result getInput(StringView port, T& destination) const
  {
    auto res = getInput<T>(port);
    if (!res)
      return Result::failure(res.error());
    destination = res.value();
    return {};
  }

  /// Writes an output port; its value in XML must be a "{key}" reference (or "{=}").
  template <typename T>
  Result setOutput(StringView port, const T& value);

  /// "{key}" -> "key"; "{=}" -> the port's own name; a literal -> nothing.
  static std::optional<StringView> getRemappedKey(StringView port_name, StringView remapped_port);

  /// True in a tree: control nodes then yield after a synchronous child (see Tree::tickOnce()).
  bool requiresWakeUp() const { return config_.context != nullptr; }
  /// Asks Tree::tickOnce() to tick the root again immediately (within its wake-up budget).
  void emitWakeUpSignal()
  {
    if (config_.context)
    {
      config_.context->wake_up = true;
      config_.context->wake_up_requester = this;
    }
  }
  /// The tree's timer queue and clock (nullptr outside a tree).
  TimerQueue* timers() const { return config_.context ? &config_.context->timers : nullptr; }
  const Clock* clock() const { return config_.context ? config_.context->clock : nullptr; }

  ScriptEnvironment scriptEnvironment() const { return { config_.blackboard.get(), config_.enums }; }

protected:
  /// The node's own behaviour. Must not return IDLE; must not block.
  virtual NodeStatus tick() = 0;
  /// Stops a RUNNING node and releases what it holds. Must leave the status IDLE.
  virtual void halt() = 0;

  /// Records a status; IDLE is not allowed (use resetStatus()).
  void setStatus(NodeStatus new_status)
  {
    if (new_status == NodeStatus::IDLE)
      throwSetIdle();
    const NodeStatus prev = status_;
    status_ = new_status;
    if (prev != new_status && config_.context && config_.context->observer)
      config_.context->observer->onStatusChange(*this, prev, new_status);
  }

private:
  struct ConditionScripts;
  [[noreturn]] void throwSetIdle() const;
  void compileConditionScripts();
  NodeStatus executeTickWithScripts();
  bool checkPreConditions(NodeStatus& result);
  void checkPostConditions(NodeStatus status);
  template <typename T>
  T parseLiteral(StringView text) const;

  std::string name_;
  NodeConfig config_;
  NodeStatus status_ = NodeStatus::IDLE;
  std::unique_ptr<ConditionScripts> scripts_;
};

/// Thrown out of Tree::tick*() when a node's tick threw: names the node, keeps the cause.
/// what() is "in node 'PATH' (ID): CAUSE"; the parts are kept apart for a caller that reports
/// them in fields of its own (the executor's result and events). Built only when a tick throws.
class NodeExecutionError : public RuntimeError
{
public:
  NodeExecutionError(const TreeNode& node, const std::string& cause)
      : RuntimeError("in node '" + node.fullPath() + "' (" + node.registrationName() + "): " + cause),
        node_name_(node.name()),
        node_path_(node.fullPath()),
        node_id_(node.registrationName()),
        cause_(cause)
  {
  }
  /// The node's name in the tree (its `name` attribute, or its ID when it has none).
  const std::string& nodeName() const { return node_name_; }
  /// Where it sits (TreeNode::fullPath()).
  const std::string& nodePath() const { return node_path_; }
  /// Its registration ID ("adaptive_bt.MoveArmToJoints").
  const std::string& nodeId() const { return node_id_; }
  /// What the node threw, without the node's name.
  const std::string& cause() const { return cause_; }

private:
  std::string node_name_;
  std::string node_path_;
  std::string node_id_;
  std::string cause_;
};

//----------------------------------------------------------------------------------------------
template <typename T>
T TreeNode::parseLiteral(StringView text) const
{
  if constexpr (std::is_enum_v<T> && !std::is_same_v<T, NodeStatus>)
  {
    if (config_.enums)
    {
      auto it = config_.enums->find(std::string(trim(text)));
      if (it != config_.enums->end())
        return static_cast<T>(it->second);
    }
    int value = 0;
    const StringView t = trim(text);
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec == std::errc() && ptr == t.data() + t.size())
      return static_cast<T>(value);
    return convertFromString<T>(text);
  }
  else
  {
    return convertFromString<T>(text);
  }
}

template <typename T>
Expected<T> TreeNode::getInput(StringView port) const
{
  const std::string* text = findRemap(config_.input_ports, port);
  if (!text)
    return Expected<T>::failure("getInput() of node '" + config_.path + "': port [" + std::string(port) +
                                "] has no value (not set in XML and no default)");
  try
  {
    const auto key = getRemappedKey(port, *text);
    if (!key)
    {
      if constexpr (std::is_same_v<T, Any>)
        return Any(*text);
      else
        return parseLiteral<T>(*text);
    }
    const Blackboard::Entry* entry = config_.blackboard ? config_.blackboard->getEntry(*key) : nullptr;
    if (entry && !entry->value.empty())
    {
      if constexpr (std::is_same_v<T, Any>)
        return entry->value;
      else if constexpr (!std::is_same_v<T, std::string>)
      {
        if (entry->value.isString())
          return parseLiteral<T>(entry->value.rawString());
      }
      if constexpr (!std::is_same_v<T, Any>)
        return entry->value.cast<T>();
    }
    return Expected<T>::failure("getInput() of node '" + config_.path + "': port [" + std::string(port) +
                                "] refers to blackboard entry [" + std::string(*key) +
                                (entry ? "], which is empty" : "], which does not exist"));
  }
  catch (const std::exception& ex)
  {
    return Expected<T>::failure("getInput() of node '" + config_.path + "', port [" + std::string(port) +
                                "]: " + ex.what());
  }
}

template <typename T>
Result TreeNode::setOutput(StringView port, const T& value)
{
  const std::string* text = findRemap(config_.output_ports, port);
  if (!text)
    return Result::failure("setOutput() of node '" + config_.path + "': [" + std::string(port) +
                           "] is not an output port of this node, or it is not connected in XML");
  if (!config_.blackboard)
    return Result::failure("setOutput() of node '" + config_.path + "': no blackboard");
  const auto key = getRemappedKey(port, *text);
  if (!key)
    return Result::failure("setOutput() of node '" + config_.path + "', port [" + std::string(port) +
                           "]: the value in XML must be a blackboard reference such as {key}, found '" + *text + "'");
  try
  {
    config_.blackboard->set(*key, value);
  }
  catch (const std::exception& ex)
  {
    return Result::failure("setOutput() of node '" + config_.path + "', port [" + std::string(port) +
                           "]: " + ex.what());
  }
  return {};
}

//----------------------------------------------------------------------------------------------
/// A node with children; halting it halts every RUNNING child, first to last.
class ControlNode : public TreeNode
{
public:
  using TreeNode::TreeNode;
  NodeType type() const final { return NodeType::CONTROL; }

  void addChild(TreeNode* child) { children_nodes_.push_back(child); }
  void reserveChildren(size_t count) { children_nodes_.reserve(count); }
  size_t childrenCount() const { return children_nodes_.size(); }
  const std::vector<TreeNode*>& children() const { return children_nodes_; }
  TreeNode* child(size_t i) const { return children_nodes_[i]; }

protected:
  void halt() override
  {
    resetChildren();
    resetStatus();
  }
  /// Halts child i if RUNNING, then sets it IDLE.
  void haltChild(size_t i);
  /// haltChild() on every child, first to last.
  void haltChildren();
  void resetChildren() { haltChildren(); }

  std::vector<TreeNode*> children_nodes_;
};

/// A node with exactly one child.
class DecoratorNode : public TreeNode
{
public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::DECORATOR; }

  void setChild(TreeNode* child) { child_node_ = child; }
  TreeNode* child() const { return child_node_; }

  /// After the tick, a completed child is set back to IDLE (as in BT.CPP).
  NodeStatus executeTick() override;

protected:
  void halt() override
  {
    resetChild();
    resetStatus();
  }
  /// Halts the child if RUNNING, then sets it IDLE.
  void resetChild();
  void haltChild() { resetChild(); }

  TreeNode* child_node_ = nullptr;
};

class LeafNode : public TreeNode
{
public:
  using TreeNode::TreeNode;
};

class ActionNodeBase : public LeafNode
{
public:
  using LeafNode::LeafNode;
  NodeType type() const final { return NodeType::ACTION; }
};

/// An action that completes within its tick: SUCCESS or FAILURE, never RUNNING.
class SyncActionNode : public ActionNodeBase
{
public:
  using ActionNodeBase::ActionNodeBase;
  NodeStatus executeTick() override;

protected:
  void halt() final { resetStatus(); }
};

/// A synchronous check: SUCCESS or FAILURE.
class ConditionNode : public LeafNode
{
public:
  using LeafNode::LeafNode;
  NodeType type() const final { return NodeType::CONDITION; }

protected:
  void halt() final { resetStatus(); }
};

/// An asynchronous action split into onStart() (first tick), onRunning() (later ticks while
/// RUNNING) and onHalted() (when a parent halts it while RUNNING). None may block: start the
/// work, return RUNNING, and poll it in onRunning().
class StatefulActionNode : public ActionNodeBase
{
public:
  using ActionNodeBase::ActionNodeBase;

  /// Called on the first tick. Return RUNNING to be called again through onRunning().
  virtual NodeStatus onStart() = 0;
  /// Called on each later tick while RUNNING.
  virtual NodeStatus onRunning() = 0;
  /// Called when halted while RUNNING: cancel what onStart() began.
  virtual void onHalted() = 0;

  bool isHaltRequested() const { return halt_requested_; }

protected:
  NodeStatus tick() final;
  void halt() final;

private:
  bool halt_requested_ = false;
};

}  // namespace adaptive_bt
