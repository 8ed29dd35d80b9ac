#include "attempt_loop_node.h"

#include <functional>

#include "task_recovery_node.h"

namespace adaptive_bt::runtime
{
AttemptLoopNode::AttemptLoopNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run)
    : DecoratorNode(name, config), run_(std::move(run))
{
}

PortsList AttemptLoopNode::providedPorts()
{
  return { InputPort<std::string>("task", "the adaptive task (written literally)"),
           InputPort<int>("max_attempts", 5, "counted attempts allowed, read when the task starts") };
}

TaskRecoveryNode* AttemptLoopNode::findRecovery() const
{
  // The recovery of this task among the loop's descendants (the expansion puts exactly one).
  TaskRecoveryNode* found = nullptr;
  std::function<void(TreeNode*)> visit = [&](TreeNode* n)
  {
    if (!n || found)
      return;
    if (auto* r = dynamic_cast<TaskRecoveryNode*>(n); r && r->taskRun() == run_.get())
    {
      found = r;
      return;
    }
    if (auto* d = dynamic_cast<DecoratorNode*>(n))
      visit(d->child());
    else if (auto* c = dynamic_cast<ControlNode*>(n))
      for (TreeNode* child : c->children())
        visit(child);
  };
  visit(child_node_);
  return found;
}

NodeStatus AttemptLoopNode::tick()
{
  const double now_s = secondsOf(*this);
  if (status() == NodeStatus::IDLE)
  {
    auto max_attempts = getInput<int>("max_attempts");
    if (!max_attempts)
      throw RuntimeError(max_attempts.error());
    run_->beginTrial(now_s, max_attempts.value());
    phase_ = Phase::ATTEMPTING;
    if (!recovery_searched_)
    {
      recovery_ = findRecovery();
      recovery_searched_ = true;
    }
  }
  setStatus(NodeStatus::RUNNING);

  if (phase_ == Phase::STOPPING)
    return tickStopping(now_s);
  if (phase_ == Phase::AWAITING_SENSORS)
  {
    if (run_->stopRequested())
    {
      // No attempt in flight, and the failed one's recovery has run: the task ends stopped.
      phase_ = Phase::ATTEMPTING;
      run_->clearSensorWait();
      run_->endStopped(now_s, true);
      return NodeStatus::FAILURE;
    }
    switch (run_->awaitSensors(now_s))
    {
      case TaskRun::SensorGate::WAITING:
        return NodeStatus::RUNNING;
      case TaskRun::SensorGate::TIMED_OUT:
        phase_ = Phase::ATTEMPTING;
        run_->endSensorTimeout(now_s);
        return NodeStatus::FAILURE;
      case TaskRun::SensorGate::READY:
        phase_ = Phase::ATTEMPTING;
        break;
    }
  }
  if (phase_ == Phase::ATTEMPTING && run_->stopRequested())
  {
    if (recovery_ && recovery_->status() == NodeStatus::RUNNING)
    {
      phase_ = Phase::FINISH_THEN_STOP;
    }
    else
    {
      // The running strategy (or setup) is halted in this tick: its nodes stop the arm.
      resetChild();
      run_->attemptHaltedForStop(now_s);
      phase_ = Phase::STOPPING;
      return NodeStatus::RUNNING;
    }
  }
  while (true)
  {
    const NodeStatus prev = child_node_->status();
    const NodeStatus child = child_node_->executeTick();
    if (child == NodeStatus::RUNNING)
      return NodeStatus::RUNNING;
    if (child == NodeStatus::IDLE)
      throw RuntimeError("AttemptLoop '" + fullPath() + "': child returned IDLE");
    const bool succeeded = child == NodeStatus::SUCCESS;
    resetChild();
    if (run_->endAttempt(secondsOf(*this), succeeded))
    {
      phase_ = Phase::ATTEMPTING;
      return run_->report().success ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
    }
    if (run_->awaitSensors(secondsOf(*this)) != TaskRun::SensorGate::READY)
    {
      // Checked again from the next tick on (a timeout is seen there too).
      phase_ = Phase::AWAITING_SENSORS;
      return NodeStatus::RUNNING;
    }
    if (requiresWakeUp() && prev == NodeStatus::IDLE)
    {
      emitWakeUpSignal();
      return NodeStatus::RUNNING;
    }
  }
}

NodeStatus AttemptLoopNode::tickStopping(double now_s)
{
  bool recovered = true;
  if (recovery_)
  {
    const NodeStatus s = recovery_->executeTick();
    if (s == NodeStatus::RUNNING)
      return NodeStatus::RUNNING;
    recovered = s == NodeStatus::SUCCESS;
    recovery_->resetStatus();
  }
  phase_ = Phase::ATTEMPTING;
  run_->endStopped(now_s, recovered);
  return NodeStatus::FAILURE;
}

void AttemptLoopNode::halt()
{
  const bool was_running = status() == NodeStatus::RUNNING;
  // After a stop the recovery runs outside the child's tick: halt it here.
  if (phase_ == Phase::STOPPING && recovery_ && recovery_->status() == NodeStatus::RUNNING)
    recovery_->haltNode();
  phase_ = Phase::ATTEMPTING;
  DecoratorNode::halt();
  if (was_running)
    run_->halted(secondsOf(*this));
}

}  // namespace adaptive_bt::runtime
