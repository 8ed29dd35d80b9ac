#pragma once

#include "adaptive_bt/node_library.h"

namespace adaptive_bt
{
/// The scripted test leaves of bt_run (TestAction, TestCondition, TestHasKey; see
/// core/test_leaves.h) as a node library, so any executor can run the test trees. Nothing is
/// recorded: the leaves only return their scripts.
class TestLeavesLibrary : public NodeLibrary
{
protected:
  void onRegisterNodes(NodeFactory& factory) override;
};

}  // namespace adaptive_bt
