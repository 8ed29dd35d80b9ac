#pragma once

#include <string>
#include <utility>

#include "adaptive_bt/core/basic_types.h"

namespace adaptive_bt
{
/// A mix-in for a node that says why it returned FAILURE, so that the reason reaches the
/// operator: when the tick in which such a node failed ends a goal of the TaskExecutor, the
/// goal's exit reason and a NODE_FAILED runtime event name the node and carry the reason
/// (docs/executor.md, "Why a goal failed"). The robot actions use it for what the hardware
/// said (an aborted or rejected action's error text); an integrator's node may derive from it
/// beside its node base:
/// \code
///   class Dock : public StatefulActionNode, public ReportsFailureReason { ... };
///   NodeStatus Dock::onRunning() { ...; return failWith("the dock is occupied"); }
/// \endcode
/// The reason is read only for a node that failed in the tick that ended the goal, so a reason
/// from an earlier failure is never shown for a FAILURE that gave none, provided the node sets
/// or clears it whenever it returns FAILURE (failWith() / clearFailureReason()).
/// Costs nothing while the node does not fail. Threading: the tick thread.
class ReportsFailureReason
{
public:
  virtual ~ReportsFailureReason() = default;

  /// Why the node's latest FAILURE happened, in words; "" when it gave no reason.
  const std::string& failureReason() const { return failure_reason_; }

protected:
  /// Records why and returns FAILURE: `return failWith("...");`.
  NodeStatus failWith(std::string why)
  {
    failure_reason_ = std::move(why);
    return NodeStatus::FAILURE;
  }
  void clearFailureReason() { failure_reason_.clear(); }

private:
  std::string failure_reason_;
};

}  // namespace adaptive_bt
