#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "adaptive_bt/core/clock.h"
#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::lockstep
{
/// The tree's clock in lockstep: simulated time.
class SimClock : public Clock
{
public:
  explicit SimClock(std::shared_ptr<const sim::Simulator> sim) : sim_(std::move(sim)) {}
  Duration now() const override
  {
    return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(sim_->now()));
  }

private:
  std::shared_ptr<const sim::Simulator> sim_;
};

/// The simulator's trajectory executor state as a MotionStatus state.
inline MotionStatus::State toMotionState(sim::TrajectoryExecutor::State state)
{
  switch (state)
  {
    case sim::TrajectoryExecutor::State::RUNNING:
      return MotionStatus::State::RUNNING;
    case sim::TrajectoryExecutor::State::SUCCEEDED:
      return MotionStatus::State::SUCCEEDED;
    case sim::TrajectoryExecutor::State::ABORTED:
      return MotionStatus::State::FAILED;
    case sim::TrajectoryExecutor::State::CANCELED:
      return MotionStatus::State::CANCELED;
    case sim::TrajectoryExecutor::State::IDLE:
      break;
  }
  return MotionStatus::State::IDLE;
}
/// The simulator's joint-state sensor as a JointStateSource, for plugins run in lockstep.
/// latest() converts the simulator's reading once per simulated step (cached by stamp), so a
/// tick that asks many times pays once; a stale or missing reading keeps its old stamp.
class SimJointStateSource : public JointStateSource
{
public:
  explicit SimJointStateSource(std::shared_ptr<const sim::Simulator> sim) : sim_(std::move(sim)) {}

  const JointStateReading& latest() const override
  {
    const auto& r = sim_->reading();
    if (r.stamp_s != cached_.stamp_s || cached_.names.size() != r.names.size())
    {
      cached_.stamp_s = r.stamp_s;
      cached_.names = r.names;
      cached_.position_rad.assign(r.position_rad.data(), r.position_rad.data() + r.position_rad.size());
      cached_.velocity_rad_s.assign(r.velocity_rad_s.data(), r.velocity_rad_s.data() + r.velocity_rad_s.size());
      cached_.effort_nm.assign(r.effort_nm.data(), r.effort_nm.data() + r.effort_nm.size());
    }
    return cached_;
  }

private:
  std::shared_ptr<const sim::Simulator> sim_;
  mutable JointStateReading cached_;
};

/// One device of the simulator as a DeviceStateSource: a valve's handle rotation (closing
/// positive) or an e-stop's stroke and latch, stamped with the simulated time.
class SimDeviceStateSource : public DeviceStateSource
{
public:
  SimDeviceStateSource(std::shared_ptr<sim::Simulator> sim, std::string device)
      : sim_(std::move(sim)), device_(std::move(device))
  {
    for (const auto& v : sim_->config().valves)
      is_valve_ = is_valve_ || v.params.name == device_;
    if (!is_valve_)
      sim_->estop(device_);  // throws, naming the device, when the scene has neither
  }

  DeviceReading latest() const override
  {
    DeviceReading d;
    d.stamp_s = sim_->now();
    if (is_valve_)
      d.rotation_rad = sim_->valve(device_).angle();
    else
    {
      const sim::EStop& e = sim_->estop(device_);
      d.stroke_m = e.stroke();
      d.engaged = e.isLatched();
    }
    return d;
  }

private:
  std::shared_ptr<sim::Simulator> sim_;
  std::string device_;
  bool is_valve_ = false;
};

/// The simulator's trajectory executor as ArmMotion.
class SimArmMotion : public ArmMotion
{
public:
  explicit SimArmMotion(std::shared_ptr<sim::Simulator> sim) : sim_(std::move(sim))
  {
    for (const auto& j : sim_->arm().joints())
      names_.push_back(j.name);
  }
  const std::vector<std::string>& jointNames() const override { return names_; }
  std::vector<double> currentPositions() const override
  {
    return std::vector<double>(sim_->q().data(), sim_->q().data() + sim_->q().size());
  }
  std::pair<double, double> jointLimits(size_t index) const override
  {
    const auto& j = sim_->arm().joints().at(index);
    return { j.lower_rad, j.upper_rad };
  }
  std::string start(const std::vector<std::vector<double>>& positions, const std::vector<double>& times) override
  {
    if (positions.size() != times.size())
      return "positions and times differ in length";
    std::vector<sim::TrajectoryPoint> points;
    for (size_t k = 0; k < positions.size(); ++k)
      points.push_back(
          { Eigen::Map<const Eigen::VectorXd>(positions[k].data(), Eigen::Index(positions[k].size())), times[k] });
    return sim_->startTrajectory(points);
  }
  MotionStatus status() const override
  {
    MotionStatus s;
    auto& ex = sim_->executor();
    s.state = toMotionState(ex.state());
    s.progress = ex.progress(sim_->now());
    s.message = ex.abortReason();
    return s;
  }
  void cancel() override { sim_->executor().cancel(); }

private:
  std::shared_ptr<sim::Simulator> sim_;
  std::vector<std::string> names_;
};

/// The simulator's gripper as GripperControl.
class SimGripper : public GripperControl
{
public:
  explicit SimGripper(std::shared_ptr<sim::Simulator> sim) : sim_(std::move(sim)) {}
  void command(bool close, double max_effort_nm) override { sim_->commandGripper(close, max_effort_nm); }
  bool isGrasping() const override { return sim_->graspKind() != sim::Simulator::GraspKind::NONE; }
  double position() const override { return sim_->gripperAngle(); }

private:
  std::shared_ptr<sim::Simulator> sim_;
};

}  // namespace adaptive_bt::lockstep
