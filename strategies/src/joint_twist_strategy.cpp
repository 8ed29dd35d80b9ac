#include "adaptive_bt/strategies/joint_twist_strategy.h"

#include <algorithm>
#include <cmath>

namespace adaptive_bt::strategies
{
namespace
{
/// Phases of one attempt: an optional regrasp (open, wind back, close), then the twist.
class TwistNode : public StatefulActionNode
{
public:
  TwistNode(const std::string& name, const NodeConfig& config, const JointTwistStrategy* owner)
      : StatefulActionNode(name, config), owner_(owner)
  {
  }
  static PortsList providedPorts() { return {}; }

protected:
  NodeStatus onStart() override
  {
    const double room = roomToTwist();
    if (room >= owner_->twistRad() - 1e-6)
      return startTwist();
    owner_->gripper().command(false, owner_->gripEffortNm());
    phase_ = Phase::OPENING;
    settle_ = 0;
    return NodeStatus::RUNNING;
  }

  NodeStatus onRunning() override
  {
    GripperControl& g = owner_->gripper();
    switch (phase_)
    {
      case Phase::OPENING:
        if (!settled(g.position()))
          return NodeStatus::RUNNING;
        return startWindBack();
      case Phase::WINDING:
      {
        const MotionStatus st = owner_->arm().status();
        if (st.state == MotionStatus::State::RUNNING)
          return NodeStatus::RUNNING;
        if (st.state != MotionStatus::State::SUCCEEDED)
          return NodeStatus::FAILURE;
        g.command(true, owner_->gripEffortNm());
        phase_ = Phase::CLOSING;
        settle_ = 0;
        return NodeStatus::RUNNING;
      }
      case Phase::CLOSING:
        if (!settled(g.position()))
          return NodeStatus::RUNNING;
        if (!g.isGrasping())
          return NodeStatus::FAILURE;  // the regrasp missed the handle
        return roomToTwist() >= 1e-3 ? startTwist() : NodeStatus::FAILURE;
      case Phase::TWISTING:
        switch (owner_->arm().status().state)
        {
          case MotionStatus::State::SUCCEEDED:
            return NodeStatus::SUCCESS;
          case MotionStatus::State::RUNNING:
            return NodeStatus::RUNNING;
          default:
            return NodeStatus::FAILURE;
        }
    }
    return NodeStatus::FAILURE;
  }

  void onHalted() override { owner_->arm().cancel(); }

private:
  enum class Phase
  {
    OPENING,
    WINDING,
    CLOSING,
    TWISTING
  };

  /// How far the joint can still turn in the twisting direction, within the margin.
  double roomToTwist() const
  {
    const std::vector<double> q = owner_->arm().currentPositions();
    const auto [lo, hi] = owner_->arm().jointLimits(owner_->jointIndex());
    const double qj = q[owner_->jointIndex()];
    return owner_->direction() > 0 ? (hi - owner_->limitMarginRad()) - qj : qj - (lo + owner_->limitMarginRad());
  }

  /// The gripper stopped moving (a few ticks without change).
  bool settled(double position)
  {
    settle_ = std::fabs(position - last_position_) < 1e-9 ? settle_ + 1 : 0;
    last_position_ = position;
    return settle_ >= 5;
  }

  NodeStatus startTwist()
  {
    ArmMotion& arm = owner_->arm();
    std::vector<double> q = arm.currentPositions();
    const size_t j = owner_->jointIndex();
    const double angle = std::min(owner_->twistRad(), roomToTwist());
    if (angle < 1e-3)
      return NodeStatus::FAILURE;
    q[j] += owner_->direction() * angle;
    phase_ = Phase::TWISTING;
    return arm.start({ q }, { angle / owner_->speedRadS() }).empty() ? NodeStatus::RUNNING : NodeStatus::FAILURE;
  }

  NodeStatus startWindBack()
  {
    ArmMotion& arm = owner_->arm();
    std::vector<double> q = arm.currentPositions();
    const size_t j = owner_->jointIndex();
    const auto [lo, hi] = arm.jointLimits(j);
    const double target = owner_->direction() > 0 ? lo + owner_->limitMarginRad() : hi - owner_->limitMarginRad();
    const double angle = std::fabs(target - q[j]);
    q[j] = target;
    phase_ = Phase::WINDING;
    return arm.start({ q }, { std::max(angle, 1e-3) / owner_->windSpeedRadS() }).empty() ? NodeStatus::RUNNING
                                                                                         : NodeStatus::FAILURE;
  }

  const JointTwistStrategy* owner_;
  Phase phase_ = Phase::TWISTING;
  int settle_ = 0;
  double last_position_ = 0.0;
};
}  // namespace

std::string JointTwistStrategy::subtreeXml() const
{
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"" + subtreeId() + "\"><" + nodeId("Twist") +
         "/></BehaviorTree></root>";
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
}

void JointTwistStrategy::onRegisterNodes(NodeFactory& factory)
{
  const JointTwistStrategy* self = this;
  factory.registerBuilder(makeManifest<TwistNode>(nodeId("Twist"), "turns " + joint_ + " through a bounded angle"),
                          [self](const std::string& name, const NodeConfig& config)
                          { return std::make_unique<TwistNode>(name, config, self); });
}

}  // namespace adaptive_bt::strategies
