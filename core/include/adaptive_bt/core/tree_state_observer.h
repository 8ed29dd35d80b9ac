#pragma once

#include <string>
#include <vector>

#include "adaptive_bt/core/tree.h"

namespace adaptive_bt
{
/// Each node's status by path after a tick, for monitors (the executor's live view, Groot-style
/// tools). It attaches to the tree as its StatusObserver and records what every node returned
/// since the last snapshot, so a node that completed and was reset to IDLE by its parent within
/// the tick still shows SUCCESS or FAILURE.
///
/// Costs nothing while no observer is attached: the tree then pays one pointer test per status
/// change (as without it). Attached, a status change costs one array write.
///
/// Threading: the thread that ticks the tree. The tree has one observer slot; this class takes
/// it for its lifetime (and gives it back in its destructor).
class TreeStateObserver : public StatusObserver
{
public:
  struct NodeState
  {
    std::string path;   ///< TreeNode::fullPath()
    NodeStatus status;  ///< RUNNING as it is now, else the last status set since the last snapshot
  };

  explicit TreeStateObserver(Tree& tree);
  ~TreeStateObserver() override;
  TreeStateObserver(const TreeStateObserver&) = delete;
  TreeStateObserver& operator=(const TreeStateObserver&) = delete;

  /// Every node in tick order (parents before children) with its status since the last call;
  /// nodes not ticked since then are IDLE. Starts the next interval.
  std::vector<NodeState> takeSnapshot();

  void onStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus current) override;

private:
  Tree& tree_;
  std::vector<const TreeNode*> order_;
  std::vector<NodeStatus> last_;  ///< by UID: last non-IDLE status set since the last snapshot
};

}  // namespace adaptive_bt
