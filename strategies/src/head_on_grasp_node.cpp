#include "head_on_grasp_node.h"

#include <cmath>

#include "adaptive_bt/motion_requests.h"
#include "adaptive_bt/strategies/joint_twist_strategy.h"
#include "grasp_owner.h"
#include "perception_poll.h"

namespace adaptive_bt::strategies
{
HeadOnGraspNode::HeadOnGraspNode(const std::string& name, const NodeConfig& config, JointTwistStrategy* owner)
    : StatefulActionNode(name, config), owner_(owner)
{
}

NodeStatus HeadOnGraspNode::onStart()
{
  // Keep a grasp of its own or one the host made; let go of another strategy's (after a
  // switch from the side grasp) and grasp head-on.
  if (!owner_->hasSetup() || (owner_->gripper().isGrasping() && !holdsOthersGrasp(owner_->gripper(), owner_)))
    return NodeStatus::SUCCESS;
  leaving_grasp_ = owner_->gripper().isGrasping();
  if (const std::string refusal = owner_->gripper().command(false, owner_->gripEffortNm()); !refusal.empty())
    return fail("the gripper refused to open for the grasp: " + refusal);
  noteGraspOwner(owner_->gripper(), nullptr);  // letting go: nobody's grasp
  phase_ = Phase::OPENING;
  settle_.reset();
  return NodeStatus::RUNNING;
}

NodeStatus HeadOnGraspNode::startPerceiving()
{
  const std::string why = owner_->perception().request(owner_->device());
  if (!why.empty())
    return fail("cannot perceive " + owner_->device() + ": " + why);
  phase_ = Phase::PERCEIVING;
  return NodeStatus::RUNNING;
}

NodeStatus HeadOnGraspNode::fail(const std::string& why)
{
  owner_->noteFailure(why);
  return NodeStatus::FAILURE;
}

Eigen::Isometry3d HeadOnGraspNode::graspPose(double bar_sign) const
{
  // The other way round the bar is the handle turned by half a turn.
  return motion_requests::headOnGraspPose(observation_.pose_base,
                                          observation_.handle_angle_rad + (bar_sign < 0 ? M_PI : 0.0));
}

NodeStatus HeadOnGraspNode::requestApproachPlan()
{
  Candidate& c = candidates_[planning_];
  const Eigen::Isometry3d pre_grasp = motion_requests::preGraspPose(graspPose(c.bar_sign), owner_->approachOffsetM());
  MotionPlanRequest request;
  request.kind = MotionPlanRequest::Kind::TO_TOOL_POSE;
  request.goal_tool_pose = pre_grasp;
  request.speed_factor = owner_->approachSpeedFactor();
  request.allowed_contact = owner_->device();  // the open jaws may still be round the handle
  const std::string why = owner_->planner().request(request);
  if (!why.empty())
    return fail("cannot plan the approach to " + owner_->device() + ": " + why);
  phase_ = Phase::PLANNING_APPROACH;
  return NodeStatus::RUNNING;
}

NodeStatus HeadOnGraspNode::startBestApproach()
{
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates_)
    if (c.room_rad >= 0.0 && (!best || c.room_rad > best->room_rad))
      best = &c;
  if (!best)
    return fail("no approach to " + owner_->device() + " was found:" + plan_failures_);
  const std::string why = owner_->arm().start(best->plan.positions, best->plan.times_from_start_s);
  if (!why.empty())
    return fail("the arm refused the approach: " + why);
  // Keep the chosen side for the grasp.
  const double sign = best->bar_sign;
  candidates_ = { Candidate { sign, {}, 0.0 } };
  phase_ = Phase::APPROACHING;
  return NodeStatus::RUNNING;
}

NodeStatus HeadOnGraspNode::onRunning()
{
  DevicePerception& perception = owner_->perception();
  MotionPlanner& planner = owner_->planner();
  ArmMotion& arm = owner_->arm();
  GripperControl& gripper = owner_->gripper();
  switch (phase_)
  {
    case Phase::OPENING:
    {
      // Under ROS the open command reaches the jaws through a queue: still holding is not open.
      if (!settle_.settled(gripper.position()) || gripper.isGrasping())
        return NodeStatus::RUNNING;
      // Let go of another strategy's grasp, the wrist camera is too close to see the device:
      // from where it was last seen, step back to view it first.
      const DeviceObservation& last = perception.result();
      if (leaving_grasp_ && last.found && last.device == owner_->device())
      {
        MotionPlanRequest request = motion_requests::toToolPose(
            motion_requests::viewPose(last.pose_base, owner_->viewDistanceM()), owner_->approachSpeedFactor());
        request.allowed_contact = owner_->device();
        const std::string why = planner.request(request);
        if (!why.empty())
          return fail("cannot plan the move to view " + owner_->device() + ": " + why);
        phase_ = Phase::PLANNING_VIEW;
        return NodeStatus::RUNNING;
      }
      return startPerceiving();
    }
    case Phase::PLANNING_VIEW:
    {
      const MotionPlanner::State state = planner.state();
      if (state == MotionPlanner::State::PLANNING)
        return NodeStatus::RUNNING;
      if (state != MotionPlanner::State::SUCCEEDED || planner.result().positions.empty())
        return fail("no path to view " + owner_->device() + ": " + planner.result().message);
      const std::string why = arm.start(planner.result().positions, planner.result().times_from_start_s);
      if (!why.empty())
        return fail("the arm refused the move to view " + owner_->device() + ": " + why);
      phase_ = Phase::VIEWING;
      return NodeStatus::RUNNING;
    }
    case Phase::VIEWING:
    {
      const MotionStatus st = arm.status();
      if (st.state == MotionStatus::State::RUNNING)
        return NodeStatus::RUNNING;
      if (st.state != MotionStatus::State::SUCCEEDED)
        return fail("the move to view " + owner_->device() + " did not arrive: " + st.message);
      return startPerceiving();
    }
    case Phase::PERCEIVING:
    {
      std::string why;
      const NodeStatus seen = pollPerception(perception, owner_->device(), owner_->minPerceptionQuality(), why);
      if (seen != NodeStatus::SUCCESS)
        return seen == NodeStatus::FAILURE ? fail(why) : seen;
      observation_ = perception.result();
      if (owner_->roundHead())
        observation_.handle_angle_rad = 0.0;  // a round head is gripped the same at any angle
      else if (!(observation_.handle_symmetry_rad > 0.0))
        return fail(owner_->device() + "'s handle angle was not measured: " + observation_.message);
      else
        owner_->rememberObservation(observation_);
      candidates_ = { Candidate { 1.0, {}, -1.0 }, Candidate { -1.0, {}, -1.0 } };
      planning_ = 0;
      plan_failures_.clear();
      return requestApproachPlan();
    }
    case Phase::PLANNING_APPROACH:
    {
      const MotionPlanner::State state = planner.state();
      if (state == MotionPlanner::State::PLANNING)
        return NodeStatus::RUNNING;
      Candidate& c = candidates_[planning_];
      if (state == MotionPlanner::State::SUCCEEDED && !planner.result().positions.empty())
      {
        c.plan = planner.result();
        c.room_rad = std::max(0.0, owner_->roomToTwist(c.plan.positions.back()));
      }
      else
        plan_failures_ += std::string(" (") + (c.bar_sign > 0 ? "one way round" : "the other way round") + ": " +
                          planner.result().message + ")";
      if (++planning_ < candidates_.size())
        return requestApproachPlan();
      return startBestApproach();
    }
    case Phase::APPROACHING:
    {
      const MotionStatus st = arm.status();
      if (st.state == MotionStatus::State::RUNNING)
        return NodeStatus::RUNNING;
      if (st.state != MotionStatus::State::SUCCEEDED)
        return fail("the approach to " + owner_->device() + " did not arrive: " + st.message);
      MotionPlanRequest request;
      request.kind = MotionPlanRequest::Kind::CARTESIAN;
      request.waypoints = { graspPose(candidates_.front().bar_sign) };
      request.linear_speed_m_s = owner_->graspSpeedMS();
      request.allowed_contact = owner_->device();
      const std::string why = planner.request(request);
      if (!why.empty())
        return fail("cannot plan the grasp of " + owner_->device() + ": " + why);
      phase_ = Phase::PLANNING_GRASP;
      return NodeStatus::RUNNING;
    }
    case Phase::PLANNING_GRASP:
    {
      const MotionPlanner::State state = planner.state();
      if (state == MotionPlanner::State::PLANNING)
        return NodeStatus::RUNNING;
      if (state != MotionPlanner::State::SUCCEEDED)
        return fail("no straight grasp of " + owner_->device() + ": " + planner.result().message);
      const std::string why = arm.start(planner.result().positions, planner.result().times_from_start_s);
      if (!why.empty())
        return fail("the arm refused the grasp motion: " + why);
      phase_ = Phase::GRASPING;
      return NodeStatus::RUNNING;
    }
    case Phase::GRASPING:
    {
      const MotionStatus st = arm.status();
      if (st.state == MotionStatus::State::RUNNING)
        return NodeStatus::RUNNING;
      if (st.state != MotionStatus::State::SUCCEEDED)
        return fail("the grasp motion did not arrive: " + st.message);
      if (const std::string refusal = gripper.command(true, owner_->gripEffortNm()); !refusal.empty())
        return fail("the gripper refused to close on " + owner_->device() + "'s hub: " + refusal);
      // Ours from the close command on: a halt while the jaws close leaves them closing on it.
      noteGraspOwner(gripper, owner_);
      phase_ = Phase::CLOSING;
      settle_.reset();
      return NodeStatus::RUNNING;
    }
    case Phase::CLOSING:
      if (!settle_.settled(gripper.position()))
        return NodeStatus::RUNNING;
      if (!gripper.isGrasping())
        return fail("the gripper closed on nothing at " + owner_->device() + "'s hub");
      owner_->noteSetupDone();
      return NodeStatus::SUCCESS;
  }
  return NodeStatus::FAILURE;
}

void HeadOnGraspNode::onHalted()
{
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
