#include "adaptive_bt/test_leaves_library.h"

#include "adaptive_bt/core/test_leaves.h"

namespace adaptive_bt
{
void TestLeavesLibrary::onRegisterNodes(NodeFactory& factory)
{
  registerTestLeaves(factory, nullptr);
}

}  // namespace adaptive_bt
