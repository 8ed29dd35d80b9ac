#include "lift_and_weigh_node.h"

#include "adaptive_bt/motion_requests.h"
#include "adaptive_bt/strategies/item_place_strategy.h"
#include "item_poses.h"

namespace adaptive_bt::strategies
{
LiftAndWeighNode::LiftAndWeighNode(const std::string& name, const NodeConfig& config, ItemPlaceStrategy* owner)
    : StatefulActionNode(name, config), owner_(owner)
{
}

PortsList LiftAndWeighNode::providedPorts()
{
  return { InputPort<std::vector<double>>("grasp_position", "where the item was grasped: x;y;z, the arm's base frame"),
           InputPort<std::string>("item", "the held item (the planner lets the gripper touch it)") };
}

NodeStatus LiftAndWeighNode::fail(const std::string& why)
{
  owner_->noteFailure(why);
  return NodeStatus::FAILURE;
}

NodeStatus LiftAndWeighNode::onStart()
{
  if (!owner_->gripper().isGrasping())
    return fail("nothing is held to lift and weigh");
  const Expected<std::vector<double>> at = getInput<std::vector<double>>("grasp_position");
  if (!at || at.value().size() != 3)
    return fail("no grasp position to lift from (x;y;z): " +
                (at ? std::to_string(at.value().size()) + " values" : at.error()));
  const Eigen::Isometry3d lifted =
      raised(topDownGraspPose(Eigen::Vector3d(at.value()[0], at.value()[1], at.value()[2])), owner_->liftM());
  const std::string why = owner_->planner().request(
      motion_requests::cartesian({ lifted }, getInput<std::string>("item").value_or(""), 1.0, owner_->liftSpeedMS()));
  if (!why.empty())
    return fail("cannot plan the lift: " + why);
  phase_ = Phase::PLANNING;
  return NodeStatus::RUNNING;
}

NodeStatus LiftAndWeighNode::onRunning()
{
  switch (phase_)
  {
    case Phase::PLANNING:
    {
      MotionPlanner& planner = owner_->planner();
      if (planner.state() == MotionPlanner::State::PLANNING)
        return NodeStatus::RUNNING;
      if (planner.state() != MotionPlanner::State::SUCCEEDED || planner.result().positions.empty())
        return fail("no plan for the lift: " + planner.result().message);
      const std::string why = owner_->arm().start(planner.result().positions, planner.result().times_from_start_s);
      if (!why.empty())
        return fail("the arm refused the lift: " + why);
      phase_ = Phase::LIFTING;
      return NodeStatus::RUNNING;
    }
    case Phase::LIFTING:
    {
      const MotionStatus st = owner_->arm().status();
      if (st.state == MotionStatus::State::RUNNING)
        return NodeStatus::RUNNING;
      if (st.state != MotionStatus::State::SUCCEEDED)
        return fail("the lift did not arrive: " + st.message);
      settle_start_s_ = owner_->joints().latest().stamp_s;
      phase_ = Phase::SETTLING;
      return NodeStatus::RUNNING;
    }
    case Phase::SETTLING:
      // The servo's last correction and the joints' damping fade before the efforts are read.
      if (owner_->joints().latest().stamp_s - settle_start_s_ < owner_->settleS())
        return NodeStatus::RUNNING;
      averager_.start(owner_->arm().jointNames(), owner_->snapshotReadings());
      phase_ = Phase::WEIGHING;
      return NodeStatus::RUNNING;
    case Phase::WEIGHING:
      if (!averager_.add(owner_->joints().latest()))
        return averager_.problem().empty() ? NodeStatus::RUNNING : fail("cannot weigh: " + averager_.problem());
      if (!owner_->gripper().isGrasping())
        return fail("the item was lost while lifting");
      owner_->snapshots().record(owner_->postLiftSnapshot(), averager_.lastStampS(), averager_.mean());
      return NodeStatus::SUCCESS;
  }
  return NodeStatus::FAILURE;
}

void LiftAndWeighNode::onHalted()
{
  if (phase_ == Phase::PLANNING)
    owner_->planner().cancel();
  owner_->arm().cancel();
}

}  // namespace adaptive_bt::strategies
