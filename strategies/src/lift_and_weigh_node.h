#pragma once
// Private to the strategies library: the place task's weighing, brought by ItemPlaceStrategy.

#include <string>
#include <vector>

#include "adaptive_bt/core/tree_node.h"
#include "effort_averager.h"

namespace adaptive_bt::strategies
{
class ItemPlaceStrategy;

/// Lifts the held item straight up, lets the arm settle, and records the `post_lift` snapshot
/// of the arm's efforts (averaged over a few readings). FAILURE, with the reason noted, when
/// nothing is held or the lift fails.
class LiftAndWeighNode : public StatefulActionNode
{
public:
  LiftAndWeighNode(const std::string& name, const NodeConfig& config, ItemPlaceStrategy* owner);
  static PortsList providedPorts();

protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override;

private:
  enum class Phase
  {
    PLANNING,
    LIFTING,
    SETTLING,
    WEIGHING,
  };
  NodeStatus fail(const std::string& why);

  ItemPlaceStrategy* owner_;
  Phase phase_ = Phase::PLANNING;
  double settle_start_s_ = 0.0;
  EffortAverager averager_;
};

}  // namespace adaptive_bt::strategies
