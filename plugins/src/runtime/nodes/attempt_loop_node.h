#pragma once

#include <memory>

#include "adaptive_bt/core/tree_node.h"
#include "node_binding.h"

namespace adaptive_bt::runtime
{
class TaskRecoveryNode;

/// AttemptLoop(task, max_attempts): runs the attempts of one adaptive task.
/// - Starting (IDLE): begins a trial with the `max_attempts` read from its port then.
/// - Re-attempts its child until it succeeds; only counted attempts use up max_attempts (the
///   paper's protocol, AttemptLedger). Yields between attempts like RetryUntilSuccessful.
/// - A stop request (AdaptiveRuntime::requestStop) halts the child in the tick that sees it,
///   then ticks the task's recovery (its TaskRecovery descendant) to completion on the
///   following ticks, and returns FAILURE: the task ended stopped. A recovery already running
///   finishes as part of its attempt first.
/// - After an attempt that ended sensor_fault, the next one starts only once the condition that
///   fired can judge again (RUNNING meanwhile); after the task's sensor_timeout_s, FAILURE.
/// - halt(): halts the child (and a recovery after a stop); the attempt in flight is recorded
///   as halted.
class AttemptLoopNode : public DecoratorNode
{
public:
  AttemptLoopNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run);
  static PortsList providedPorts();

protected:
  NodeStatus tick() override;
  void halt() override;

private:
  enum class Phase
  {
    ATTEMPTING,
    FINISH_THEN_STOP,  ///< stop requested while a recovery ran: let the attempt end
    STOPPING,          ///< the attempt was halted for a stop: the recovery runs
    AWAITING_SENSORS,  ///< the last attempt ended sensor_fault: the next waits (TaskRun::awaitSensors)
  };
  NodeStatus tickStopping(double now_s);
  TaskRecoveryNode* findRecovery() const;

  std::shared_ptr<TaskRun> run_;
  Phase phase_ = Phase::ATTEMPTING;
  TaskRecoveryNode* recovery_ = nullptr;
  bool recovery_searched_ = false;
};

}  // namespace adaptive_bt::runtime
