#include "adaptive_bt/strategies/joint_twist_strategy.h"

#include <algorithm>
#include <cmath>

#include "grasp_owner.h"
#include "gripper_settle.h"
#include "head_on_grasp_node.h"

namespace adaptive_bt::strategies
{
namespace
{
/// Phases of one attempt's twist: an optional regrasp (open, wind back, close), then the twist.
class TwistNode : public StatefulActionNode
{
public:
  TwistNode(const std::string& name, const NodeConfig& config, JointTwistStrategy* owner)
      : StatefulActionNode(name, config), owner_(owner)
  {
  }
  static PortsList providedPorts() { return {}; }

protected:
  NodeStatus onStart() override
  {
    if (owner_->roomToTwist(owner_->arm().currentPositions()) >= owner_->twistRad() - 1e-6)
      return startTwist();
    if (const std::string refusal = owner_->gripper().command(false, owner_->gripEffortNm()); !refusal.empty())
      return fail("the gripper refused to open for the regrasp: " + refusal);
    noteGraspOwner(owner_->gripper(), nullptr);
    phase_ = Phase::OPENING;
    settle_.reset();
    return NodeStatus::RUNNING;
  }

  NodeStatus onRunning() override
  {
    GripperControl& g = owner_->gripper();
    switch (phase_)
    {
      case Phase::OPENING:
        // Still holding means the open command has not reached the jaws yet (under ROS it
        // travels through a message queue): a still gripper is not yet an open one.
        if (!settle_.settled(g.position()) || g.isGrasping())
          return NodeStatus::RUNNING;
        return startWindBack();
      case Phase::PLANNING_WIND:
      {
        MotionPlanner& planner = owner_->planner();
        const MotionPlanner::State state = planner.state();
        if (state == MotionPlanner::State::PLANNING)
          return NodeStatus::RUNNING;
        if (state != MotionPlanner::State::SUCCEEDED || planner.result().positions.empty())
          return fail("no path to turn " + owner_->joint() + " back for the regrasp: " + planner.result().message);
        return startWinding(planner.result().positions);
      }
      case Phase::WINDING:
      {
        const MotionStatus st = owner_->arm().status();
        if (st.state == MotionStatus::State::RUNNING)
          return NodeStatus::RUNNING;
        if (st.state != MotionStatus::State::SUCCEEDED)
          return fail("turning " + owner_->joint() + " back for the regrasp did not arrive: " + st.message);
        if (const std::string refusal = g.command(true, owner_->gripEffortNm()); !refusal.empty())
          return fail("the gripper refused to close for the regrasp: " + refusal);
        noteGraspOwner(g, owner_);
        phase_ = Phase::CLOSING;
        settle_.reset();
        return NodeStatus::RUNNING;
      }
      case Phase::CLOSING:
        if (!settle_.settled(g.position()))
          return NodeStatus::RUNNING;
        if (!g.isGrasping())
          return fail("the regrasp closed on nothing");
        return owner_->roomToTwist(owner_->arm().currentPositions()) >= 1e-3
                   ? startTwist()
                   : fail("no room to twist after the regrasp");
      case Phase::TWISTING:
        switch (owner_->arm().status().state)
        {
          case MotionStatus::State::SUCCEEDED:
            return NodeStatus::SUCCESS;
          case MotionStatus::State::RUNNING:
            return NodeStatus::RUNNING;
          default:
            return fail("the twist stopped: " + owner_->arm().status().message);
        }
    }
    return NodeStatus::FAILURE;
  }

  void onHalted() override
  {
    if (phase_ == Phase::PLANNING_WIND)
      owner_->planner().cancel();
    owner_->arm().cancel();
  }

private:
  enum class Phase
  {
    OPENING,
    PLANNING_WIND,
    WINDING,
    CLOSING,
    TWISTING
  };

  NodeStatus fail(const std::string& why)
  {
    owner_->noteFailure(why);
    return NodeStatus::FAILURE;
  }

  NodeStatus startTwist()
  {
    ArmMotion& arm = owner_->arm();
    std::vector<double> q = arm.currentPositions();
    const size_t j = owner_->jointIndex();
    const double angle = std::min(owner_->twistRad(), owner_->roomToTwist(q));
    if (angle < 1e-3)
      return fail("no room to twist " + owner_->joint());
    q[j] += owner_->direction() * angle;
    phase_ = Phase::TWISTING;
    const std::string why = arm.start({ q }, { angle / owner_->speedRadS() });
    return why.empty() ? NodeStatus::RUNNING : fail("the arm refused the twist: " + why);
  }

  /// Where the jaws meet the bar again: the joint turned back by whole multiples of the
  /// handle's symmetry (the bar has not moved since the jaws let go of it), as far as the range
  /// allows. The twisting joint turns the tool about the stem, so the handle angle measured by
  /// the wrist and the joint's angle move together.
  NodeStatus startWindBack()
  {
    ArmMotion& arm = owner_->arm();
    std::vector<double> q = arm.currentPositions();
    const size_t j = owner_->jointIndex();
    const auto [lo, hi] = arm.jointLimits(j);
    const double margin = owner_->limitMarginRad();
    const double symmetry = owner_->handleSymmetryRad();
    const double back = -owner_->direction();
    int turns = 0;
    while (true)
    {
      const double next = q[j] + back * (turns + 1) * symmetry;
      if (next < lo + margin || next > hi - margin)
        break;
      ++turns;
    }
    if (turns == 0)
      return fail("no room to turn " + owner_->joint() + " back by the handle's symmetry (" + std::to_string(symmetry) +
                  " rad) for a regrasp");
    q[j] += back * turns * symmetry;
    // Planned only when the strategy knows its device: the jaws stay around the handle, so
    // the plan must allow contact with it.
    if (!owner_->hasPlanner() || !owner_->hasSetup())
      return startWinding({ q });
    MotionPlanRequest request;
    request.kind = MotionPlanRequest::Kind::TO_JOINTS;
    request.goal_q = q;
    request.allowed_contact = owner_->device();
    const std::string why = owner_->planner().request(request);
    if (!why.empty())
      return fail("cannot plan the regrasp's turn: " + why);
    phase_ = Phase::PLANNING_WIND;
    return NodeStatus::RUNNING;
  }

  /// Moves through `path` at the wind speed of the most-moving joint (the twisting one).
  NodeStatus startWinding(const std::vector<std::vector<double>>& path)
  {
    ArmMotion& arm = owner_->arm();
    std::vector<double> previous = arm.currentPositions();
    std::vector<double> times;
    double t = 0.0;
    for (const auto& q : path)
    {
      double largest = 0.0;
      for (size_t i = 0; i < q.size() && i < previous.size(); ++i)
        largest = std::max(largest, std::fabs(q[i] - previous[i]));
      t += std::max(largest, 1e-3) / owner_->windSpeedRadS();
      times.push_back(t);
      previous = q;
    }
    phase_ = Phase::WINDING;
    const std::string why = arm.start(path, times);
    return why.empty() ? NodeStatus::RUNNING : fail("the arm refused the regrasp's turn: " + why);
  }

  JointTwistStrategy* owner_;
  Phase phase_ = Phase::TWISTING;
  GripperSettle settle_;
};
}  // namespace

std::string JointTwistStrategy::subtreeXml() const
{
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"" + subtreeId() + "\"><Sequence><" + nodeId("Grasp") + "/><" +
         nodeId("Twist") + "/></Sequence></BehaviorTree></root>";
}

double JointTwistStrategy::roomToTwist(const std::vector<double>& q) const
{
  const auto [lo, hi] = arm_->jointLimits(joint_index_);
  const double qj = q.at(joint_index_);
  return direction_ > 0 ? (hi - limit_margin_rad_) - qj : qj - (lo + limit_margin_rad_);
}

void JointTwistStrategy::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  arm_ = resources.getShared<ArmMotion>(describe());
  gripper_ = resources.getShared<GripperControl>(describe());
  // Winding back unloaded still costs the joint's damping and friction: by default no faster
  // than twisting, so the strategy's effort limit holds for the whole attempt.
  wind_speed_rad_s_ = params.get<double>("wind_speed_rad_s", params.get<double>("speed_rad_s", speed_rad_s_));
  limit_margin_rad_ = params.get<double>("limit_margin_rad", limit_margin_rad_);
  grip_effort_nm_ = params.get<double>("grip_effort_nm", grip_effort_nm_);
  joint_ = params.require<std::string>("joint");
  const auto& names = arm_->jointNames();
  auto it = std::find(names.begin(), names.end(), joint_);
  if (it == names.end())
    throw RuntimeError(describe() + ": the arm has no joint '" + joint_ + "'");
  joint_index_ = size_t(it - names.begin());
  direction_ = params.get<double>("direction", 1.0);
  twist_rad_ = params.get<double>("twist_rad", twist_rad_);
  speed_rad_s_ = params.get<double>("speed_rad_s", speed_rad_s_);
  if (std::fabs(std::fabs(direction_) - 1.0) > 1e-12 || !(twist_rad_ > 0.0) || !(speed_rad_s_ > 0.0) ||
      !(wind_speed_rad_s_ > 0.0) || limit_margin_rad_ < 0.0 || !(grip_effort_nm_ > 0.0))
    throw RuntimeError(describe() +
                       ": direction must be +1 or -1; twist_rad, speed_rad_s, wind_speed_rad_s and "
                       "grip_effort_nm positive; limit_margin_rad not negative");

  device_ = params.get<std::string>("device", "");
  approach_offset_m_ = params.get<double>("approach_offset_m", approach_offset_m_);
  approach_speed_factor_ = params.get<double>("approach_speed_factor", approach_speed_factor_);
  grasp_speed_m_s_ = params.get<double>("grasp_speed_m_s", grasp_speed_m_s_);
  min_perception_quality_ = params.get<double>("min_perception_quality", min_perception_quality_);
  view_distance_m_ = params.get<double>("view_distance_m", view_distance_m_);
  if (!(view_distance_m_ > 0.0))
    throw RuntimeError(describe() + ": view_distance_m is " + std::to_string(view_distance_m_) + "; expected > 0");
  handle_symmetry_rad_ = params.get<double>("handle_symmetry_rad", handle_symmetry_rad_);
  const std::string handle = params.get<std::string>("handle", "bar");
  if (handle != "bar" && handle != "round")
    throw RuntimeError(describe() + ": handle must be 'bar' or 'round', got '" + handle + "'");
  round_head_ = handle == "round";
  if (!(approach_offset_m_ > 0.0) || !(approach_speed_factor_ > 0.0) || approach_speed_factor_ > 1.0 ||
      !(grasp_speed_m_s_ > 0.0) || min_perception_quality_ < 0.0 || min_perception_quality_ > 1.0 ||
      !(handle_symmetry_rad_ > 0.0))
    throw RuntimeError(describe() +
                       ": approach_offset_m, grasp_speed_m_s and handle_symmetry_rad must be positive, "
                       "approach_speed_factor in (0, 1], min_perception_quality in [0, 1]");
  // The planner is used when the host has one (the regrasp's turn too); perception only for
  // the setup, which needs both.
  planner_ = resources.findShared<MotionPlanner>();
  if (hasSetup())
  {
    perception_ = resources.getShared<DevicePerception>(describe() + " (device=\"" + device_ + "\")");
    planner_ = resources.getShared<MotionPlanner>(describe() + " (device=\"" + device_ + "\")");
  }
}

void JointTwistStrategy::onRegisterNodes(NodeFactory& factory)
{
  JointTwistStrategy* self = this;
  factory.registerBuilder(makeManifest<TwistNode>(nodeId("Twist"), "turns " + joint_ + " through a bounded angle"),
                          [self](const std::string& name, const NodeConfig& config)
                          { return std::make_unique<TwistNode>(name, config, self); });
  factory.registerBuilder(
      makeManifest<HeadOnGraspNode>(nodeId("Grasp"), "perceives the handle, plans the approach and grasps it head-on"),
      [self](const std::string& name, const NodeConfig& config)
      { return std::make_unique<HeadOnGraspNode>(name, config, self); });
}

}  // namespace adaptive_bt::strategies
