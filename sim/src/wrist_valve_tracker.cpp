#include "adaptive_bt/sim/wrist_valve_tracker.h"

#include <cmath>
#include <stdexcept>

#include "adaptive_bt/sim/compliant_base.h"

namespace adaptive_bt::sim
{
WristValveTracker::WristValveTracker(ArmModel arm, const Eigen::Vector3d& valve_axis_base)
    : arm_(std::move(arm)), axis_base_(valve_axis_base)
{
  if (!axis_base_.allFinite() || !(axis_base_.norm() > 0.0))
    throw std::invalid_argument("WristValveTracker: the valve axis must be a finite, non-zero vector");
  axis_base_.normalize();
}

void WristValveTracker::update(double stamp_s, const Eigen::VectorXd& q_rad, bool holding)
{
  if (stamp_s == stamp_s_)
    return;
  const Eigen::Index dof = Eigen::Index(arm_.dof());
  if (q_rad.size() < dof)
    throw std::invalid_argument("WristValveTracker: a reading has " + std::to_string(q_rad.size()) +
                                " joint positions; expected at least " + std::to_string(dof));
  stamp_s_ = stamp_s;
  const Eigen::Quaterniond tool(arm_.toolPose(q_rad.head(dof)).linear());
  if (holding && holding_)
  {
    // The handle turns with the grasped tool: its rotation about the valve's axis since the
    // last reading, wrapped to (-pi, pi] (a reading period never turns a wrist by half a turn).
    const Eigen::Quaterniond delta = tool * last_tool_.conjugate();
    const double angle = 2.0 * std::atan2(delta.vec().dot(axis_base_), delta.w());
    rotation_rad_ += std::atan2(std::sin(angle), std::cos(angle));
  }
  holding_ = holding;
  last_tool_ = tool;
}

Eigen::Vector3d valveAxisInArmBase(const SceneConfig& scene, const std::string& valve)
{
  std::string known;
  for (const auto& v : scene.valves)
  {
    if (v.params.name == valve)
    {
      const Eigen::Isometry3d mount = CompliantBase(scene.base, scene.base_pose).nominalMount();
      return (mount.linear().transpose() * v.axis_world).normalized();
    }
    known += (known.empty() ? "" : ", ") + v.params.name;
  }
  throw std::invalid_argument("the scene has no valve named '" + valve + "'" +
                              (known.empty() ? std::string(" (it has none)") : "; its valves: " + known));
}

}  // namespace adaptive_bt::sim
