#include "adaptive_bt/robot_actions/move_arm_to_joints_node.h"

#include <algorithm>
#include <cmath>

namespace adaptive_bt::robot_actions
{
namespace
{
constexpr double kMinimumDurationS = 0.2;  // a single-segment move shorter than this jerks the arm
}

MoveArmToJointsNode::MoveArmToJointsNode(const std::string& name, const NodeConfig& config,
                                         std::shared_ptr<ArmMotion> arm)
    : StatefulActionNode(name, config), arm_(std::move(arm))
{
}

PortsList MoveArmToJointsNode::providedPorts()
{
  return { InputPort<std::vector<double>>("positions", "target joint positions (rad), in the arm's joint order"),
           InputPort<double>("duration_s", "time for the move (s); default: from speed_rad_s"),
           InputPort<double>("speed_rad_s", 0.5, "speed of the joint that moves furthest (rad/s)") };
}

NodeStatus MoveArmToJointsNode::onStart()
{
  auto target = getInput<std::vector<double>>("positions");
  if (!target)
    throw RuntimeError(target.error());
  const std::vector<std::string>& names = arm_->jointNames();
  if (target.value().size() != names.size())
    throw RuntimeError("'positions' has " + std::to_string(target.value().size()) + " values; the arm has " +
                       std::to_string(names.size()) + " joints");
  const std::vector<double> now = arm_->currentPositions();
  double furthest_rad = 0.0;
  for (size_t i = 0; i < names.size(); ++i)
  {
    if (!std::isfinite(target.value()[i]))
      throw RuntimeError("the target of " + names[i] + " is not a number");
    if (i < now.size())
      furthest_rad = std::max(furthest_rad, std::fabs(target.value()[i] - now[i]));
  }
  double duration_s = 0.0;
  if (auto d = getInput<double>("duration_s"))
    duration_s = d.value();
  else
  {
    const double speed = getInput<double>("speed_rad_s").value();
    if (!(speed > 0.0))
      throw RuntimeError("speed_rad_s must be positive");
    duration_s = std::max(kMinimumDurationS, furthest_rad / speed);
  }
  if (!(duration_s > 0.0) || !std::isfinite(duration_s))
    throw RuntimeError("duration_s must be a positive number of seconds");
  clearFailureReason();
  const std::string refusal = arm_->start({ target.value() }, { duration_s });
  if (!refusal.empty())
    throw RuntimeError("the arm refused the motion: " + refusal);
  return NodeStatus::RUNNING;
}

NodeStatus MoveArmToJointsNode::onRunning()
{
  const MotionStatus status = arm_->status();
  switch (status.state)
  {
    case MotionStatus::State::RUNNING:
      return NodeStatus::RUNNING;
    case MotionStatus::State::SUCCEEDED:
      return NodeStatus::SUCCESS;
    case MotionStatus::State::FAILED:
      return failWith("the arm's motion failed: " +
                      (status.message.empty() ? std::string("the arm gave no reason") : status.message));
    case MotionStatus::State::CANCELED:
      return failWith("the arm's motion was cancelled by another caller");
    case MotionStatus::State::IDLE:
      break;
  }
  return failWith("the arm has no motion under way (another caller replaced it)");
}

void MoveArmToJointsNode::onHalted()
{
  arm_->cancel();
}

}  // namespace adaptive_bt::robot_actions
