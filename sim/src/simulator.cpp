#include "adaptive_bt/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "adaptive_bt/sim/device_frame.h"

namespace adaptive_bt::sim
{
namespace
{
const Eigen::Vector3d kGravityWorld(0, 0, -9.81);
constexpr double kGripperSpeedRadS = 2.0;
constexpr double kGripperOpenRad = -1.5708;
constexpr double kMaxJawGapM = 0.09;  // jaw gap when fully open

template <typename T>
size_t findByName(const std::vector<T>& v, const std::string& name, const char* kind)
{
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i].params().name == name)
      return i;
  throw std::out_of_range(std::string("the scene has no ") + kind + " named '" + name + "'");
}

}  // namespace

Fault::Type faultTypeFromString(const std::string& t)
{
  if (t == "effort_spike")
    return Fault::Type::EFFORT_SPIKE;
  if (t == "stale_joint_state")
    return Fault::Type::STALE_JOINT_STATE;
  if (t == "missing_joint_state")
    return Fault::Type::MISSING_JOINT_STATE;
  if (t == "nan_reading")
    return Fault::Type::NAN_READING;
  if (t == "perception_dropout")
    return Fault::Type::PERCEPTION_DROPOUT;
  if (t == "wrong_detection")
    return Fault::Type::WRONG_DETECTION;
  if (t == "planner_failure")
    return Fault::Type::PLANNER_FAILURE;
  if (t == "base_push")
    return Fault::Type::BASE_PUSH;
  throw std::invalid_argument("unknown fault type '" + t +
                              "'; expected effort_spike, stale_joint_state, missing_joint_state, nan_reading, "
                              "perception_dropout, wrong_detection, planner_failure or base_push");
}

Simulator::Simulator(SceneConfig config)
    : config_(std::move(config)),
      base_(config_.base, config_.base_pose),
      executor_(config_.arm, config_.trajectory_arrival),
      rng_(config_.seed)
{
  if (!(config_.dt_s > 0.0) || config_.dt_s > 0.05)
    throw std::invalid_argument("scene: dt_s must be in (0, 0.05] s");
  const Eigen::Index n = Eigen::Index(config_.arm.dof());
  if (config_.q_initial.size() == 0)
  {
    config_.q_initial = Eigen::VectorXd::Zero(n);
    if (n == 6)
      config_.q_initial << 0, 1.5, -1.0, -0.54, 0, 0;  // the Z1's "forward"
  }
  if (config_.q_initial.size() != n || !config_.arm.withinLimits(config_.q_initial))
    throw std::invalid_argument(
        "scene: the initial arm configuration is outside the joint limits or has the wrong size");
  q_ = config_.q_initial;
  q_hold_ = q_;
  qd_ = Eigen::VectorXd::Zero(n);
  effort_ = Eigen::VectorXd::Zero(n + 1);
  for (const auto& v : config_.valves)
    valves_.emplace_back(v.params, v.rotation_from_closed_rad);
  for (const auto& e : config_.estops)
    estops_.emplace_back(e.params, e.latched);
  for (const auto& it : config_.items)
  {
    items_.emplace_back(it.params, it.pose_world);
    items_.back().on_support = it.on_support;
  }
  for (auto& v : config_.valves)
  {
    v.axis_world.normalize();
    valve_frames_world_.push_back(deviceFrameWorld(v.hub_world, v.axis_world, tagsAttachedTo(config_, v.params.name)));
  }
  for (auto& e : config_.estops)
    e.axis_out_world.normalize();
  for (const auto& f : config_.faults)
    injectFault(f);
  for (const auto& jp : config_.arm.joints())
    reading_.names.push_back(jp.name);
  reading_.names.push_back("jointGripper");
  tool_position_world_ = plannedToolPoseWorld().translation();
  // Efforts at rest, so the first reading is meaningful.
  effort_.head(n) = config_.arm.gravityTorques(q_, armBaseWorld().linear().transpose() * kGravityWorld);
  updateReading();
}

Valve& Simulator::valve(const std::string& name)
{
  return valves_[findByName(valves_, name, "valve")];
}
EStop& Simulator::estop(const std::string& name)
{
  return estops_[findByName(estops_, name, "e-stop")];
}
GroceryItem& Simulator::item(const std::string& name)
{
  return items_[findByName(items_, name, "item")];
}
const ValveSpec& Simulator::valveSpec(const std::string& name) const
{
  return config_.valves[findByName(valves_, name, "valve")];
}
const Eigen::Isometry3d& Simulator::valveFrameWorld(const std::string& name) const
{
  return valve_frames_world_[findByName(valves_, name, "valve")];
}
Eigen::Vector3d Simulator::valveHandleDirectionWorld(const std::string& name) const
{
  const size_t i = findByName(valves_, name, "valve");
  return handleDirectionWorld(valve_frames_world_[i], valves_[i].angle());
}
std::optional<Eigen::VectorXd> Simulator::headOnGraspConfiguration(const std::string& valve) const
{
  // The tool along the stem into the valve, the handle's bar along the tool's y.
  const Eigen::Isometry3d base_T_world = armBaseWorld().inverse();
  const Eigen::Vector3d x_tool = -(base_T_world.linear() * valveSpec(valve).axis_world).normalized();
  const Eigen::Vector3d bar = base_T_world.linear() * valveHandleDirectionWorld(valve);
  std::optional<Eigen::VectorXd> best;
  for (const double sign : { 1.0, -1.0 })
  {
    const Eigen::Vector3d y_tool = (sign * (bar - bar.dot(x_tool) * x_tool)).normalized();
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.linear().col(0) = x_tool;
    target.linear().col(1) = y_tool;
    target.linear().col(2) = x_tool.cross(y_tool);
    target.translation() = base_T_world * valveSpec(valve).hub_world;
    const auto ik = config_.arm.inverseKinematics(target, q());
    if (ik.converged && config_.arm.withinLimits(ik.q) && (!best || std::fabs(ik.q[5]) < std::fabs((*best)[5])))
      best = ik.q;
  }
  return best;
}

const EStopSpec& Simulator::estopSpec(const std::string& name) const
{
  return config_.estops[findByName(estops_, name, "e-stop")];
}

void Simulator::log(const std::string& type, const std::string& text)
{
  events_.push_back({ time_s_, type, text });
}

std::string Simulator::describe(const DamageEpisode& e)
{
  std::string text = e.joint + " overloaded: peak " + std::to_string(e.peak_demand_nm) + " N·m demanded, hard limit " +
                     std::to_string(e.limit_nm) + " N·m";
  if (e.overloaded_joints.size() > 1)
  {
    text += "; overloaded joints:";
    for (const auto& name : e.overloaded_joints)
      text += " " + name;
  }
  if (!e.ongoing())
    text += "; lasted " + std::to_string(e.end_s - e.start_s) + " s";
  return text;
}

void Simulator::recordOverload(const Eigen::VectorXd& demand)
{
  if (damage_episodes_.empty() || !damage_episodes_.back().ongoing())
  {
    DamageEpisode started;
    started.start_s = time_s_;
    damage_episodes_.push_back(started);
    damage_event_index_ = events_.size();
    log("damage", "");
  }
  DamageEpisode& e = damage_episodes_.back();
  const auto& joints = config_.arm.joints();
  bool changed = false;
  for (size_t i = 0; i < joints.size(); ++i)
  {
    const double demand_nm = std::fabs(demand[Eigen::Index(i)]);
    const double limit_nm = joints[i].effort_limit_nm;
    if (!(demand_nm > limit_nm))
      continue;
    if (std::find(e.overloaded_joints.begin(), e.overloaded_joints.end(), joints[i].name) == e.overloaded_joints.end())
    {
      e.overloaded_joints.push_back(joints[i].name);
      changed = true;
    }
    if (e.joint.empty() || demand_nm / limit_nm > e.peak_demand_nm / e.limit_nm)
    {
      e.joint = joints[i].name;
      e.peak_demand_nm = demand_nm;
      e.limit_nm = limit_nm;
      changed = true;
    }
  }
  if (changed)
    events_[damage_event_index_].text = describe(e);
}

void Simulator::endDamageEpisode()
{
  DamageEpisode& e = damage_episodes_.back();
  e.end_s = time_s_;
  events_[damage_event_index_].text = describe(e);
}

void Simulator::injectFault(const Fault& f)
{
  if (!(f.duration_s >= 0.0) || !std::isfinite(f.start_s))
    throw std::invalid_argument("fault: start_s must be finite and duration_s not negative");
  if (f.joint < -1 || f.joint > int(config_.arm.dof()))
    throw std::invalid_argument("fault: joint index " + std::to_string(f.joint) + " out of range");
  faults_.push_back(f);
  fault_started_.push_back(false);
}

bool faultActiveAt(const std::vector<Fault>& faults, Fault::Type type, double time_s, int joint)
{
  for (const auto& f : faults)
    if (f.type == type && time_s >= f.start_s && time_s < f.start_s + f.duration_s &&
        (joint == -2 || f.joint == -1 || f.joint == joint))
      return true;
  return false;
}

bool Simulator::faultActive(Fault::Type type, int joint) const
{
  return faultActiveAt(faults_, type, time_s_, joint);
}

std::string Simulator::startTrajectory(const std::vector<TrajectoryPoint>& points)
{
  return executor_.start(points, q_, time_s_);
}

void Simulator::commandGripper(bool close, double max_effort_nm)
{
  if (!std::isfinite(max_effort_nm) || max_effort_nm < 0.0)
    throw std::invalid_argument("gripper: max effort must be a non-negative number");
  gripper_close_ = close;
  gripper_max_effort_nm_ = std::min(max_effort_nm, config_.arm.joints().back().effort_limit_nm);
  if (close)
    tryGrasp();
  else if (grasp_.kind != GraspKind::NONE)
  {
    if (grasp_.kind == GraspKind::ITEM)
    {
      GroceryItem& it = items_[grasp_.index];
      it.held = false;
      it.carried = false;
      it.rest_position_world = it.pose().translation();
    }
    log("release", grasp_.name);
    grasp_ = Grasp();
  }
}

double Simulator::gripForceN() const
{
  return gripper_effort_nm_ / config_.jaw_lever_m;
}

Eigen::Isometry3d Simulator::plannedToolPoseWorld() const
{
  return armBaseWorld() * config_.arm.toolPose(q_);
}

Eigen::Isometry3d Simulator::toolPoseWorld() const
{
  return base_.deflectedMount(mount_wrench_world_) * config_.arm.toolPose(q_);
}

double Simulator::endEffectorDeviationM() const
{
  return (toolPoseWorld().translation() - plannedToolPoseWorld().translation()).norm();
}

double Simulator::twistAbout(const Eigen::Quaterniond& now, const Eigen::Vector3d& axis) const
{
  // Swing-twist decomposition: the rotation since the grasp about `axis`. A quaternion and
  // its negation are the same rotation, so the raw angle is only known modulo 2π: unwrap it
  // to the value closest to the last committed twist (a multi-turn twist stays continuous).
  const Eigen::Quaterniond rel = now * grasp_.tool_orientation_at_grasp.conjugate();
  double raw = 2.0 * std::atan2(rel.vec().dot(axis), rel.w());
  raw = std::atan2(std::sin(raw), std::cos(raw));
  return raw + 2.0 * M_PI * std::round((grasp_.last_twist - raw) / (2.0 * M_PI));
}

void Simulator::tryGrasp()
{
  if (grasp_.kind != GraspKind::NONE)
    return;
  const Eigen::Isometry3d tool = plannedToolPoseWorld();
  const Eigen::Vector3d p = tool.translation();
  const Eigen::Vector3d x_tool = tool.linear().col(0);
  const double tol = config_.grasp_tolerance_m;
  // Where the grasp really lands: perception and positioning are not exact.
  const double offset = config_.sensors.grasp_offset_m * unit_normal_(rng_);
  for (size_t i = 0; i < valves_.size(); ++i)
  {
    const ValveSpec& spec = config_.valves[i];
    const Eigen::Vector3d d = p - spec.hub_world;
    const double along = d.dot(spec.axis_world);
    const double radial = (d - along * spec.axis_world).norm();
    if (std::fabs(along) > tol)
      continue;
    Grasp g;
    g.name = spec.params.name;
    g.index = i;
    g.tool_orientation_at_grasp = Eigen::Quaterniond(tool.linear());
    g.device_angle_at_grasp = valves_[i].angle();
    if (radial < tol && std::fabs(x_tool.dot(spec.axis_world)) > 0.9)
    {
      // The bar must lie between the jaws (along the tool's y), modulo the handle's symmetry:
      // a T-bar looks the same turned by half a turn, and so does its grip.
      const Eigen::Vector3d bar = handleDirectionWorld(valve_frames_world_[i], valves_[i].angle());
      const double misalignment = std::acos(std::min(1.0, std::fabs(bar.dot(tool.linear().col(1)))));
      if (spec.params.handle != "handwheel" && misalignment > config_.grasp_alignment_tolerance_rad)
      {
        log("grasp",
            spec.params.name + " missed: the jaws are " + std::to_string(misalignment) + " rad off the handle's bar");
        continue;
      }
      g.kind = GraspKind::VALVE_HEAD_ON;
    }
    else if (std::fabs(radial - spec.params.handle_radius_m) < tol)
    {
      g.kind = GraspKind::VALVE_SIDE;
      g.lever_m = std::max(0.005, radial + offset);
    }
    else
      continue;
    grasp_ = g;
    log("grasp",
        g.name + (g.kind == GraspKind::VALVE_HEAD_ON ? " head-on"
                                                     : " side, " + std::to_string(g.lever_m) + " m from the stem"));
    return;
  }
  for (size_t i = 0; i < estops_.size(); ++i)
  {
    const EStopSpec& spec = config_.estops[i];
    const Eigen::Vector3d d = p - spec.cap_world;
    const double along = d.dot(spec.axis_out_world);
    const double radial = (d - along * spec.axis_out_world).norm();
    if (radial < spec.params.head_dia_m / 2 && along < tol && along > -spec.params.stop_at_m - tol)
    {
      grasp_.kind = GraspKind::ESTOP;
      grasp_.name = spec.params.name;
      grasp_.index = i;
      grasp_.tool_orientation_at_grasp = Eigen::Quaterniond(tool.linear());
      grasp_.device_angle_at_grasp = estops_[i].twist();
      log("grasp", grasp_.name);
      return;
    }
  }
  for (size_t i = 0; i < items_.size(); ++i)
  {
    GroceryItem& it = items_[i];
    if ((it.pose().translation() - p).norm() < tol + std::fabs(offset) && !it.dropped)
    {
      grasp_.kind = GraspKind::ITEM;
      grasp_.name = it.params().name;
      grasp_.index = i;
      it.held = true;
      // The jaws close on it where it rests: on a support it is carried once the tool moves off
      // that point; without one at once.
      it.carried = !it.on_support;
      it.rest_position_world = p;
      log("grasp", grasp_.name);
      return;
    }
  }
}

void Simulator::step()
{
  const double dt = config_.dt_s;
  const ArmModel& arm = config_.arm;
  const Eigen::Index n = Eigen::Index(arm.dof());

  for (size_t k = 0; k < faults_.size(); ++k)
    if (!fault_started_[k] && time_s_ >= faults_[k].start_s)
    {
      fault_started_[k] = true;
      if (faults_[k].type == Fault::Type::BASE_PUSH)
        base_.push(faults_[k].wrench, faults_[k].duration_s);
      log("fault", "fault " + std::to_string(k) + " starts");
    }
  base_.step(dt);

  // Setpoint and joint servo (velocity-, acceleration- and position-limited).
  Eigen::VectorXd& q_des = q_des_;
  Eigen::VectorXd& qd_des = qd_des_;
  Eigen::VectorXd& qd_cmd = qd_cmd_;
  Eigen::VectorXd& q_next = q_next_;
  q_des = q_hold_;
  const bool was_active = executor_.isActive();
  executor_.setpoint(time_s_ + dt, q_des, qd_des);
  if (was_active)
    q_hold_ = q_des;
  qd_cmd = qd_des + config_.servo_gain_per_s * (q_des - q_);
  q_next = q_;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const auto& jp = arm.joints()[size_t(i)];
    const double dv = config_.acceleration_limit_rad_s2 * dt;
    qd_cmd[i] = std::clamp(qd_cmd[i], -jp.velocity_limit_rad_s, jp.velocity_limit_rad_s);
    qd_cmd[i] = std::clamp(qd_cmd[i], qd_[i] - dv, qd_[i] + dv);
    q_next[i] = std::clamp(q_[i] + qd_cmd[i] * dt, jp.lower_rad, jp.upper_rad);
    qd_cmd[i] = (q_next[i] - q_[i]) / dt;
  }

  // The wrench the grasped thing would exert on the tool at q_next (world frame).
  const Eigen::Isometry3d mount = armBaseWorld();
  arm.frames(q_next, frames_);
  const auto& frames = frames_;
  const Eigen::Isometry3d tool_world = mount * frames.back();
  const Eigen::Vector3d p_tool = tool_world.translation();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double valve_next = 0.0, valve_omega = 0.0, estop_stroke = -1.0, estop_twist = 0.0;
  const Eigen::Quaterniond tool_q(tool_world.linear());
  if (grasp_.kind == GraspKind::VALVE_HEAD_ON || grasp_.kind == GraspKind::VALVE_SIDE)
  {
    const ValveSpec& spec = config_.valves[grasp_.index];
    const Valve& v = valves_[grasp_.index];
    valve_next = grasp_.device_angle_at_grasp + twistAbout(tool_q, spec.axis_world);
    valve_omega = (valve_next - v.angle()) / dt;
    const double tau = v.torqueAt(valve_next, valve_omega);
    if (grasp_.kind == GraspKind::VALVE_HEAD_ON)
      moment = tau * spec.axis_world;
    else
    {
      // A rigid grasp of the bar's end or the rim: the jaws carry a moment as well as a force,
      // so the valve's torque about its stem is shared between them as the arm's joints are
      // loaded least (ArmModel::leastEffortWrenchAbout); the stem's bearing takes the rest.
      const Eigen::Matrix3d to_base = mount.linear().transpose();
      const Vector6d w_side = arm.leastEffortWrenchAbout(
          frames, mount.inverse() * p_tool, mount.inverse() * spec.hub_world, to_base * spec.axis_world, tau);
      force = mount.linear() * w_side.head<3>();
      moment = mount.linear() * w_side.tail<3>();
    }
  }
  for (size_t i = 0; i < estops_.size(); ++i)
  {
    // Pressing needs no grasp: the tool pushes the head down.
    const EStopSpec& spec = config_.estops[i];
    const Eigen::Vector3d d = p_tool - spec.cap_world;
    const double along = d.dot(spec.axis_out_world);
    const double radial = (d - along * spec.axis_out_world).norm();
    if (radial < spec.params.head_dia_m / 2 && along < 0.0)
    {
      estop_stroke = -along;
      force += estops_[i].pushForceAt(estop_stroke) * spec.axis_out_world;
    }
  }
  if (grasp_.kind == GraspKind::ESTOP)
  {
    const EStopSpec& spec = config_.estops[grasp_.index];
    estop_twist = grasp_.device_angle_at_grasp + twistAbout(tool_q, spec.axis_out_world);
    moment += -estops_[grasp_.index].twistTorqueAt(estop_twist) * spec.axis_out_world;
  }
  const Eigen::Vector3d v_tool_next = (p_tool - tool_position_world_) / dt;
  const Eigen::Vector3d a_tool = (v_tool_next - tool_velocity_world_) / dt;
  if (grasp_.kind == GraspKind::ITEM && items_[grasp_.index].carried)
  {
    const GroceryItem& it = items_[grasp_.index];
    // The item's weight and inertia, held by the jaws (on its support the support carries it).
    force += it.params().mass_kg * (kGravityWorld - a_tool);
  }

  // Joint efforts the motion demands: gravity, the external wrench, joint friction.
  const Eigen::Matrix3d r_base = mount.linear().transpose();
  Vector6d w_base;
  w_base << r_base * force, r_base * moment;
  const Eigen::Vector3d p_base = mount.inverse() * p_tool;
  Eigen::VectorXd& demand = demand_;
  demand = arm.gravityTorques(frames, r_base * kGravityWorld, 0.0, Eigen::Vector3d::Zero());
  arm.externalWrenchTorques(frames, w_base, p_base, wrench_torques_);
  demand += wrench_torques_;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const auto& jp = arm.joints()[size_t(i)];
    demand[i] += jp.damping_nm_s * qd_cmd[i] + jp.friction_nm * std::tanh(qd_cmd[i] / 0.01);
  }

  int overloaded = -1;  // the joint furthest beyond its hard limit this step
  double overload_ratio = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const double limit_nm = arm.joints()[size_t(i)].effort_limit_nm;
    if (std::fabs(demand[i]) > limit_nm && (overloaded < 0 || std::fabs(demand[i]) / limit_nm > overload_ratio))
    {
      overloaded = int(i);
      overload_ratio = std::fabs(demand[i]) / limit_nm;
    }
  }
  if (overloaded >= 0)
  {
    // The actuator cannot deliver it: damage (one event per episode); the arm stops where it is.
    recordOverload(demand);
    if (executor_.isActive())
    {
      const auto& jp = arm.joints()[size_t(overloaded)];
      executor_.abort(jp.name + " overloaded: " + std::to_string(std::fabs(demand[overloaded])) +
                      " N·m demanded, hard limit " + std::to_string(jp.effort_limit_nm) + " N·m");
    }
    q_hold_ = q_;
    qd_.setZero();
    for (Eigen::Index i = 0; i < n; ++i)
    {
      const double lim = arm.joints()[size_t(i)].effort_limit_nm;
      effort_[i] = std::clamp(demand[i], -lim, lim);
    }
    tool_velocity_world_.setZero();
  }
  else
  {
    if (!damage_episodes_.empty() && damage_episodes_.back().ongoing())
      endDamageEpisode();
    q_ = q_next;
    qd_ = qd_cmd;
    effort_.head(n) = demand;
    tool_accel_world_ = a_tool;
    tool_velocity_world_ = v_tool_next;
    tool_position_world_ = p_tool;
    if (grasp_.kind == GraspKind::VALVE_HEAD_ON || grasp_.kind == GraspKind::VALVE_SIDE)
    {
      valves_[grasp_.index].moveTo(valve_next, valve_omega);
      grasp_.last_twist = valve_next - grasp_.device_angle_at_grasp;
    }
    for (size_t i = 0; i < estops_.size(); ++i)
    {
      const bool was = estops_[i].isLatched();
      estops_[i].press(estop_stroke);
      if (!was && estops_[i].isLatched())
        log("latch", estops_[i].params().name + " latched");
    }
    if (grasp_.kind == GraspKind::ESTOP)
    {
      const bool was = estops_[grasp_.index].isLatched();
      estops_[grasp_.index].twistTo(estop_twist);
      grasp_.last_twist = estop_twist - grasp_.device_angle_at_grasp;
      if (was && !estops_[grasp_.index].isLatched())
        log("release", estops_[grasp_.index].params().name + " released");
    }
    if (executor_.isActive())
      executor_.peak_effort_nm = executor_.peak_effort_nm.cwiseMax(demand.cwiseAbs());
  }
  // The arm passes the wrench on the tool to its mount (the arm's own weight is what the base
  // controller was tuned with, so only the external part deflects it).
  mount_wrench_world_ << force, moment + (p_tool - mount.translation()).cross(force);

  // Gripper: moves towards its command, stops on what it holds, squeezes with its torque.
  const double target = gripper_close_ ? 0.0 : kGripperOpenRad;
  double contact_rad = 0.0;
  if (gripper_close_ && grasp_.kind == GraspKind::ITEM)
    contact_rad = -1.5708 * std::clamp(items_[grasp_.index].params().width_m / kMaxJawGapM, 0.0, 1.0);
  else if (gripper_close_ && grasp_.kind != GraspKind::NONE)
    contact_rad = -1.5708 * std::clamp(0.0126 / kMaxJawGapM, 0.0, 1.0);
  const double stop = gripper_close_ && grasp_.kind != GraspKind::NONE ? contact_rad : target;
  const double step_rad = kGripperSpeedRadS * dt;
  gripper_rad_ =
      gripper_rad_ < stop ? std::min(stop, gripper_rad_ + step_rad) : std::max(stop, gripper_rad_ - step_rad);
  const bool squeezing = gripper_close_ && grasp_.kind != GraspKind::NONE && std::fabs(gripper_rad_ - stop) < 1e-9;
  gripper_effort_nm_ = squeezing ? gripper_max_effort_nm_ : 0.2;
  effort_[n] = squeezing ? gripper_effort_nm_ : 0.2 * (gripper_close_ ? 1.0 : -1.0);
  if (grasp_.kind == GraspKind::ITEM)
  {
    GroceryItem& it = items_[grasp_.index];
    if (squeezing && !it.damaged && it.isDamagedBy(gripForceN()))
    {
      it.damaged = true;
      log("item_damaged", it.params().name + " crushed: grip " + std::to_string(gripForceN()) + " N > " +
                              std::to_string(it.params().grip_force_limit_n) + " N");
    }
    if (!it.carried && it.leftSupportAt(tool_position_world_))
      it.carried = true;
    if (squeezing && it.carried &&
        it.requiredHoldForceN(tool_accel_world_, kGravityWorld) > it.holdableForceN(gripForceN()))
    {
      it.held = false;
      it.dropped = true;
      log("slip", it.params().name + " slipped out of the grip");
      grasp_ = Grasp();
    }
    else if (it.held)
      it.setPose(toolPoseWorld());
  }

  time_s_ += dt;
  ++steps_;
  // Arrival is judged on the true joint positions, not the noisy reading.
  const bool was_running = executor_.isActive();
  executor_.observe(time_s_, q_);
  if (was_running && executor_.state() == TrajectoryExecutor::State::ABORTED)
    q_hold_ = q_;  // it did not arrive in time: the arm stops where it is, as after an overload
  updateReading();
}

void Simulator::stepFor(double seconds)
{
  const uint64_t n = uint64_t(std::llround(seconds / config_.dt_s));
  for (uint64_t i = 0; i < n; ++i)
    step();
}

void Simulator::updateReading()
{
  const bool missing = faultActive(Fault::Type::MISSING_JOINT_STATE);
  reading_.published = !missing;
  if (missing || faultActive(Fault::Type::STALE_JOINT_STATE))
    return;  // frozen: values and stamp stay as they were
  const Eigen::Index n = Eigen::Index(config_.arm.dof());
  reading_.stamp_s = time_s_;
  reading_.position_rad.resize(n + 1);
  reading_.velocity_rad_s.resize(n + 1);
  reading_.effort_nm.resize(n + 1);
  for (Eigen::Index i = 0; i <= n; ++i)
  {
    const double q = i < n ? q_[i] : gripper_rad_;
    const double qd = i < n ? qd_[i] : 0.0;
    reading_.position_rad[i] = q + config_.sensors.position_noise_rad * unit_normal_(rng_);
    reading_.velocity_rad_s[i] = qd;
    reading_.effort_nm[i] = effort_[i] + config_.sensors.effort_noise_nm * unit_normal_(rng_);
  }
  for (const auto& f : faults_)
  {
    if (!(time_s_ >= f.start_s && time_s_ < f.start_s + f.duration_s))
      continue;
    for (Eigen::Index i = 0; i <= n; ++i)
    {
      if (f.joint != -1 && f.joint != int(i))
        continue;
      if (f.type == Fault::Type::EFFORT_SPIKE)
        reading_.effort_nm[i] += f.magnitude;
      if (f.type == Fault::Type::NAN_READING)
      {
        reading_.effort_nm[i] = std::numeric_limits<double>::quiet_NaN();
        reading_.position_rad[i] = std::numeric_limits<double>::quiet_NaN();
      }
    }
  }
}

}  // namespace adaptive_bt::sim
