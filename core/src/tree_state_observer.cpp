#include "adaptive_bt/core/tree_state_observer.h"

namespace adaptive_bt
{
TreeStateObserver::TreeStateObserver(Tree& tree) : tree_(tree)
{
  uint16_t max_uid = 0;
  tree.applyVisitor(
      [&](TreeNode& n)
      {
        order_.push_back(&n);
        max_uid = std::max(max_uid, n.UID());
      });
  last_.assign(size_t(max_uid) + 1, NodeStatus::IDLE);
  tree_.setStatusObserver(this);
}

TreeStateObserver::~TreeStateObserver()
{
  tree_.setStatusObserver(nullptr);
}

void TreeStateObserver::onStatusChange(const TreeNode& node, NodeStatus, NodeStatus current)
{
  // IDLE is the parent resetting a completed child: keep what it returned.
  if (current != NodeStatus::IDLE && node.UID() < last_.size())
    last_[node.UID()] = current;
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
    out.push_back({ n->fullPath(), s });
  }
  std::fill(last_.begin(), last_.end(), NodeStatus::IDLE);
  return out;
}

}  // namespace adaptive_bt
