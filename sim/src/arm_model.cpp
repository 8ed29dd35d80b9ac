#include "adaptive_bt/sim/arm_model.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace adaptive_bt::sim
{
ArmModel ArmModel::z1()
{
  // unitree_ros z1_description: joint origins and axes (z1.urdf / robot.xacro), limits from
  // const.xacro, damping/friction from the URDF; SIM_PARAMS.md §1.2–1.4.
  std::vector<JointParams> j(6);
  j[0] = { "joint1", { 0, 0, 0.0585 }, { 0, 0, 1 }, -2.617994, 2.617994, 30, 3.1415, 1.0, 1.0 };
  j[1] = { "joint2", { 0, 0, 0.045 }, { 0, 1, 0 }, 0.0, 2.967060, 60, 3.1415, 2.0, 2.0 };
  j[2] = { "joint3", { -0.35, 0, 0 }, { 0, 1, 0 }, -2.879793, 0.0, 30, 3.1415, 1.0, 1.0 };
  j[3] = { "joint4", { 0.218, 0, 0.057 }, { 0, 1, 0 }, -1.518436, 1.518436, 30, 3.1415, 1.0, 1.0 };
  j[4] = { "joint5", { 0.07, 0, 0 }, { 0, 0, 1 }, -1.343904, 1.343904, 30, 3.1415, 1.0, 1.0 };
  j[5] = { "joint6", { 0.0492, 0, 0 }, { 1, 0, 0 }, -2.792527, 2.792527, 30, 3.1415, 1.0, 1.0 };
  std::vector<LinkInertial> l = {
    { "link01", 0.67332551, { 2.47e-6, -0.00025198, 0.02317169 }, 0 },
    { "link02", 1.19132258, { -0.11012601, 0.00240029, 0.00158266 }, 1 },
    { "link03", 0.83940874, { 0.10609208, -0.00541815, 0.03476383 }, 2 },
    { "link04", 0.56404563, { 0.04366681, 0.00364738, -0.00170192 }, 3 },
    { "link05", 0.38938492, { 0.03121533, 0, 0.00646316 }, 4 },
    { "link06", 0.28875807, { 0.0241569, -0.00017355, -0.00143876 }, 5 },
    // The gripper rides on link06: stator at +0.051 x, mover at +0.100 x (jaw closed).
    { "gripperStator", 0.52603655, Eigen::Vector3d(0.051, 0, 0) + Eigen::Vector3d(0.04764427, -0.00035819, -0.00249162),
      5 },
    { "gripperMover", 0.27621302, Eigen::Vector3d(0.100, 0, 0) + Eigen::Vector3d(0.01320633, 0.00476708, 0.00380534),
      5 },
  };
  // Grasp centre between the jaws: 0.155 m along link06 x (SIM_PARAMS §1.6, an estimate).
  return ArmModel(std::move(j), std::move(l), { 0.155, 0, 0 });
}

ArmModel::ArmModel(std::vector<JointParams> joints, std::vector<LinkInertial> links, Eigen::Vector3d tool_offset_m)
    : joints_(std::move(joints)), links_(std::move(links)), tool_offset_m_(std::move(tool_offset_m))
{
  if (joints_.empty())
    throw std::invalid_argument("ArmModel: no joints");
  for (auto& jp : joints_)
  {
    if (jp.axis.norm() < 1e-9)
      throw std::invalid_argument("ArmModel: joint " + jp.name + " has a zero axis");
    jp.axis.normalize();
    if (!(jp.lower_rad <= jp.upper_rad))
      throw std::invalid_argument("ArmModel: joint " + jp.name + " has lower > upper");
  }
  for (const auto& lk : links_)
    if (lk.frame < -1 || lk.frame >= int(joints_.size()))
      throw std::invalid_argument("ArmModel: link " + lk.name + " names no joint frame");
}

double ArmModel::totalMassKg() const
{
  double m = 0.0;
  for (const auto& l : links_)
    m += l.mass_kg;
  return m;
}

std::vector<Eigen::Isometry3d> ArmModel::frames(const Eigen::VectorXd& q) const
{
  std::vector<Eigen::Isometry3d> out;
  frames(q, out);
  return out;
}

void ArmModel::frames(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const
{
  if (size_t(q.size()) != joints_.size())
    throw std::invalid_argument("ArmModel::frames: q has " + std::to_string(q.size()) + " entries, the arm " +
                                std::to_string(joints_.size()) + " joints");
  out.resize(joints_.size() + 1);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < joints_.size(); ++i)
  {
    t.translate(joints_[i].origin_m);
    t.rotate(Eigen::AngleAxisd(q[Eigen::Index(i)], joints_[i].axis));
    out[i] = t;
  }
  t.translate(tool_offset_m_);
  out.back() = t;
}

void ArmModel::externalWrenchTorques(const std::vector<Eigen::Isometry3d>& f, const Vector6d& w,
                                     const Eigen::Vector3d& point, Eigen::VectorXd& out) const
{
  out.resize(Eigen::Index(joints_.size()));
  const Eigen::Vector3d force = w.head<3>();
  const Eigen::Vector3d moment = w.tail<3>();
  for (size_t i = 0; i < joints_.size(); ++i)
  {
    const Eigen::Vector3d z = f[i].linear() * joints_[i].axis;
    out[Eigen::Index(i)] = -z.dot(moment + (point - f[i].translation()).cross(force));
  }
}

Vector6d ArmModel::leastEffortWrenchAbout(const std::vector<Eigen::Isometry3d>& f, const Eigen::Vector3d& point,
                                          const Eigen::Vector3d& axis_point, const Eigen::Vector3d& axis,
                                          double torque_nm) const
{
  // JJᵀ from the joint columns J_i = [z_i × (p − o_i); z_i] of the revolute joints.
  Eigen::Matrix<double, 6, 6> jjt = Eigen::Matrix<double, 6, 6>::Zero();
  for (size_t i = 0; i < joints_.size(); ++i)
  {
    const Eigen::Vector3d z = f[i].linear() * joints_[i].axis;
    Vector6d column;
    column << z.cross(point - f[i].translation()), z;
    jjt.noalias() += column * column.transpose();
  }
  // A joint barely contributing must not make the share blow up: 1e-6 is far below the
  // smallest eigenvalue of the Z1's JJᵀ away from its singularities (about 1e-3).
  jjt.diagonal().array() += 1e-6;
  Eigen::Vector3d r = point - axis_point;
  r -= r.dot(axis) * axis;
  Vector6d c;
  c << axis.cross(r), axis;
  const Vector6d k = jjt.ldlt().solve(c);
  return torque_nm * k / c.dot(k);
}

Eigen::Isometry3d ArmModel::toolPose(const Eigen::VectorXd& q) const
{
  return frames(q).back();
}

Jacobian ArmModel::jacobian(const Eigen::VectorXd& q) const
{
  return jacobianAt(q, toolPose(q).translation());
}

Jacobian ArmModel::jacobianAt(const Eigen::VectorXd& q, const Eigen::Vector3d& point) const
{
  return jacobianAt(frames(q), point);
}

Jacobian ArmModel::jacobianAt(const std::vector<Eigen::Isometry3d>& f, const Eigen::Vector3d& point) const
{
  Jacobian jac(6, Eigen::Index(joints_.size()));
  for (size_t i = 0; i < joints_.size(); ++i)
  {
    const Eigen::Vector3d z = f[i].linear() * joints_[i].axis;
    const Eigen::Vector3d o = f[i].translation();
    jac.block<3, 1>(0, Eigen::Index(i)) = z.cross(point - o);
    jac.block<3, 1>(3, Eigen::Index(i)) = z;
  }
  return jac;
}

Eigen::VectorXd ArmModel::gravityTorques(const Eigen::VectorXd& q, const Eigen::Vector3d& gravity, double payload_kg,
                                         const Eigen::Vector3d& payload_com_tool_m) const
{
  return gravityTorques(frames(q), gravity, payload_kg, payload_com_tool_m);
}

Eigen::VectorXd ArmModel::gravityTorques(const std::vector<Eigen::Isometry3d>& f, const Eigen::Vector3d& gravity,
                                         double payload_kg, const Eigen::Vector3d& payload_com_tool_m) const
{
  const size_t n = joints_.size();
  // Generalized gravity force G = Σ_k J_v(c_k)ᵀ m_k g; the motors hold the arm with −G.
  Eigen::VectorXd g_force = Eigen::VectorXd::Zero(Eigen::Index(n));
  auto add_mass = [&](double mass, const Eigen::Vector3d& com_world, int frame)
  {
    const Eigen::Vector3d weight = mass * gravity;
    for (int i = 0; i <= frame; ++i)
    {
      const Eigen::Vector3d z = f[size_t(i)].linear() * joints_[size_t(i)].axis;
      g_force[i] += z.cross(com_world - f[size_t(i)].translation()).dot(weight);
    }
  };
  for (const auto& l : links_)
    if (l.frame >= 0)
      add_mass(l.mass_kg, f[size_t(l.frame)] * l.com_m, l.frame);
  if (payload_kg > 0.0)
    add_mass(payload_kg, f.back() * payload_com_tool_m, int(n) - 1);
  return -g_force;
}

Eigen::VectorXd ArmModel::externalWrenchTorques(const Eigen::VectorXd& q, const Vector6d& wrench,
                                                const Eigen::Vector3d& point) const
{
  return -(jacobianAt(q, point).transpose() * wrench);
}

bool ArmModel::withinLimits(const Eigen::VectorXd& q) const
{
  if (size_t(q.size()) != joints_.size())
    return false;
  for (size_t i = 0; i < joints_.size(); ++i)
    if (!(q[Eigen::Index(i)] >= joints_[i].lower_rad - 1e-12 && q[Eigen::Index(i)] <= joints_[i].upper_rad + 1e-12))
      return false;
  return true;
}

ArmModel::IkResult ArmModel::inverseKinematics(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                               const IkOptions& o) const
{
  IkResult r;
  r.q = seed;
  const Eigen::Index n = Eigen::Index(joints_.size());
  for (Eigen::Index i = 0; i < n; ++i)
    r.q[i] = std::clamp(r.q[i], joints_[size_t(i)].lower_rad, joints_[size_t(i)].upper_rad);
  for (r.iterations = 0; r.iterations < o.max_iterations; ++r.iterations)
  {
    const Eigen::Isometry3d now = toolPose(r.q);
    const Eigen::Vector3d dp = target.translation() - now.translation();
    const Eigen::AngleAxisd rot(target.linear() * now.linear().transpose());
    const Eigen::Vector3d dw = rot.angle() * rot.axis();
    r.position_error_m = dp.norm();
    r.orientation_error_rad = std::fabs(rot.angle());
    if (r.position_error_m < o.position_tolerance_m && r.orientation_error_rad < o.orientation_tolerance_rad)
    {
      r.converged = true;
      return r;
    }
    Vector6d e;
    e << dp, o.orientation_weight * dw;
    Jacobian jac = jacobian(r.q);
    jac.bottomRows<3>() *= o.orientation_weight;
    const Eigen::MatrixXd jjt = jac * jac.transpose() + o.damping * o.damping * Eigen::MatrixXd::Identity(6, 6);
    Eigen::VectorXd dq = jac.transpose() * jjt.ldlt().solve(e);
    // Limit the step so the linearisation holds.
    const double max_step = 0.2;
    if (dq.cwiseAbs().maxCoeff() > max_step)
      dq *= max_step / dq.cwiseAbs().maxCoeff();
    r.q += dq;
    for (Eigen::Index i = 0; i < n; ++i)
      r.q[i] = std::clamp(r.q[i], joints_[size_t(i)].lower_rad, joints_[size_t(i)].upper_rad);
  }
  return r;
}

}  // namespace adaptive_bt::sim
