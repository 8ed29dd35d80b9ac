#include "adaptive_bt/planning/cartesian_planner.h"

#include <cmath>
#include <sstream>

namespace adaptive_bt::planning
{
namespace
{
std::string describePose(size_t index, const Eigen::Isometry3d& pose, double fraction)
{
  std::ostringstream s;
  s.precision(3);
  s << "waypoint " << index << " (tool at " << pose.translation().x() << ", " << pose.translation().y() << ", "
    << pose.translation().z() << " m), " << int(std::round(fraction * 100)) << " % of the way there";
  return s.str();
}

}  // namespace

CartesianPath CartesianPlanner::plan(const Eigen::VectorXd& start_q, const std::vector<Eigen::Isometry3d>& waypoints,
                                     const std::string& allowed_contact, const CartesianOptions& o,
                                     const std::atomic<bool>* cancel) const
{
  CartesianPath out;
  const sim::ArmModel& arm = checker_.arm();
  if (checker_.collide(start_q, allowed_contact))
  {
    out.message = "the start is in collision: " + checker_.describeContact(start_q, allowed_contact);
    return out;
  }
  Eigen::VectorXd q = start_q;
  Eigen::Isometry3d from = arm.toolPose(start_q);
  for (size_t k = 0; k < waypoints.size(); ++k)
  {
    const Eigen::Isometry3d& to = waypoints[k];
    const Eigen::Quaterniond r0(from.linear()), r1(to.linear());
    const double length_m = (to.translation() - from.translation()).norm();
    const double angle_rad = r0.angularDistance(r1);
    const int samples = std::max(
        { 1, int(std::ceil(length_m / o.position_step_m)), int(std::ceil(angle_rad / o.orientation_step_rad)) });
    for (int s = 1; s <= samples; ++s)
    {
      if (cancel && cancel->load(std::memory_order_relaxed))
      {
        out.canceled = true;
        out.message = "canceled at " + describePose(k, to, double(s - 1) / samples);
        return out;
      }
      const double t = double(s) / samples;
      Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
      target.translate(from.translation() + t * (to.translation() - from.translation()));
      target.rotate(r0.slerp(t, r1));
      const auto ik = arm.inverseKinematics(target, q, o.ik);
      ++out.ik_solves;
      if (!ik.converged)
      {
        std::ostringstream why;
        why.precision(3);
        why << "the arm cannot reach " << describePose(k, to, t) << ": IK left " << ik.position_error_m * 1000
            << " mm and " << ik.orientation_error_rad * 180 / M_PI
            << " deg (beyond the arm's reach, a joint limit or a singularity)";
        out.message = why.str();
        return out;
      }
      Eigen::Index worst = 0;
      const double jump = (ik.q - q).cwiseAbs().maxCoeff(&worst);
      if (jump > o.max_joint_jump_rad)
      {
        std::ostringstream why;
        why.precision(3);
        why << "the arm cannot follow the path at " << describePose(k, to, t) << ": "
            << arm.joints()[size_t(worst)].name << " jumps " << jump << " rad between two samples "
            << o.position_step_m * 1000 << " mm apart (more than " << o.max_joint_jump_rad
            << " rad: a singularity or a change of arm configuration)";
        out.message = why.str();
        return out;
      }
      if (!checker_.segmentFree(q, ik.q, o.max_step_rad, allowed_contact))
      {
        const std::string contact = checker_.describeContact(ik.q, allowed_contact);
        out.message = contact.empty() ? "in collision between two samples before " + describePose(k, to, t)
                                      : "in collision at " + describePose(k, to, t) + ": " + contact;
        return out;
      }
      out.q.push_back(ik.q);
      out.segment_length_m.push_back(length_m / samples);
      out.segment_angle_rad.push_back(angle_rad / samples);
      q = ik.q;
    }
    from = to;
  }
  out.solved = true;
  return out;
}

}  // namespace adaptive_bt::planning
