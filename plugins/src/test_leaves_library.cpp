#include <pluginlib/class_list_macros.hpp>

#include "adaptive_bt/core/test_leaves.h"
#include "adaptive_bt/node_library.h"

namespace adaptive_bt
{
/// The scripted leaves of bt_run (TestAction, TestCondition, TestHasKey) as a node library,
/// so any executor can run the test trees; nothing is recorded.
class TestLeavesLibrary : public NodeLibrary
{
protected:
  void onRegisterNodes(NodeFactory& factory) override { registerTestLeaves(factory, nullptr); }
};
}  // namespace adaptive_bt

PLUGINLIB_EXPORT_CLASS(adaptive_bt::TestLeavesLibrary, adaptive_bt::NodeLibrary)
