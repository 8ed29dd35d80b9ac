#include "adaptive_bt/core/tree.h"

#include <algorithm>
#include <map>
#include <set>
#include <thread>

#include "adaptive_bt/core/builtin_nodes.h"
#include "adaptive_bt/core/xml_document.h"

namespace adaptive_bt
{
Tree::Tree() = default;
Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(Tree&&) noexcept = default;

Tree::~Tree()
{
  // Halt what is still running so actions release what they hold (goals, timers).
  if (root_ && root_->status() == NodeStatus::RUNNING)
  {
    try
    {
      root_->haltNode();
    }
    catch (...)
    {
      // A destructor must not throw; a failing halt script is ignored at teardown.
    }
  }
}

NodeStatus Tree::tickRoot(TickOption option, std::chrono::milliseconds sleep_time)
{
  if (!root_)
    throw RuntimeError("the tree is empty: nothing to tick");
  TimerQueue& timers = context_->timers;
  NodeStatus status = NodeStatus::IDLE;
  while (status == NodeStatus::IDLE || (option == TickOption::WHILE_RUNNING && status == NodeStatus::RUNNING))
  {
    if (!timers.empty())
      timers.fireDue();
    status = tickRootNode();
    // A node that yielded (or a timer that fired) asked to be ticked again at once. Counted
    // per pass (one pass is one tickOnce()): a tree whose loop never yields for real must
    // not hold the caller, e.g. a safety monitor, inside one tick.
    size_t reticks = 0;
    while (option != TickOption::EXACTLY_ONCE && status == NodeStatus::RUNNING)
    {
      if (!timers.empty())
        timers.fireDue();
      if (!context_->wake_up)
        break;
      if (reticks == wake_up_budget_)
      {
        reportSpentWakeUpBudget();  // the wake-up stays pending for the next tickOnce()
        break;
      }
      ++reticks;
      context_->wake_up = false;
      status = tickRootNode();
    }
    if (isStatusCompleted(status))
      root_->resetStatus();
    if (status == NodeStatus::RUNNING && option == TickOption::WHILE_RUNNING && sleep_time.count() > 0)
      sleep(sleep_time);
  }
  return status;
}

NodeStatus Tree::tickRootNode()
{
  const NodeStatus status = root_->executeTick();
  // The loop above runs again while the status is IDLE: a root breaking the tick contract
  // would hold the caller forever.
  if (status == NodeStatus::IDLE)
    throw LogicError("the root node '" + root_->fullPath() + "' (" + root_->registrationName() +
                     ") returned IDLE; a tick returns RUNNING, SUCCESS, FAILURE or SKIPPED");
  return status;
}

void Tree::reportSpentWakeUpBudget() const
{
  if (!log_sink_)
    return;
  std::string who = "no node";
  if (const TreeNode* node = context_->wake_up_requester)
  {
    who = "node '" + node->fullPath() + "' (" + node->registrationName() + ", declared at " +
          (node->config().fileName().empty() ? std::string("<text>") : node->config().fileName()) + ":" +
          std::to_string(node->config().line) + ")";
  }
  log_sink_(LogLevel::WARNING,
            "tickOnce(): the wake-up budget of " + std::to_string(wake_up_budget_) +
                " immediate re-ticks is spent and " + who +
                " still asks to be ticked again; returning RUNNING, the next tickOnce() continues. A loop whose "
                "child completes at once never yields (e.g. Repeat num_cycles=\"-1\" over a synchronous action); "
                "if the tree is meant to loop this long in one tick, raise Tree::setWakeUpBudget()");
}

void Tree::haltTree()
{
  if (!root_)
    return;
  root_->haltNode();
  // As BT.CPP: halt every node once more, in case a node did not propagate the halt.
  for (const auto& node : nodes_)
    node->haltNode();
  root_->resetStatus();
}

std::vector<TreeNode*> Tree::findNodes(StringView name) const
{
  std::vector<TreeNode*> out;
  for (const auto& n : nodes_)
    if (n->name() == name)
      out.push_back(n.get());
  return out;
}

void Tree::applyVisitor(const std::function<void(TreeNode&)>& visitor) const
{
  // nodes_ is filled parent-first, children in order: a pre-order walk of the tree.
  for (const auto& n : nodes_)
    visitor(*n);
}

void Tree::sleep(Clock::Duration duration)
{
  using std::chrono::steady_clock;
  const auto end = steady_clock::now() + duration;
  TimerQueue& timers = context_->timers;
  while (true)
  {
    const auto now = steady_clock::now();
    if (now >= end)
      break;
    auto wait = end - now;
    if (!timers.empty())
    {
      const auto until_timer = timers.nextDeadline() - context_->clock->now();
      if (until_timer < wait)
        wait = std::max(until_timer, Clock::Duration(0));
    }
    std::this_thread::sleep_for(wait);
    if (!timers.empty())
      timers.fireDue();
  }
  if (!timers.empty())
    timers.fireDue();
}

namespace
{
void writeNode(const TreeNode& node, XmlElement& out, std::map<std::string, XmlElement>& subtrees)
{
  if (node.type() == NodeType::SUBTREE)
  {
    const auto& st = static_cast<const SubTreeNode&>(node);
    out.tag = "SubTree";
    out.attributes.emplace_back("ID", st.subtreeID());
    if (node.name() != st.subtreeID())
      out.attributes.emplace_back("name", node.name());
    if (st.subtreeBlackboard() && st.subtreeBlackboard()->autoRemapping())
      out.attributes.emplace_back("_autoremap", "true");
    for (const auto& kv : st.remapping)
      out.attributes.push_back(kv);
    if (!subtrees.count(st.subtreeID()))
    {
      XmlElement bt;
      bt.tag = "BehaviorTree";
      bt.attributes.emplace_back("ID", st.subtreeID());
      subtrees[st.subtreeID()] = bt;  // placeholder first: a subtree used twice is written once
      XmlElement child;
      writeNode(*st.child(), child, subtrees);
      subtrees[st.subtreeID()].children.push_back(std::move(child));
    }
  }
  else
  {
    out.tag = node.registrationName();
    if (node.name() != node.registrationName())
      out.attributes.emplace_back("name", node.name());
    std::set<std::string> written;
    for (const auto* ports : { &node.config().input_ports, &node.config().output_ports })
      for (const auto& kv : *ports)
        if (written.insert(kv.first).second)
          out.attributes.push_back(kv);
  }
  const NodeConfig& cfg = node.config();
  for (size_t i = 0; i < cfg.pre_conditions.size(); ++i)
    if (!cfg.pre_conditions[i].empty())
      out.attributes.emplace_back(toStr(PreCond(i)), cfg.pre_conditions[i]);
  for (size_t i = 0; i < cfg.post_conditions.size(); ++i)
    if (!cfg.post_conditions[i].empty())
      out.attributes.emplace_back(toStr(PostCond(i)), cfg.post_conditions[i]);

  if (node.type() == NodeType::CONTROL)
  {
    for (const TreeNode* c : static_cast<const ControlNode&>(node).children())
    {
      out.children.emplace_back();
      writeNode(*c, out.children.back(), subtrees);
    }
  }
  else if (node.type() == NodeType::DECORATOR)
  {
    out.children.emplace_back();
    writeNode(*static_cast<const DecoratorNode&>(node).child(), out.children.back(), subtrees);
  }
}
}  // namespace

std::string Tree::toXml() const
{
  XmlElement root;
  root.tag = "root";
  root.attributes.emplace_back("BTCPP_format", "4");
  root.attributes.emplace_back("main_tree_to_execute", main_tree_id_);
  std::map<std::string, XmlElement> subtrees;
  XmlElement main;
  main.tag = "BehaviorTree";
  main.attributes.emplace_back("ID", main_tree_id_);
  if (root_)
  {
    main.children.emplace_back();
    writeNode(*root_, main.children.back(), subtrees);
  }
  root.children.push_back(std::move(main));
  for (auto& kv : subtrees)
    if (kv.first != main_tree_id_)
      root.children.push_back(std::move(kv.second));
  return writeXml(root);
}

}  // namespace adaptive_bt
