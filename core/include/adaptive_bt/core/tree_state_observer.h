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
/// it for its lifetime and gives it back in its destructor if nobody took it since. It follows
/// the tree when the Tree object is moved; it must not outlive the tree itself.
class TreeStateObserver : public StatusObserver
{
public:
  struct NodeState
  {
    std::string path;  ///< TreeNode::fullPath()
    NodeStatus status;
    uint16_t uid = 0;  ///< TreeNode::UID(): tells apart nodes whose paths are the same
  };

  explicit TreeStateObserver(Tree& tree);
  ~TreeStateObserver() override;
  TreeStateObserver(const TreeStateObserver&) = delete;
  TreeStateObserver& operator=(const TreeStateObserver&) = delete;

  /// Every node in tick order (parents before children): RUNNING nodes as they are; a node that
  /// completed since the last call with the status it returned, even if its parent has reset
  /// it to IDLE since; any other node with its current status (as BT.CPP keeps it: a Sequence's
  /// completed children stay SUCCESS until the Sequence completes). Starts the next interval.
  std::vector<NodeState> takeSnapshot();

  void onStatusChange(const TreeNode& node, NodeStatus previous, NodeStatus current) override;

private:
  TreeContext* context_;  ///< the tree's context: stays put when the Tree object is moved
  std::vector<const TreeNode*> order_;
  std::vector<NodeStatus> last_;  ///< by UID: last non-IDLE status set since the last snapshot
};

}  // namespace adaptive_bt
