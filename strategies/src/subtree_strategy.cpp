#include "adaptive_bt/strategies/subtree_strategy.h"

namespace adaptive_bt::strategies
{
std::string SubtreeStrategy::subtreeXml() const
{
  // The subtree is the document's own <BehaviorTree ID="tree">: nothing to add.
  return "<root BTCPP_format=\"4\"/>";
}

void SubtreeStrategy::onConfigure(const ParameterMap& params, const ResourceRegistry&)
{
  tree_ = params.require<std::string>("tree");
}

}  // namespace adaptive_bt::strategies
