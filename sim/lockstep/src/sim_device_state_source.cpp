#include "adaptive_bt/lockstep/sim_device_state_source.h"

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
      tracker_.emplace(sim_->arm(), sim_->armBaseWorld().linear().transpose() * v.axis_world);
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
      // The tool's position and roll from the measured joints are off by the joints' noise
      // (0.1 mrad a joint in the shipped scenes: about 0.1 mm and 0.25 mrad at the tool). The
      // robot believes a latch 1 mm past the latch depth and a release 0.02 rad past the reset
      // angle, several times that error, so the head it believes latched (released) is.
      g.latch_margin_m = 0.001;
      g.reset_margin_rad = 0.02;
      button_ = std::make_unique<proprioception::ButtonStrokeTracker>(g, e.latched);
    }
  }
  if (!tracker_ && !is_estop)
    throw std::invalid_argument("the scene has no valve or e-stop named '" + device_ + "'" +
                                (known.empty() ? std::string(" (it has none)") : "; it has: " + known));
}

DeviceReading SimDeviceStateSource::latest() const
{
  DeviceReading d;
  d.stamp_s = sim_->now();
  if (tracker_)
  {
    const sim::Simulator::JointReading& r = sim_->reading();
    // "Holds" is the gripper's own report (SimGripper::isGrasping), as under ROS
    // (GripperControl::isGrasping): not the simulator's knowledge of what it holds.
    const bool holding = sim_->graspKind() != sim::Simulator::GraspKind::NONE;
    tracker_->update(r.stamp_s, r.position_rad, holding);
    d.rotation_rad = tracker_->rotationRad();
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
