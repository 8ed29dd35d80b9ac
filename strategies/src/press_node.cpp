#include "press_node.h"

#include <cmath>

#include "adaptive_bt/motion_requests.h"
#include "adaptive_bt/strategies/button_press_strategy.h"
#include "perception_poll.h"

namespace adaptive_bt::strategies
{
PressNode::PressNode(const std::string& name, const NodeConfig& config, ButtonPressStrategy* owner)
    : StatefulActionNode(name, config), owner_(owner)
{
}

NodeStatus PressNode::fail(const std::string& why)
{
  owner_->noteFailure(why);
  return NodeStatus::FAILURE;
}

Eigen::Isometry3d PressNode::uprightAtTop(const Eigen::Isometry3d& device_pose_base)
{
  // The tool on the button's axis pointing into it. A round head pushes the same at any roll
  // about the axis: take the one with the tool's z (the wrist camera's side) as far up as the
  // axis allows, the arm's natural wrist roll, so the joint limits leave the pose reachable.
  const Eigen::Vector3d approach = -device_pose_base.linear().col(2);
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(approach) * approach;
  if (up.norm() < 1e-6)  // a button facing straight up or down: any roll
    up = approach.unitOrthogonal();
  up.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = approach;
  pose.linear().col(1) = up.cross(approach);
  pose.linear().col(2) = up;
  pose.translation() = device_pose_base.translation();
  return pose;
}

NodeStatus PressNode::onStart()
{
  if (const std::string refusal = owner_->gripper().command(true, owner_->gripEffortNm()); !refusal.empty())
    return fail("the gripper refused to close into a pusher: " + refusal);
  phase_ = Phase::CLOSING;
  settle_.reset();
  return NodeStatus::RUNNING;
}

NodeStatus PressNode::requestStraight(const Eigen::Isometry3d& pose, double speed_m_s, Phase planning,
                                      const std::string& what)
{
  MotionPlanRequest request;
  request.kind = MotionPlanRequest::Kind::CARTESIAN;
  request.waypoints = { pose };
  request.linear_speed_m_s = speed_m_s;
  request.allowed_contact = owner_->device();
  const std::string why = owner_->planner().request(request);
  if (!why.empty())
    return fail("cannot plan the " + what + " of " + owner_->device() + ": " + why);
  phase_ = planning;
  return NodeStatus::RUNNING;
}

NodeStatus PressNode::startWhenPlanned(Phase moving, const std::string& what)
{
  MotionPlanner& planner = owner_->planner();
  const MotionPlanner::State state = planner.state();
  if (state == MotionPlanner::State::PLANNING)
    return NodeStatus::RUNNING;
  if (state != MotionPlanner::State::SUCCEEDED || planner.result().positions.empty())
    return fail("no " + what + " of " + owner_->device() + " was planned: " + planner.result().message);
  const std::string why = owner_->arm().start(planner.result().positions, planner.result().times_from_start_s);
  if (!why.empty())
    return fail("the arm refused the " + what + ": " + why);
  phase_ = moving;
  return NodeStatus::RUNNING;
}

NodeStatus PressNode::waitForMotion(const std::string& what, bool& arrived)
{
  arrived = false;
  const MotionStatus st = owner_->arm().status();
  if (st.state == MotionStatus::State::RUNNING)
    return NodeStatus::RUNNING;
  if (st.state != MotionStatus::State::SUCCEEDED)
    return fail("the " + what + " of " + owner_->device() + " did not arrive: " + st.message);
  arrived = true;
  return NodeStatus::RUNNING;
}

NodeStatus PressNode::onRunning()
{
  DevicePerception& perception = owner_->perception();
  bool arrived = false;
  switch (phase_)
  {
    case Phase::CLOSING:
    {
      if (!settle_.settled(owner_->gripper().position()))
        return NodeStatus::RUNNING;
      const std::string why = perception.request(owner_->device());
      if (!why.empty())
        return fail("cannot perceive " + owner_->device() + ": " + why);
      phase_ = Phase::PERCEIVING;
      return NodeStatus::RUNNING;
    }
    case Phase::PERCEIVING:
    {
      std::string why;
      const NodeStatus seen_status = pollPerception(perception, owner_->device(), owner_->minPerceptionQuality(), why);
      if (seen_status != NodeStatus::SUCCESS)
        return seen_status == NodeStatus::FAILURE ? fail(why) : seen_status;
      const DeviceObservation& seen = perception.result();
      const Eigen::Isometry3d at_top = uprightAtTop(seen.pose_base);
      press_ = motion_requests::backedOff(at_top, -owner_->maxPushM());
      pre_press_ = motion_requests::preGraspPose(at_top, owner_->approachOffsetM());
      MotionPlanRequest request;
      request.kind = MotionPlanRequest::Kind::TO_TOOL_POSE;
      request.goal_tool_pose = pre_press_;
      request.speed_factor = owner_->approachSpeedFactor();
      why = owner_->planner().request(request);
      if (!why.empty())
        return fail("cannot plan the approach to " + owner_->device() + ": " + why);
      phase_ = Phase::PLANNING_APPROACH;
      return NodeStatus::RUNNING;
    }
    case Phase::PLANNING_APPROACH:
      return startWhenPlanned(Phase::APPROACHING, "approach");
    case Phase::APPROACHING:
    {
      const NodeStatus s = waitForMotion("approach", arrived);
      return arrived ? requestStraight(press_, owner_->pushSpeedMS(), Phase::PLANNING_PUSH, "push") : s;
    }
    case Phase::PLANNING_PUSH:
      return startWhenPlanned(Phase::PUSHING, "push");
    case Phase::PUSHING:
    {
      // The measured stroke ends the push, before the plan's deepest point: where the head
      // is, not where the plan put the tool (perception's error along the axis, and on the
      // robot the base's give under the push, move the two apart).
      const DeviceReading stroke = owner_->deviceState().latest();
      if (!stroke.received() || !std::isfinite(stroke.stroke_m))
      {
        // Without the stroke nothing ends the push where it should: stop here (fail closed).
        owner_->arm().cancel();
        owner_->noteFailure("the push stopped: the button's stroke is not measured (" +
                            std::string(stroke.received() ? "not a number" : "no device reading yet") + ")");
        return NodeStatus::FAILURE;
      }
      if (stroke.stroke_m >= owner_->pressStrokeM())
      {
        owner_->arm().cancel();
        return requestStraight(pre_press_, owner_->retractSpeedMS(), Phase::PLANNING_RETRACT, "retract");
      }
      const NodeStatus s = waitForMotion("push", arrived);
      return arrived ? requestStraight(pre_press_, owner_->retractSpeedMS(), Phase::PLANNING_RETRACT, "retract") : s;
    }
    case Phase::PLANNING_RETRACT:
      return startWhenPlanned(Phase::RETRACTING, "retract");
    case Phase::RETRACTING:
    {
      const NodeStatus s = waitForMotion("retract", arrived);
      return arrived ? NodeStatus::SUCCESS : s;
    }
  }
  return NodeStatus::FAILURE;
}

void PressNode::onHalted()
{
  switch (phase_)
  {
    case Phase::PERCEIVING:
      owner_->perception().cancel();
      break;
    case Phase::PLANNING_APPROACH:
    case Phase::PLANNING_PUSH:
    case Phase::PLANNING_RETRACT:
      owner_->planner().cancel();
      break;
    default:
      break;
  }
  owner_->arm().cancel();
}

}  // namespace adaptive_bt::strategies
