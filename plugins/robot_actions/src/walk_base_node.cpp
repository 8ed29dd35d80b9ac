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
  const std::string refusal = base_->start(x.value(), y.value(), getInput<double>("yaw_rad").value());
  if (!refusal.empty())
    throw RuntimeError("the base refused the goal: " + refusal);
  return NodeStatus::RUNNING;
}

NodeStatus WalkBaseNode::onRunning()
{
  switch (base_->status().state)
  {
    case MotionStatus::State::RUNNING:
      return NodeStatus::RUNNING;
    case MotionStatus::State::SUCCEEDED:
      return NodeStatus::SUCCESS;
    default:
      return NodeStatus::FAILURE;
  }
}

void WalkBaseNode::onHalted()
{
  base_->cancel();
}

}  // namespace adaptive_bt::robot_actions
