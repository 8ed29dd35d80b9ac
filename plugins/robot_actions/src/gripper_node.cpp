#include "adaptive_bt/robot_actions/gripper_node.h"

#include <chrono>
#include <cmath>

namespace adaptive_bt::robot_actions
{
namespace
{
constexpr double kStillRad = 1e-4;  // jaw motion below this between ticks counts as still
}

GripperNode::GripperNode(const std::string& name, const NodeConfig& config, std::shared_ptr<GripperControl> gripper,
                         bool close)
    : StatefulActionNode(name, config), gripper_(std::move(gripper)), close_(close)
{
}

PortsList GripperNode::providedPorts(bool close)
{
  PortsList ports = { InputPort<double>("max_effort_nm", 10.0, "gripper torque limit (N·m)"),
                      InputPort<double>("settle_s", 0.1, "the jaws are done once still for this long (s)"),
                      InputPort<double>("timeout_s", 3.0, "FAILURE when not settled by then (s)") };
  if (close)
    ports.push_back(InputPort<bool>("expect_grasp", true, "FAILURE when nothing is held once closed"));
  return ports;
}

double GripperNode::nowS() const
{
  return clock() ? std::chrono::duration<double>(clock()->now()).count() : 0.0;
}

NodeStatus GripperNode::onStart()
{
  const double effort = getInput<double>("max_effort_nm").value();
  settle_s_ = getInput<double>("settle_s").value();
  timeout_s_ = getInput<double>("timeout_s").value();
  expect_grasp_ = close_ && getInput<bool>("expect_grasp").value();
  if (!(effort > 0.0) || !(settle_s_ > 0.0) || !(timeout_s_ > settle_s_))
    throw RuntimeError("need max_effort_nm > 0 and 0 < settle_s < timeout_s");
  clearFailureReason();
  const std::string refusal = gripper_->command(close_, effort);
  if (!refusal.empty())
    return failWith("the gripper refused the command: " + refusal);
  started_s_ = still_since_s_ = nowS();
  last_position_rad_ = gripper_->position();
  return NodeStatus::RUNNING;
}

NodeStatus GripperNode::onRunning()
{
  const std::string failure = gripper_->lastCommandFailure();
  if (!failure.empty())
    return failWith(failure);
  const double now = nowS();
  const double position = gripper_->position();
  if (std::fabs(position - last_position_rad_) > kStillRad)
    still_since_s_ = now;
  last_position_rad_ = position;
  if (now - still_since_s_ >= settle_s_)
    return !expect_grasp_ || gripper_->isGrasping() ? NodeStatus::SUCCESS
                                                    : failWith("the jaws closed and hold nothing");
  if (now - started_s_ > timeout_s_)
    return failWith("the jaws did not settle within timeout_s " + std::to_string(timeout_s_) + " s");
  return NodeStatus::RUNNING;
}

}  // namespace adaptive_bt::robot_actions
