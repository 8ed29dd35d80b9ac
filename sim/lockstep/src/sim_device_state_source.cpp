#include "adaptive_bt/lockstep/sim_device_state_source.h"

#include <cmath>
#include <stdexcept>

namespace adaptive_bt::lockstep
{
SimDeviceStateSource::SimDeviceStateSource(std::shared_ptr<sim::Simulator> sim, std::string device)
    : sim_(std::move(sim)), device_(std::move(device))
{
  std::string known;
  for (const auto& v : sim_->config().valves)
  {
    known += (known.empty() ? "" : ", ") + v.params.name;
    if (v.params.name == device_)
    {
      is_valve_ = true;
      valve_axis_base_ = (sim_->armBaseWorld().linear().transpose() * v.axis_world).normalized();
    }
  }
  bool is_estop = false;
  for (size_t i = 0; i < sim_->config().estops.size(); ++i)
  {
    const sim::EStopSpec& e = sim_->config().estops[i];
    known += (known.empty() ? "" : ", ") + e.params.name;
    if (e.params.name == device_ && !is_estop)
    {
      is_estop = true;
      estop_index_ = i;
      proprioception::ButtonGeometry g;
      g.head_radius_m = e.params.head_dia_m / 2.0;
      g.latch_at_m = e.params.latch_at_m;
      g.reset_angle_rad = e.params.reset_angle_rad;
      button_ = std::make_unique<proprioception::ButtonStrokeTracker>(g, e.latched);
    }
  }
  if (!is_valve_ && !is_estop)
    throw std::invalid_argument("the scene has no valve or e-stop named '" + device_ + "'" +
                                (known.empty() ? std::string(" (it has none)") : "; it has: " + known));
}

void SimDeviceStateSource::trackValve() const
{
  const sim::Simulator::JointReading& r = sim_->reading();
  if (r.stamp_s == tracked_stamp_s_)
    return;
  tracked_stamp_s_ = r.stamp_s;
  const Eigen::Index dof = Eigen::Index(sim_->arm().dof());
  const Eigen::Quaterniond tool(sim_->arm().toolPose(r.position_rad.head(dof)).linear());
  const bool holding = (sim_->graspKind() == sim::Simulator::GraspKind::VALVE_HEAD_ON ||
                        sim_->graspKind() == sim::Simulator::GraspKind::VALVE_SIDE) &&
                       sim_->graspedName() == device_;
  if (holding && holding_)
  {
    // The handle turns with the grasped tool: its rotation about the valve's axis since the
    // last reading (right-handed about +axis is closing).
    const Eigen::Quaterniond delta = tool * last_tool_.conjugate();
    double angle = 2.0 * std::atan2(delta.vec().dot(valve_axis_base_), delta.w());
    angle = std::atan2(std::sin(angle), std::cos(angle));
    rotation_rad_ += angle;
  }
  holding_ = holding;
  last_tool_ = tool;
}

DeviceReading SimDeviceStateSource::latest() const
{
  DeviceReading d;
  d.stamp_s = sim_->now();
  if (is_valve_)
  {
    trackValve();
    d.rotation_rad = rotation_rad_;
  }
  else
  {
    trackButton();
    d.stroke_m = button_->strokeM();
    d.engaged = button_->latched();
  }
  return d;
}

void SimDeviceStateSource::trackButton() const
{
  const sim::Simulator::JointReading& r = sim_->reading();
  if (r.stamp_s == button_stamp_s_)
    return;
  button_stamp_s_ = r.stamp_s;
  const Eigen::Index dof = Eigen::Index(sim_->arm().dof());
  const Eigen::Isometry3d tool_base = sim_->arm().toolPose(r.position_rad.head(dof));
  // Where the button is, in the arm's base frame now (the scene places it in the world).
  const sim::EStopSpec& spec = sim_->config().estops[estop_index_];
  const Eigen::Isometry3d base_world = sim_->armBaseWorld().inverse();
  proprioception::ButtonGeometry g = button_->geometry();
  g.cap_base = base_world * spec.cap_world;
  g.axis_out_base = base_world.linear() * spec.axis_out_world;
  button_->setPlacement(g.cap_base, g.axis_out_base);
  button_->update(tool_base, sim_->graspKind() != sim::Simulator::GraspKind::NONE);
}

}  // namespace adaptive_bt::lockstep
