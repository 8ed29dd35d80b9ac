#pragma once

// A scripted stand-in for the robot and a needle valve, for the adaptive layer's tests: no
// simulator, but efforts that follow from a torque curve, so the behaviours under test come
// out of data rather than flags. Units: rad, s, Nm.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::test
{
struct ValveWorld : public JointStateSource
{
  // Valve: closing rotation theta (rad); tight at theta_tight.
  double theta_rad = 0.0;
  double theta_tight_rad = 4.0;
  double seating_start_rad = 3.6;  // running friction below, a steep ramp above
  double friction_nm = 1.0;
  double seated_torque_nm = 25.0;  // at theta_tight
  double breakaway_nm = 20.0;      // to open a seated valve
  double breakaway_zone_rad = 0.1;

  // Twist command of the running strategy.
  bool twisting = false;
  double direction = 1.0;  // +1 closes
  double rate_rad_s = 0.0;
  int joint = 0;  // 0 wrist, 1 elbow
  double lever = 1.0;
  std::vector<double> hard_limit_nm = { 15.0, 60.0 };
  std::vector<double> gravity_nm = { 0.5, 3.0 };
  int damage_events = 0;
  double applied_nm = 0.0;
  double torque_slew_nm_s = 100.0;

  double now_s = 0.0;
  int tick = 0;
  /// The joint-state stream stands still (a sensor that stopped): readings keep their stamp.
  bool readings_frozen = false;
  JointStateReading reading;
  std::vector<std::string> log;

  ValveWorld()
  {
    reading.names = { "wrist", "elbow" };
    reading.effort_nm = gravity_nm;
    reading.position_rad = { 0.0, 0.0 };
    reading.velocity_rad_s = { 0.0, 0.0 };
    reading.stamp_s = 0.0;
  }

  double requiredTorque(double dir) const
  {
    if (dir > 0)
    {
      if (theta_rad >= theta_tight_rad)
        return std::numeric_limits<double>::infinity();
      if (theta_rad < seating_start_rad)
        return friction_nm;
      return friction_nm +
             (seated_torque_nm - friction_nm) * (theta_rad - seating_start_rad) / (theta_tight_rad - seating_start_rad);
    }
    return theta_rad > theta_tight_rad - breakaway_zone_rad ? breakaway_nm : friction_nm;
  }

  /// One control step. The joint winds its torque up towards what the valve demands at a
  /// finite rate (servo stiffness), and the valve turns once the applied torque meets the
  /// demand; a demand beyond the joint's hard limit is a damage event.
  void step(double dt_s)
  {
    now_s += dt_s;
    const JointStateReading last_published = reading;
    reading.effort_nm = gravity_nm;
    if (twisting)
    {
      const double demand_nm = requiredTorque(direction) * lever;
      if (applied_nm < demand_nm)
        applied_nm = std::min(demand_nm, applied_nm + torque_slew_nm_s * dt_s);
      else
        applied_nm = demand_nm;
      if (applied_nm > hard_limit_nm[size_t(joint)])
      {
        applied_nm = hard_limit_nm[size_t(joint)];
        ++damage_events;
      }
      else if (applied_nm >= demand_nm - 1e-12)
      {
        theta_rad += direction * rate_rad_s * dt_s;
        if (direction > 0)
          theta_rad = std::min(theta_rad, theta_tight_rad);
      }
      reading.effort_nm[size_t(joint)] += applied_nm;
    }
    else
    {
      applied_nm = 0.0;
    }
    reading.stamp_s = now_s;
    if (readings_frozen)
      reading = last_published;  // the world moved on; nobody hears of it
  }

  const JointStateReading& latest() const override { return reading; }
  DeviceReading latestDevice() const
  {
    DeviceReading d;
    d.stamp_s = now_s;
    d.rotation_rad = theta_rad;
    return d;
  }
};

/// DeviceStateSource view of the world (JointStateSource and DeviceStateSource both have latest()).
struct ValveDevice : public DeviceStateSource
{
  explicit ValveDevice(std::shared_ptr<ValveWorld> w) : world(std::move(w)) {}
  DeviceReading latest() const override { return world->latestDevice(); }
  std::shared_ptr<ValveWorld> world;
};

/// The device pose limit of a grasp: the handle may turn at most `pose_limit_rad` from where it
/// was grasped; beyond that the strategy must let go and regrasp.
class PoseLimitCondition : public Condition
{
public:
  explicit PoseLimitCondition(std::shared_ptr<ValveWorld> w) : world_(std::move(w)) {}
  ConditionKind kind() const override { return ConditionKind::STRATEGY; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry&) override
  {
    limit_rad_ = params.require<double>("pose_limit_rad");
  }
  void onResetForAttempt() override { start_rad_ = world_->theta_rad; }
  ConditionResult onCheck(const ConditionContext&) override
  {
    if (std::fabs(world_->theta_rad - start_rad_) <= limit_rad_)
      return {};
    return { false, "the handle turned beyond the grasp's range" };
  }
  ReattemptCause defaultReattemptCause() const override { return ReattemptCause::REGRASP; }

private:
  std::shared_ptr<ValveWorld> world_;
  double limit_rad_ = 1.0;
  double start_rad_ = 0.0;
};

/// A strategy stand-in: approach (overhead), then twist at a rate through at most
/// max_twist_rad, loading one joint through a lever.
class TestTwistStrategy : public Strategy
{
public:
  explicit TestTwistStrategy(std::shared_ptr<ValveWorld> world) : world_(std::move(world)) {}

  std::string subtreeXml() const override
  {
    return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"" + subtreeId() + "\"><Sequence><" + nodeId("Twist") +
           "/></Sequence></BehaviorTree></root>";
  }

  class TwistNode : public StatefulActionNode
  {
  public:
    TwistNode(const std::string& name, const NodeConfig& config, TestTwistStrategy* owner)
        : StatefulActionNode(name, config), owner_(owner)
    {
    }
    static PortsList providedPorts() { return {}; }

  protected:
    NodeStatus onStart() override
    {
      started_s_ = owner_->world_->now_s;
      twisting_ = false;
      owner_->world_->log.push_back("start(" + owner_->name() + ")@" + std::to_string(owner_->world_->tick));
      return NodeStatus::RUNNING;
    }
    NodeStatus onRunning() override
    {
      ValveWorld& w = *owner_->world_;
      w.log.push_back("run(" + owner_->name() + ")@" + std::to_string(w.tick));
      if (!twisting_)
      {
        if (w.now_s - started_s_ + 1e-9 < owner_->overhead_s_)
          return NodeStatus::RUNNING;
        twisting_ = true;
        theta_start_ = w.theta_rad;
        w.twisting = true;
        w.direction = owner_->direction_;
        w.rate_rad_s = owner_->rate_rad_s_;
        w.joint = owner_->joint_;
        w.lever = owner_->lever_;
        return NodeStatus::RUNNING;
      }
      if (std::fabs(w.theta_rad - theta_start_) >= owner_->max_twist_rad_ - 1e-9)
      {
        w.twisting = false;
        return NodeStatus::SUCCESS;
      }
      return NodeStatus::RUNNING;
    }
    void onHalted() override
    {
      owner_->world_->twisting = false;
      owner_->world_->log.push_back("halt(" + owner_->name() + ")@" + std::to_string(owner_->world_->tick));
    }

  private:
    TestTwistStrategy* owner_;
    double started_s_ = 0.0;
    double theta_start_ = 0.0;
    bool twisting_ = false;
  };

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry&) override
  {
    rate_rad_s_ = params.require<double>("rate_rad_s");
    max_twist_rad_ = params.require<double>("max_twist_rad");
    overhead_s_ = params.require<double>("overhead_s");
    joint_ = params.require<std::string>("load_joint") == "wrist" ? 0 : 1;
    lever_ = params.get<double>("lever", 1.0);
    direction_ = params.get<std::string>("direction", "close") == "close" ? 1.0 : -1.0;
    pose_limit_rad_ = params.get<double>("pose_limit_rad", 0.0);
  }
  std::vector<OwnCondition> ownConditions() const override
  {
    if (pose_limit_rad_ <= 0.0)
      return {};
    ParameterMap p;
    p.set("pose_limit_rad", formatDouble(pose_limit_rad_));
    return { { "pose_limit", std::make_shared<PoseLimitCondition>(world_), p } };
  }
  void onRegisterNodes(NodeFactory& factory) override
  {
    TestTwistStrategy* self = this;
    factory.registerBuilder(makeManifest<TwistNode>(nodeId("Twist")),
                            [self](const std::string& name, const NodeConfig& config)
                            { return std::make_unique<TwistNode>(name, config, self); });
  }

private:
  std::shared_ptr<ValveWorld> world_;
  double rate_rad_s_ = 1.0;
  double max_twist_rad_ = 1.0;
  double overhead_s_ = 1.0;
  int joint_ = 0;
  double lever_ = 1.0;
  double direction_ = 1.0;
  double pose_limit_rad_ = 0.0;
};

/// Task condition: the valve is tight (ground truth of the stand-in world).
class ValveTightCondition : public Condition
{
public:
  explicit ValveTightCondition(std::shared_ptr<ValveWorld> w) : world_(std::move(w)) {}
  ConditionKind kind() const override { return ConditionKind::TASK; }

protected:
  void onConfigure(const ParameterMap&, const ResourceRegistry&) override {}
  ConditionResult onCheck(const ConditionContext&) override
  {
    const bool tight = world_->theta_rad >= world_->theta_tight_rad - 1e-9;
    return { tight, tight ? "valve is tight" : "" };
  }

private:
  std::shared_ptr<ValveWorld> world_;
};

/// Task condition: the valve was opened by at least target_rotation_rad since the trial began.
class ValveOpenedCondition : public Condition
{
public:
  explicit ValveOpenedCondition(std::shared_ptr<ValveWorld> w) : world_(std::move(w)) {}
  ConditionKind kind() const override { return ConditionKind::TASK; }
  double start_theta_rad = 0.0;

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry&) override
  {
    target_ = params.require<double>("target_rotation_rad");
  }
  ConditionResult onCheck(const ConditionContext&) override
  {
    const bool open = start_theta_rad - world_->theta_rad >= target_ - 1e-9;
    return { open, open ? "valve opened by the target angle" : "" };
  }

private:
  std::shared_ptr<ValveWorld> world_;
  double target_ = 1.0;
};

}  // namespace adaptive_bt::test
