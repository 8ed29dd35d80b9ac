#pragma once

#include <memory>
#include <string>

#include "adaptive_bt/core/tree_node.h"
#include "node_binding.h"

namespace adaptive_bt::runtime
{
/// StrategyGuard(task, strategy): where the runtime calls a strategy. Ticks the strategy's
/// subtree and returns its status. When a node of the strategy throws (while ticking or being
/// halted), the guard halts the subtree, cancels the arm (the host's ArmMotion, if any),
/// emits a PLUGIN_ERROR event naming the strategy and the message, and returns FAILURE: the
/// attempt ends as a counted failure, the recovery runs, and the next attempt goes ahead.
class StrategyGuardNode : public DecoratorNode
{
public:
  StrategyGuardNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run,
                    std::string strategy);
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  /// Halts the subtree; if its halt throws too, forces every node of it IDLE so the next
  /// attempt starts clean.
  void haltSubtreeAfterError(double now_s);

  std::shared_ptr<TaskRun> run_;
  std::string strategy_;
};

}  // namespace adaptive_bt::runtime
