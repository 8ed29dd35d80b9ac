#include "adaptive_bt/core/tree_state_observer.h"

namespace adaptive_bt
{
TreeStateObserver::TreeStateObserver(Tree& tree) : context_(tree.context_.get())
{
  uint16_t max_uid = 0;
  tree.applyVisitor(
      [&](TreeNode& n)
      {
        order_.push_back(&n);
        max_uid = std::max(max_uid, n.UID());
      });
  last_.assign(size_t(max_uid) + 1, NodeStatus::IDLE);
  context_->observer = this;
}

TreeStateObserver::~TreeStateObserver()
{
  // Give the slot back only if it is still ours (someone may have attached since).
  if (context_->observer == this)
    context_->observer = nullptr;
}

void TreeStateObserver::onStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus current)
{
  if (node.UID() >= last_.size())
    return;
  // IDLE after SUCCESS or FAILURE is the parent resetting a completed child: keep what it
  // returned. IDLE after RUNNING is a halt: the node is not running any more.
  if (current != NodeStatus::IDLE)
    last_[node.UID()] = current;
  else if (previous == NodeStatus::RUNNING)
    last_[node.UID()] = NodeStatus::IDLE;
}

std::vector<TreeStateObserver::NodeState> TreeStateObserver::takeSnapshot()
{
  std::vector<NodeState> out;
  out.reserve(order_.size());
  for (const TreeNode* n : order_)
  {
    NodeStatus s = n->status();
    if (s != NodeStatus::RUNNING && n->UID() < last_.size() && last_[n->UID()] != NodeStatus::IDLE)
      s = last_[n->UID()];
    out.push_back({ n->fullPath(), s, n->UID() });
  }
  std::fill(last_.begin(), last_.end(), NodeStatus::IDLE);
  return out;
}

}  // namespace adaptive_bt
