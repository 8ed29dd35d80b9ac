#include "adaptive_bt/planning/request_validation.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace adaptive_bt::planning
{
namespace
{
std::string checkVector(const char* what, const std::vector<double>& q, size_t dof)
{
  if (q.size() != dof)
    return std::string(what) + " has " + std::to_string(q.size()) + " joint positions; the arm has " +
           std::to_string(dof) + " joints";
  for (size_t i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i]))
      return std::string(what) + "[" + std::to_string(i) + "] is not a number";
  return "";
}

bool finitePose(const Eigen::Isometry3d& pose)
{
  return pose.matrix().allFinite() &&
         (pose.linear().transpose() * pose.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6;
}
}  // namespace

std::string validateRequest(const MotionPlanRequest& r, size_t dof)
{
  if (!r.start_q.empty())
    if (auto why = checkVector("start_q", r.start_q, dof); !why.empty())
      return why;
  if (!(r.speed_factor > 0.0 && r.speed_factor <= 1.0))
    return "speed_factor must be in (0, 1], not " + std::to_string(r.speed_factor);
  switch (r.kind)
  {
    case MotionPlanRequest::Kind::TO_JOINTS:
      return checkVector("goal_q", r.goal_q, dof);
    case MotionPlanRequest::Kind::TO_TOOL_POSE:
      return finitePose(r.goal_tool_pose) ? "" : "goal_tool_pose is not a rigid transform of finite numbers";
    case MotionPlanRequest::Kind::CARTESIAN:
      if (r.waypoints.empty())
        return "a CARTESIAN request needs at least one waypoint";
      for (size_t k = 0; k < r.waypoints.size(); ++k)
        if (!finitePose(r.waypoints[k]))
          return "waypoint " + std::to_string(k) + " is not a rigid transform of finite numbers";
      if (!(r.linear_speed_m_s > 0.0) || !(r.angular_speed_rad_s > 0.0))
        return "linear_speed_m_s and angular_speed_rad_s must be positive";
      return "";
  }
  return "unknown request kind";
}

}  // namespace adaptive_bt::planning
