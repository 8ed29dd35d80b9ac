#include "item_place_node.h"

#include <cmath>

#include "adaptive_bt/motion_requests.h"
#include "adaptive_bt/strategies/item_place_strategy.h"
#include "item_poses.h"

namespace adaptive_bt::strategies
{
ItemPlaceNode::ItemPlaceNode(const std::string& name, const NodeConfig& config, ItemPlaceStrategy* owner)
    : StatefulActionNode(name, config), owner_(owner)
{
}

PortsList ItemPlaceNode::providedPorts()
{
  return { InputPort<double>("speed_factor", "the selected speed factor a in [a_L, a_H(s)]"),
           InputPort<std::string>("item", "the held item (the planner lets the gripper touch it)") };
}

NodeStatus ItemPlaceNode::fail(const std::string& why)
{
  owner_->noteFailure(why);
  return NodeStatus::FAILURE;
}

NodeStatus ItemPlaceNode::onStart()
{
  const Expected<double> a = getInput<double>("speed_factor");
  if (!a)
    return fail("no speed factor: " + a.error());
  const ParameterRange& range = owner_->parameterRange();
  if (!std::isfinite(a.value()) || a.value() < range.low - 1e-9 || a.value() > range.high + 1e-9)
    return fail("speed factor " + std::to_string(a.value()) + " outside [" + std::to_string(range.low) + ", " +
                std::to_string(range.high) + "]");
  speed_factor_ = a.value();
  if (!owner_->gripper().isGrasping())
    return fail("nothing is held to place");
  drop_pose_ = topDownGraspPose(owner_->nextDropPointBase());
  MotionPlanRequest transfer =
      motion_requests::toToolPose(raised(drop_pose_, owner_->carryHeightM()), speed_factor_ * owner_->maxSpeedFactor());
  transfer.allowed_contact = getInput<std::string>("item").value_or("");
  const std::string why = owner_->planner().request(transfer);
  if (!why.empty())
    return fail("cannot plan the move to the basket: " + why);
  phase_ = Phase::PLANNING_TRANSFER;
  return NodeStatus::RUNNING;
}

NodeStatus ItemPlaceNode::startPlanned(const std::string& what, Phase next)
{
  MotionPlanner& planner = owner_->planner();
  if (planner.state() != MotionPlanner::State::SUCCEEDED || planner.result().positions.empty())
    return fail("no plan for " + what + ": " + planner.result().message);
  const std::string why = owner_->arm().start(planner.result().positions, planner.result().times_from_start_s);
  if (!why.empty())
    return fail("the arm refused " + what + ": " + why);
  phase_ = next;
  return NodeStatus::RUNNING;
}

NodeStatus ItemPlaceNode::onRunning()
{
  MotionPlanner& planner = owner_->planner();
  const double linear_m_s = speed_factor_ * owner_->maxLinearSpeedMS();
  switch (phase_)
  {
    case Phase::PLANNING_TRANSFER:
    case Phase::PLANNING_LOWER:
    case Phase::PLANNING_RETRACT:
      if (planner.state() == MotionPlanner::State::PLANNING)
        return NodeStatus::RUNNING;
      if (phase_ == Phase::PLANNING_TRANSFER)
        return startPlanned("the move to the basket", Phase::TRANSFERRING);
      if (phase_ == Phase::PLANNING_LOWER)
        return startPlanned("the descent into the basket", Phase::LOWERING);
      return startPlanned("the retract", Phase::RETRACTING);
    case Phase::TRANSFERRING:
    case Phase::LOWERING:
    case Phase::RETRACTING:
    {
      const MotionStatus st = owner_->arm().status();
      if (st.state == MotionStatus::State::RUNNING)
        return NodeStatus::RUNNING;
      if (st.state != MotionStatus::State::SUCCEEDED)
        return fail("the place motion did not arrive: " + st.message);
      if (phase_ == Phase::RETRACTING)
      {
        owner_->notePlaced();
        return NodeStatus::SUCCESS;
      }
      if (phase_ == Phase::LOWERING)
      {
        if (const std::string refusal = owner_->gripper().command(false, 0.1); !refusal.empty())
          return fail("the gripper refused to release: " + refusal);
        settle_.reset();
        phase_ = Phase::RELEASING;
        return NodeStatus::RUNNING;
      }
      const std::string why = planner.request(motion_requests::cartesian({ drop_pose_ }, {}, 1.0, linear_m_s));
      if (!why.empty())
        return fail("cannot plan the descent into the basket: " + why);
      phase_ = Phase::PLANNING_LOWER;
      return NodeStatus::RUNNING;
    }
    case Phase::RELEASING:
    {
      if (!settle_.settled(owner_->gripper().position()) || owner_->gripper().isGrasping())
        return NodeStatus::RUNNING;
      const std::string why =
          planner.request(motion_requests::cartesian({ raised(drop_pose_, owner_->retractM()) }, {}, 1.0, linear_m_s));
      if (!why.empty())
        return fail("cannot plan the retract: " + why);
      phase_ = Phase::PLANNING_RETRACT;
      return NodeStatus::RUNNING;
    }
  }
  return NodeStatus::FAILURE;
}

void ItemPlaceNode::onHalted()
{
  if (phase_ == Phase::PLANNING_TRANSFER || phase_ == Phase::PLANNING_LOWER || phase_ == Phase::PLANNING_RETRACT)
    owner_->planner().cancel();
  owner_->arm().cancel();
}

}  // namespace adaptive_bt::strategies
