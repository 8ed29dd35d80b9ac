#include "item_grasp_node.h"

#include <algorithm>

#include "adaptive_bt/motion_requests.h"
#include "adaptive_bt/strategies/item_grasp_strategy.h"
#include "item_poses.h"

namespace adaptive_bt::strategies
{
ItemGraspNode::ItemGraspNode(const std::string& name, const NodeConfig& config, ItemGraspStrategy* owner)
    : StatefulActionNode(name, config), owner_(owner)
{
}

PortsList ItemGraspNode::providedPorts()
{
  return { InputPort<std::string>("item", "the grocery item to grasp, by its scene name"),
           OutputPort<std::vector<double>>("grasp_position",
                                           "where the tool grasped it: x;y;z in the arm's base frame") };
}

NodeStatus ItemGraspNode::fail(const std::string& why)
{
  owner_->clearItemLimit();
  owner_->noteFailure(why);
  return NodeStatus::FAILURE;
}

NodeStatus ItemGraspNode::onStart()
{
  const Expected<std::string> item = getInput<std::string>("item");
  if (!item)
    return fail("no item to grasp: " + item.error());
  if (!owner_->selectItem(item.value()))
    return fail("unknown item '" + item.value() + "': the grip limits know " + owner_->knownItems());
  if (owner_->gripper().isGrasping())
    return startHolding();
  if (const std::string refusal = owner_->gripper().command(false, owner_->gripRampStartNm()); !refusal.empty())
    return fail("the gripper refused to open for the grasp: " + refusal);
  phase_ = Phase::OPENING;
  settle_.reset();
  return NodeStatus::RUNNING;
}

NodeStatus ItemGraspNode::startHolding()
{
  // Already holding (a return from a preempted place): re-assert the item's safe grip.
  commanded_effort_nm_ = owner_->safeGripEffortNm();
  if (const std::string refusal = owner_->gripper().command(true, commanded_effort_nm_); !refusal.empty())
    return fail("the gripper refused to hold " + owner_->item() + ": " + refusal);
  phase_ = Phase::HOLDING;
  phase_start_s_ = owner_->joints().latest().stamp_s;
  return NodeStatus::RUNNING;
}

NodeStatus ItemGraspNode::followMotion(const std::string& what)
{
  const MotionStatus st = owner_->arm().status();
  if (st.state == MotionStatus::State::RUNNING)
    return NodeStatus::RUNNING;
  if (st.state != MotionStatus::State::SUCCEEDED)
    return fail(what + " did not arrive: " + st.message);
  return NodeStatus::SUCCESS;
}

NodeStatus ItemGraspNode::onRunning()
{
  GripperControl& gripper = owner_->gripper();
  MotionPlanner& planner = owner_->planner();
  const std::string& item = owner_->item();
  switch (phase_)
  {
    case Phase::OPENING:
    {
      if (!settle_.settled(gripper.position()) || gripper.isGrasping())
        return NodeStatus::RUNNING;
      MotionPlanRequest request;
      request.kind = MotionPlanRequest::Kind::TO_JOINTS;
      request.goal_q = owner_->viewQ();
      request.speed_factor = owner_->approachSpeedFactor();
      request.allowed_contact = item;  // a later attempt may start at it
      const std::string why = planner.request(request);
      if (!why.empty())
        return fail("cannot plan the move to the viewing pose: " + why);
      phase_ = Phase::PLANNING_VIEW;
      return NodeStatus::RUNNING;
    }
    case Phase::MOVING_TO_VIEW:
    {
      const NodeStatus moved = followMotion("the move to the viewing pose");
      if (moved != NodeStatus::SUCCESS)
        return moved;
      const std::string why = owner_->perception().request(item);
      if (!why.empty())
        return fail("cannot perceive " + item + ": " + why);
      phase_ = Phase::PERCEIVING;
      return NodeStatus::RUNNING;
    }
    case Phase::PERCEIVING:
    {
      DevicePerception& perception = owner_->perception();
      if (perception.state() == DevicePerception::State::PENDING || perception.state() == DevicePerception::State::IDLE)
        return NodeStatus::RUNNING;
      if (perception.state() != DevicePerception::State::SUCCEEDED)
        return fail(item + " was not found: " + perception.result().message);
      const DeviceObservation& seen = perception.result();
      if (seen.quality < owner_->minPerceptionQuality())
        return fail(item + " was found with quality " + std::to_string(seen.quality) + ", below the " +
                    std::to_string(owner_->minPerceptionQuality()) + " this strategy needs");
      grasp_pose_ = topDownGraspPose(seen.pose_base.translation());
      const Eigen::Vector3d at = grasp_pose_.translation();
      if (const Result written = setOutput("grasp_position", std::vector<double> { at.x(), at.y(), at.z() }); !written)
        return fail("cannot write the grasp position: " + written.error());
      const std::string why = planner.request(motion_requests::toToolPose(
          motion_requests::preGraspPose(grasp_pose_, owner_->approachOffsetM()), owner_->approachSpeedFactor()));
      if (!why.empty())
        return fail("cannot plan the approach to " + item + ": " + why);
      phase_ = Phase::PLANNING_APPROACH;
      return NodeStatus::RUNNING;
    }
    case Phase::PLANNING_VIEW:
    case Phase::PLANNING_APPROACH:
    case Phase::PLANNING_GRASP:
    {
      if (planner.state() == MotionPlanner::State::PLANNING)
        return NodeStatus::RUNNING;
      const char* what = phase_ == Phase::PLANNING_VIEW       ? "the move to the viewing pose"
                         : phase_ == Phase::PLANNING_APPROACH ? "the approach"
                                                              : "the grasp motion";
      if (planner.state() != MotionPlanner::State::SUCCEEDED || planner.result().positions.empty())
        return fail(std::string("no plan for ") + what + " (" + item + "): " + planner.result().message);
      const std::string why = owner_->arm().start(planner.result().positions, planner.result().times_from_start_s);
      if (!why.empty())
        return fail(std::string("the arm refused ") + what + ": " + why);
      phase_ = phase_ == Phase::PLANNING_VIEW       ? Phase::MOVING_TO_VIEW
               : phase_ == Phase::PLANNING_APPROACH ? Phase::APPROACHING
                                                    : Phase::GRASPING;
      return NodeStatus::RUNNING;
    }
    case Phase::APPROACHING:
    {
      const NodeStatus moved = followMotion("the approach to " + item);
      if (moved != NodeStatus::SUCCESS)
        return moved;
      phase_ = Phase::SETTLING;
      phase_start_s_ = owner_->joints().latest().stamp_s;
      return NodeStatus::RUNNING;
    }
    case Phase::SETTLING:
      // The servo's last correction and the joints' damping fade before the efforts are read.
      if (owner_->joints().latest().stamp_s - phase_start_s_ < owner_->settleS())
        return NodeStatus::RUNNING;
      // The arm's efforts at the pre-grasp pose without the item: the weight estimator's
      // "before lifting". The place task's LiftAndWeigh lifts the item back to this pose.
      averager_.start(owner_->arm().jointNames(), owner_->snapshotReadings());
      phase_ = Phase::WEIGHING_EMPTY;
      return NodeStatus::RUNNING;
    case Phase::WEIGHING_EMPTY:
    {
      if (!averager_.add(owner_->joints().latest()))
        return averager_.problem().empty() ? NodeStatus::RUNNING : fail("cannot weigh: " + averager_.problem());
      owner_->snapshots().record(owner_->preLiftSnapshot(), averager_.lastStampS(), averager_.mean());
      const std::string why =
          planner.request(motion_requests::cartesian({ grasp_pose_ }, item, 1.0, owner_->graspSpeedMS()));
      if (!why.empty())
        return fail("cannot plan the grasp of " + item + ": " + why);
      phase_ = Phase::PLANNING_GRASP;
      return NodeStatus::RUNNING;
    }
    case Phase::GRASPING:
    {
      const NodeStatus moved = followMotion("the grasp motion to " + item);
      if (moved != NodeStatus::SUCCESS)
        return moved;
      commanded_effort_nm_ = std::min(owner_->gripRampStartNm(), owner_->safeGripEffortNm());
      if (const std::string refusal = gripper.command(true, commanded_effort_nm_); !refusal.empty())
        return fail("the gripper refused to close on " + item + ": " + refusal);
      phase_ = Phase::CLOSING;
      phase_start_s_ = owner_->joints().latest().stamp_s;
      settle_.reset();
      return NodeStatus::RUNNING;
    }
    case Phase::CLOSING:
    {
      // Close until firm: the effort rises with time up to the item's safe grip, never past it.
      const double elapsed_s = owner_->joints().latest().stamp_s - phase_start_s_;
      const double wanted =
          std::min(owner_->safeGripEffortNm(), std::min(owner_->gripRampStartNm(), owner_->safeGripEffortNm()) +
                                                   owner_->gripRampNmS() * std::max(0.0, elapsed_s));
      if (wanted > commanded_effort_nm_ + 0.05 ||
          (wanted >= owner_->safeGripEffortNm() && commanded_effort_nm_ < owner_->safeGripEffortNm()))
      {
        commanded_effort_nm_ = wanted;
        if (const std::string refusal = gripper.command(true, commanded_effort_nm_); !refusal.empty())
          return fail("the gripper refused to close on " + item + ": " + refusal);
      }
      const bool settled = settle_.settled(gripper.position());
      if (commanded_effort_nm_ < owner_->safeGripEffortNm() || !settled)
        return NodeStatus::RUNNING;
      if (!gripper.isGrasping())
        return fail("the gripper closed on nothing at " + item);
      phase_ = Phase::HOLDING;
      phase_start_s_ = owner_->joints().latest().stamp_s;
      return NodeStatus::RUNNING;
    }
    case Phase::HOLDING:
      if (owner_->joints().latest().stamp_s - phase_start_s_ > owner_->holdTimeoutS())
        return fail("the grip on " + item + " was not judged firm within " + std::to_string(owner_->holdTimeoutS()) +
                    " s at " + std::to_string(commanded_effort_nm_) + " N·m (its safe grip)");
      return NodeStatus::RUNNING;
  }
  return NodeStatus::FAILURE;
}

void ItemGraspNode::onHalted()
{
  owner_->clearItemLimit();
  switch (phase_)
  {
    case Phase::PERCEIVING:
      owner_->perception().cancel();
      break;
    case Phase::PLANNING_VIEW:
    case Phase::PLANNING_APPROACH:
    case Phase::PLANNING_GRASP:
      owner_->planner().cancel();
      break;
    default:
      break;
  }
  owner_->arm().cancel();
}

}  // namespace adaptive_bt::strategies
