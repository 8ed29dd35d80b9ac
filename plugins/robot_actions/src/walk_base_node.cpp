#include "adaptive_bt/robot_actions/walk_base_node.h"

namespace adaptive_bt::robot_actions
{
WalkBaseNode::WalkBaseNode(const std::string& name, const NodeConfig& config, std::shared_ptr<BaseMotion> base)
    : StatefulActionNode(name, config), base_(std::move(base))
{
}

PortsList WalkBaseNode::providedPorts()
{
  return { InputPort<double>("x_m", "goal x in the world frame (m)"),
           InputPort<double>("y_m", "goal y in the world frame (m)"),
           InputPort<double>("yaw_rad", 0.0, "goal heading (rad)") };
}

NodeStatus WalkBaseNode::onStart()
{
  auto x = getInput<double>("x_m");
  auto y = getInput<double>("y_m");
  if (!x || !y)
    throw RuntimeError(!x ? x.error() : y.error());
  clearFailureReason();
  const std::string refusal = base_->start(x.value(), y.value(), getInput<double>("yaw_rad").value());
  if (!refusal.empty())
    throw RuntimeError("the base refused the goal: " + refusal);
  return NodeStatus::RUNNING;
}

NodeStatus WalkBaseNode::onRunning()
{
  const MotionStatus status = base_->status();
  switch (status.state)
  {
    case MotionStatus::State::RUNNING:
      return NodeStatus::RUNNING;
    case MotionStatus::State::SUCCEEDED:
      return NodeStatus::SUCCESS;
    case MotionStatus::State::FAILED:
      return failWith("the base's walk failed: " +
                      (status.message.empty() ? std::string("the base gave no reason") : status.message));
    case MotionStatus::State::CANCELED:
      return failWith("the base's walk was cancelled by another caller");
    case MotionStatus::State::IDLE:
      break;
  }
  return failWith("the base has no walk under way (another caller replaced it)");
}

void WalkBaseNode::onHalted()
{
  base_->cancel();
}

}  // namespace adaptive_bt::robot_actions
