#include "adaptive_bt/strategies/side_grasp_twist_strategy.h"

#include <cmath>

#include "adaptive_bt/motion_requests.h"
#include "grasp_owner.h"
#include "gripper_settle.h"

namespace adaptive_bt::strategies
{
namespace
{
bool planned(const MotionPlanner& planner)
{
  return planner.state() == MotionPlanner::State::SUCCEEDED && !planner.result().positions.empty();
}

/// The turned tool pose: `tool_pose_base` turned by `angle_rad` about the device's +z through its origin.
Eigen::Isometry3d turned(const Eigen::Isometry3d& device_pose_base, const Eigen::Isometry3d& tool_pose_base,
                         double angle_rad)
{
  const Eigen::Vector3d hub = device_pose_base.translation();
  const Eigen::Vector3d axis = device_pose_base.linear().col(2);
  return Eigen::Translation3d(hub) * Eigen::AngleAxisd(angle_rad, axis) * Eigen::Translation3d(-hub) * tool_pose_base;
}

/// Gets hold of the handle from the side (see SideGraspTwistStrategy) and plans this attempt's
/// turn, handed to TwistNode through the strategy.
class SideGraspNode : public StatefulActionNode
{
public:
  SideGraspNode(const std::string& name, const NodeConfig& config, SideGraspTwistStrategy* owner)
      : StatefulActionNode(name, config), owner_(owner)
  {
  }
  static PortsList providedPorts() { return {}; }

protected:
  NodeStatus onStart() override
  {
    owner_->plannedTwistRad() = 0.0;
    fresh_grasp_ = false;  // an earlier attempt's grasp: no room left asks for a regrasp
    if (owner_->holdsOwnGrasp())
      return startRoomCheck(owner_->hold().tool_pose_base, {});
    return startRelease();
  }

  NodeStatus onRunning() override
  {
    MotionPlanner& planner = owner_->planner();
    GripperControl& gripper = owner_->gripper();
    ArmMotion& arm = owner_->arm();
    switch (phase_)
    {
      case Phase::PLANNING_ROOM:
        if (planner.state() == MotionPlanner::State::PLANNING)
          return NodeStatus::RUNNING;
        if (planned(planner))
        {
          owner_->plannedTwist() = planner.result();
          owner_->plannedTwistRad() = ladder_rad_;
          return NodeStatus::SUCCESS;
        }
        if (nextRung())
          return requestTwist(owner_->hold().tool_pose_base, {});
        if (fresh_grasp_)
          return fail("the arm cannot turn " + owner_->device() + " by " + std::to_string(owner_->minTwistRad()) +
                      " rad from the grasp it just made: " + planner.result().message);
        return startRelease();  // no room left: regrasp
      case Phase::OPENING:
      {
        if (!settle_.settled(gripper.position()) || gripper.isGrasping())
          return NodeStatus::RUNNING;
        // Close to the handle the wrist camera sees too little of the device: from where it was
        // last seen, step back to view it along its stem first.
        const DeviceObservation& last = owner_->perception().result();
        if (!last.found || last.device != owner_->device())
          return startPerceiving();
        MotionPlanRequest request = motion_requests::toToolPose(
            motion_requests::viewPose(last.pose_base, owner_->viewDistanceM()), owner_->approachSpeedFactor());
        request.allowed_contact = owner_->device();
        const std::string why = planner.request(request);
        if (!why.empty())
          return fail("cannot plan the move to view " + owner_->device() + ": " + why);
        phase_ = Phase::PLANNING_VIEW;
        return NodeStatus::RUNNING;
      }
      case Phase::PLANNING_VIEW:
      {
        if (planner.state() == MotionPlanner::State::PLANNING)
          return NodeStatus::RUNNING;
        if (!planned(planner))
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
        return onPerceived();
      case Phase::PLANNING_APPROACH:
      case Phase::PLANNING_GRASP_CHECK:
      case Phase::PLANNING_TWIST_CHECK:
        if (planner.state() == MotionPlanner::State::PLANNING)
          return NodeStatus::RUNNING;
        return onCandidatePlanned();
      case Phase::APPROACHING:
      {
        const MotionStatus st = arm.status();
        if (st.state == MotionStatus::State::RUNNING)
          return NodeStatus::RUNNING;
        if (st.state != MotionStatus::State::SUCCEEDED)
          return fail("the approach to " + owner_->device() + " did not arrive: " + st.message);
        const std::string why = planner.request(
            motion_requests::cartesian({ chosen_grasp_pose_ }, owner_->device(), 1.0, owner_->graspSpeedMS()));
        if (!why.empty())
          return fail("cannot plan the side grasp of " + owner_->device() + ": " + why);
        phase_ = Phase::PLANNING_GRASP;
        return NodeStatus::RUNNING;
      }
      case Phase::PLANNING_GRASP:
      {
        if (planner.state() == MotionPlanner::State::PLANNING)
          return NodeStatus::RUNNING;
        if (!planned(planner))
          return fail("no straight side grasp of " + owner_->device() + ": " + planner.result().message);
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
          return fail("the gripper refused to close on " + owner_->device() + "'s handle: " + refusal);
        // Ours from the close command on: a halt while the jaws close leaves them closing on it.
        owner_->noteOwnGrasp();
        phase_ = Phase::CLOSING;
        settle_.reset();
        return NodeStatus::RUNNING;
      }
      case Phase::CLOSING:
        if (!settle_.settled(gripper.position()))
          return NodeStatus::RUNNING;
        if (!gripper.isGrasping())
          return fail("the gripper closed on nothing at " + owner_->device() + "'s handle");
        owner_->hold() = { true, observation_.pose_base, chosen_grasp_pose_ };
        owner_->noteSetupDone();
        fresh_grasp_ = true;
        return startRoomCheck(chosen_grasp_pose_, {});
    }
    return NodeStatus::FAILURE;
  }

  void onHalted() override
  {
    if (phase_ == Phase::PERCEIVING)
      owner_->perception().cancel();
    else if (phase_ != Phase::OPENING && phase_ != Phase::VIEWING && phase_ != Phase::APPROACHING &&
             phase_ != Phase::GRASPING && phase_ != Phase::CLOSING)
      owner_->planner().cancel();
    owner_->arm().cancel();
  }

private:
  enum class Phase
  {
    PLANNING_ROOM,
    OPENING,
    PLANNING_VIEW,
    VIEWING,
    PERCEIVING,
    PLANNING_APPROACH,
    PLANNING_GRASP_CHECK,
    PLANNING_TWIST_CHECK,
    APPROACHING,
    PLANNING_GRASP,
    GRASPING,
    CLOSING,
  };
  struct Candidate
  {
    Eigen::Isometry3d grasp_pose = Eigen::Isometry3d::Identity();
    MotionPlan approach;
    std::vector<double> grasp_end_q;
    double twist_rad = 0.0;  ///< the longest turn planned from it; 0: none
  };

  NodeStatus fail(const std::string& why)
  {
    owner_->noteFailure(why);
    return NodeStatus::FAILURE;
  }

  NodeStatus startRelease()
  {
    owner_->hold().valid = false;
    fresh_grasp_ = false;
    if (const std::string refusal = owner_->gripper().command(false, owner_->gripEffortNm()); !refusal.empty())
      return fail("the gripper refused to open: " + refusal);
    noteGraspOwner(owner_->gripper(), nullptr);  // letting go: nobody's grasp
    phase_ = Phase::OPENING;
    settle_.reset();
    return NodeStatus::RUNNING;
  }

  NodeStatus startPerceiving()
  {
    const std::string why = owner_->perception().request(owner_->device());
    if (!why.empty())
      return fail("cannot perceive " + owner_->device() + ": " + why);
    phase_ = Phase::PERCEIVING;
    return NodeStatus::RUNNING;
  }

  /// The turn ladder: twist_rad, then halved while at least min_twist_rad.
  void resetLadder() { ladder_rad_ = owner_->twistRad(); }
  bool nextRung()
  {
    ladder_rad_ *= 0.5;
    return ladder_rad_ >= owner_->minTwistRad() - 1e-9;
  }
  /// The turn from `tool_pose`: of the handle held now, or of a candidate grasp (not yet made).
  NodeStatus requestTwist(const Eigen::Isometry3d& tool_pose, const std::vector<double>& start_q)
  {
    const Eigen::Isometry3d& device =
        phase_ == Phase::PLANNING_ROOM ? owner_->hold().device_pose_base : observation_.pose_base;
    const std::string why = owner_->planner().request(owner_->twistRequest(device, tool_pose, ladder_rad_, start_q));
    return why.empty() ? NodeStatus::RUNNING : fail("cannot plan the turn of " + owner_->device() + ": " + why);
  }
  NodeStatus startRoomCheck(const Eigen::Isometry3d& tool_pose, const std::vector<double>& start_q)
  {
    resetLadder();
    phase_ = Phase::PLANNING_ROOM;
    return requestTwist(tool_pose, start_q);
  }

  NodeStatus onPerceived()
  {
    DevicePerception& perception = owner_->perception();
    switch (perception.state())
    {
      case DevicePerception::State::PENDING:
      case DevicePerception::State::IDLE:
        return NodeStatus::RUNNING;
      case DevicePerception::State::SUCCEEDED:
        break;
      default:
        return fail(owner_->device() + " was not found: " + perception.result().message);
    }
    observation_ = perception.result();
    if (observation_.quality < owner_->minPerceptionQuality())
      return fail(owner_->device() + " was found with quality " + std::to_string(observation_.quality) +
                  ", below the " + std::to_string(owner_->minPerceptionQuality()) + " this strategy needs");
    // A rim can be held anywhere; a bar only at its ends, one per turn of its symmetry.
    const bool rim = owner_->rimCandidates() > 0;
    if (!rim && !(observation_.handle_symmetry_rad > 0.0))
      return fail(owner_->device() + "'s handle angle was not measured: " + observation_.message);
    const double step = rim ? 2.0 * M_PI / owner_->rimCandidates() : observation_.handle_symmetry_rad;
    const int count = rim ? owner_->rimCandidates() : std::max(1, int(std::lround(2.0 * M_PI / step)));
    // Each place either way up (the jaws' closing direction reversed, the approach the same):
    // near the arm's reach one of the two often cannot be taken, or cannot turn far.
    candidates_.clear();
    for (int k = 0; k < count; ++k)
      for (const double flip : { 0.0, M_PI })
      {
        const double angle = observation_.handle_angle_rad + k * step;
        Eigen::Isometry3d pose = rim ? motion_requests::rimGraspPose(observation_.pose_base, angle,
                                                                     owner_->graspRadiusM(), owner_->tiltRad())
                                     : motion_requests::tiltedSideGraspPose(observation_.pose_base, angle,
                                                                            owner_->graspRadiusM(), owner_->tiltRad());
        pose.linear() = pose.linear() * Eigen::AngleAxisd(flip, Eigen::Vector3d::UnitX()).toRotationMatrix();
        candidates_.push_back({ pose, {}, {}, 0.0 });
      }
    planning_ = 0;
    plan_failures_.clear();
    return requestApproach();
  }

  NodeStatus requestApproach()
  {
    MotionPlanRequest request = motion_requests::toToolPose(
        motion_requests::preGraspPose(candidates_[planning_].grasp_pose, owner_->approachOffsetM()),
        owner_->approachSpeedFactor());
    // The jaws may still be round the handle (a regrasp, or another strategy's grasp).
    request.allowed_contact = owner_->device();
    const std::string why = owner_->planner().request(request);
    if (!why.empty())
      return fail("cannot plan the approach to " + owner_->device() + ": " + why);
    phase_ = Phase::PLANNING_APPROACH;
    return NodeStatus::RUNNING;
  }

  /// One more plan of the candidate under way is in: approach, then grasp, then the turn.
  NodeStatus onCandidatePlanned()
  {
    MotionPlanner& planner = owner_->planner();
    Candidate& c = candidates_[planning_];
    const std::string which = "place " + std::to_string(planning_ + 1) + " of " + std::to_string(candidates_.size());
    switch (phase_)
    {
      case Phase::PLANNING_APPROACH:
      {
        if (!planned(planner))
        {
          plan_failures_ += " (" + which + ", approach: " + planner.result().message + ")";
          return nextCandidate();
        }
        c.approach = planner.result();
        MotionPlanRequest request =
            motion_requests::cartesian({ c.grasp_pose }, owner_->device(), 1.0, owner_->graspSpeedMS());
        request.start_q = c.approach.positions.back();
        const std::string why = planner.request(request);
        if (!why.empty())
          return fail("cannot plan the side grasp of " + owner_->device() + ": " + why);
        phase_ = Phase::PLANNING_GRASP_CHECK;
        return NodeStatus::RUNNING;
      }
      case Phase::PLANNING_GRASP_CHECK:
        if (!planned(planner))
        {
          plan_failures_ += " (" + which + ", grasp: " + planner.result().message + ")";
          return nextCandidate();
        }
        c.grasp_end_q = planner.result().positions.back();
        resetLadder();
        phase_ = Phase::PLANNING_TWIST_CHECK;
        return requestTwist(c.grasp_pose, c.grasp_end_q);
      default:  // PLANNING_TWIST_CHECK
        if (planned(planner))
        {
          c.twist_rad = ladder_rad_;
          return nextCandidate();
        }
        if (nextRung())
          return requestTwist(c.grasp_pose, c.grasp_end_q);
        plan_failures_ += " (" + which + ", turn: " + planner.result().message + ")";
        return nextCandidate();
    }
  }

  NodeStatus nextCandidate()
  {
    if (++planning_ < candidates_.size())
      return requestApproach();
    // The place that allows the longest turn; of equals, the quickest approach.
    const Candidate* best = nullptr;
    for (const Candidate& c : candidates_)
      if (c.twist_rad > 0.0 &&
          (!best || c.twist_rad > best->twist_rad + 1e-9 ||
           (std::fabs(c.twist_rad - best->twist_rad) <= 1e-9 && c.approach.duration_s < best->approach.duration_s)))
        best = &c;
    if (!best)
      return fail("no side grasp of " + owner_->device() + " allows a turn of " +
                  std::to_string(owner_->minTwistRad()) + " rad:" + plan_failures_);
    const std::string why = owner_->arm().start(best->approach.positions, best->approach.times_from_start_s);
    if (!why.empty())
      return fail("the arm refused the approach: " + why);
    chosen_grasp_pose_ = best->grasp_pose;
    phase_ = Phase::APPROACHING;
    return NodeStatus::RUNNING;
  }

  SideGraspTwistStrategy* owner_;
  Phase phase_ = Phase::OPENING;
  DeviceObservation observation_;
  std::vector<Candidate> candidates_;
  size_t planning_ = 0;
  std::string plan_failures_;
  Eigen::Isometry3d chosen_grasp_pose_ = Eigen::Isometry3d::Identity();
  double ladder_rad_ = 0.0;
  bool fresh_grasp_ = false;
  GripperSettle settle_;
};

/// Turns the held handle through the turn SideGraspNode planned.
class TwistNode : public StatefulActionNode
{
public:
  TwistNode(const std::string& name, const NodeConfig& config, SideGraspTwistStrategy* owner)
      : StatefulActionNode(name, config), owner_(owner)
  {
  }
  static PortsList providedPorts() { return {}; }

protected:
  NodeStatus onStart() override
  {
    if (!(owner_->plannedTwistRad() > 0.0) || !owner_->holdsOwnGrasp())
    {
      owner_->noteFailure("no turn was planned for a grasp of this strategy");
      return NodeStatus::FAILURE;
    }
    const MotionPlan& plan = owner_->plannedTwist();
    const std::string why = owner_->arm().start(plan.positions, plan.times_from_start_s);
    if (!why.empty())
    {
      owner_->noteFailure("the arm refused the turn: " + why);
      return NodeStatus::FAILURE;
    }
    return NodeStatus::RUNNING;
  }

  NodeStatus onRunning() override
  {
    const MotionStatus st = owner_->arm().status();
    if (st.state == MotionStatus::State::RUNNING)
      return NodeStatus::RUNNING;
    if (st.state == MotionStatus::State::SUCCEEDED)
    {
      noteTurned(1.0);
      return NodeStatus::SUCCESS;
    }
    owner_->hold().valid = false;  // where the tool stopped is not known: regrasp next time
    owner_->noteFailure("the turn stopped: " + st.message);
    return NodeStatus::FAILURE;
  }

  void onHalted() override
  {
    const double progress = owner_->arm().status().progress;
    owner_->arm().cancel();
    // The plan is timed at a constant angular speed, so the time's fraction is the angle's.
    noteTurned(progress);
  }

private:
  void noteTurned(double fraction)
  {
    SideGraspTwistStrategy::Hold& hold = owner_->hold();
    hold.tool_pose_base =
        turned(hold.device_pose_base, hold.tool_pose_base, owner_->direction() * owner_->plannedTwistRad() * fraction);
    owner_->plannedTwistRad() = 0.0;
  }

  SideGraspTwistStrategy* owner_;
};
}  // namespace

std::string SideGraspTwistStrategy::subtreeXml() const
{
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"" + subtreeId() + "\"><Sequence><" + nodeId("Grasp") + "/><" +
         nodeId("Twist") + "/></Sequence></BehaviorTree></root>";
}

MotionPlanRequest SideGraspTwistStrategy::twistRequest(const Eigen::Isometry3d& device_pose_base,
                                                       const Eigen::Isometry3d& tool_pose_base, double angle_rad,
                                                       const std::vector<double>& start_q) const
{
  MotionPlanRequest request;
  request.kind = MotionPlanRequest::Kind::CARTESIAN;
  request.start_q = start_q;
  request.allowed_contact = device_;
  request.linear_speed_m_s = 1.0;  // the angular speed sets the timing
  request.angular_speed_rad_s = twist_speed_rad_s_;
  request.waypoints = motion_requests::twistWaypoints(tool_pose_base, device_pose_base.translation(),
                                                      device_pose_base.linear().col(2), direction_ * angle_rad);
  return request;
}

bool SideGraspTwistStrategy::holdsOwnGrasp() const
{
  return hold_.valid && strategies::holdsOwnGrasp(*gripper_, this);
}

void SideGraspTwistStrategy::noteOwnGrasp()
{
  noteGraspOwner(*gripper_, this);
}

void SideGraspTwistStrategy::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  device_ = params.require<std::string>("device");
  direction_ = params.get<double>("direction", direction_);
  twist_rad_ = params.get<double>("twist_rad", twist_rad_);
  min_twist_rad_ = params.get<double>("min_twist_rad", min_twist_rad_);
  twist_speed_rad_s_ = params.get<double>("twist_speed_rad_s", twist_speed_rad_s_);
  grasp_radius_m_ = params.get<double>("grasp_radius_m", grasp_radius_m_);
  tilt_rad_ = params.get<double>("tilt_rad", tilt_rad_);
  rim_candidates_ = params.get<int>("rim_candidates", rim_candidates_);
  grip_effort_nm_ = params.get<double>("grip_effort_nm", grip_effort_nm_);
  approach_offset_m_ = params.get<double>("approach_offset_m", approach_offset_m_);
  approach_speed_factor_ = params.get<double>("approach_speed_factor", approach_speed_factor_);
  grasp_speed_m_s_ = params.get<double>("grasp_speed_m_s", grasp_speed_m_s_);
  min_perception_quality_ = params.get<double>("min_perception_quality", min_perception_quality_);
  view_distance_m_ = params.get<double>("view_distance_m", view_distance_m_);
  if (!(view_distance_m_ > 0.0))
    throw RuntimeError(describe() + ": view_distance_m is " + std::to_string(view_distance_m_) + "; expected > 0");
  if (std::fabs(std::fabs(direction_) - 1.0) > 1e-12)
    throw RuntimeError(describe() + ": direction is " + std::to_string(direction_) + "; expected +1 or -1");
  if (!(min_twist_rad_ > 0.0) || !(twist_rad_ >= min_twist_rad_) || !(twist_speed_rad_s_ > 0.0) ||
      !(grasp_radius_m_ > 0.0) || !(std::fabs(tilt_rad_) < M_PI / 2) || rim_candidates_ < 0 ||
      !(grip_effort_nm_ > 0.0) || !(approach_offset_m_ > 0.0) || !(approach_speed_factor_ > 0.0) ||
      approach_speed_factor_ > 1.0 || !(grasp_speed_m_s_ > 0.0) || min_perception_quality_ < 0.0 ||
      min_perception_quality_ > 1.0)
    throw RuntimeError(describe() +
                       ": expected min_twist_rad > 0, twist_rad >= min_twist_rad, twist_speed_rad_s, "
                       "grasp_radius_m, grip_effort_nm, approach_offset_m and grasp_speed_m_s > 0, |tilt_rad| < "
                       "pi/2, rim_candidates >= 0, approach_speed_factor in (0, 1], min_perception_quality in [0, 1]");
  const std::string what = describe() + " (device=\"" + device_ + "\")";
  arm_ = resources.getShared<ArmMotion>(what);
  gripper_ = resources.getShared<GripperControl>(what);
  perception_ = resources.getShared<DevicePerception>(what);
  planner_ = resources.getShared<MotionPlanner>(what);
}

void SideGraspTwistStrategy::onRegisterNodes(NodeFactory& factory)
{
  SideGraspTwistStrategy* self = this;
  factory.registerBuilder(makeManifest<SideGraspNode>(nodeId("Grasp"),
                                                      "perceives the handle, plans and makes the "
                                                      "side grasp that allows the longest turn"),
                          [self](const std::string& name, const NodeConfig& config)
                          { return std::make_unique<SideGraspNode>(name, config, self); });
  factory.registerBuilder(makeManifest<TwistNode>(nodeId("Twist"), "turns the held handle about the stem"),
                          [self](const std::string& name, const NodeConfig& config)
                          { return std::make_unique<TwistNode>(name, config, self); });
}

}  // namespace adaptive_bt::strategies
