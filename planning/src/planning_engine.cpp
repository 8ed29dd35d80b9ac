#include "adaptive_bt/planning/planning_engine.h"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "adaptive_bt/planning/path_timing.h"
#include "adaptive_bt/planning/request_validation.h"

namespace adaptive_bt::planning
{
namespace
{
Eigen::VectorXd limits(const sim::ArmModel& arm, bool upper)
{
  Eigen::VectorXd v(Eigen::Index(arm.dof()));
  for (size_t i = 0; i < arm.dof(); ++i)
    v[Eigen::Index(i)] = upper ? arm.joints()[i].upper_rad : arm.joints()[i].lower_rad;
  return v;
}

Eigen::VectorXd toEigen(const std::vector<double>& v)
{
  return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
}

std::vector<double> toStd(const Eigen::VectorXd& q)
{
  return std::vector<double>(q.data(), q.data() + q.size());
}

std::shared_ptr<CollisionChecker> required(std::shared_ptr<CollisionChecker> checker)
{
  if (!checker)
    throw std::invalid_argument("PlanningEngine: no collision checker");
  return checker;
}

/// The outcome of a path that did not come out: canceled, or failed with `message`. False when
/// the path was solved (and nothing is set).
bool setUnsolved(PlanningOutcome& out, bool canceled, bool solved, const std::string& message)
{
  if (solved && !canceled)
    return false;
  out.status = canceled ? PlanningOutcome::Status::CANCELED : PlanningOutcome::Status::FAILED;
  out.plan.message = message;
  return true;
}

/// A solved path from `start` through `waypoints`, timed, as the outcome.
void setTimedPath(PlanningOutcome& out, const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& waypoints,
                  const Eigen::VectorXd& velocity_limit_rad_s, double speed_factor,
                  const std::vector<double>& min_segment_s, std::string message)
{
  const auto times = timeJointPath(start, waypoints, velocity_limit_rad_s, speed_factor, min_segment_s);
  for (const auto& q : waypoints)
    out.plan.positions.push_back(toStd(q));
  out.plan.times_from_start_s = times;
  out.plan.path_length_rad = jointPathLengthRad(start, waypoints);
  out.plan.duration_s = times.empty() ? 0.0 : times.back();
  out.plan.message = std::move(message);
  out.status = PlanningOutcome::Status::SUCCEEDED;
}

}  // namespace

PlanningEngine::PlanningEngine(std::shared_ptr<CollisionChecker> checker, PlanningOptions options)
    : checker_(required(std::move(checker))),
      options_(options),
      joint_planner_(limits(checker_->arm(), false), limits(checker_->arm(), true),
                     [this](const Eigen::VectorXd& q) { return !checker_->collide(q, allowed_contact_); })
{
  if (!(options_.max_tool_step_m > 0.0))
    throw std::invalid_argument("PlanningEngine: max_tool_step_m must be positive");
  if (!(options_.joint.max_step_rad > 0.0))
    options_.joint.max_step_rad = options_.max_tool_step_m / checker_->maxPointSpeedPerJointRad();
  options_.cartesian.max_step_rad = options_.joint.max_step_rad;
  velocity_limit_rad_s_.resize(Eigen::Index(checker_->arm().dof()));
  for (size_t i = 0; i < checker_->arm().dof(); ++i)
    velocity_limit_rad_s_[Eigen::Index(i)] = checker_->arm().joints()[i].velocity_limit_rad_s;
}

std::string PlanningEngine::validate(const MotionPlanRequest& r) const
{
  return validateRequest(r, checker_->arm().dof());
}

PlanningOutcome PlanningEngine::plan(const MotionPlanRequest& request, const Eigen::VectorXd& current_q, uint64_t seed,
                                     const std::atomic<bool>* cancel) const
{
  PlanningOutcome out;
  if (auto why = validate(request); !why.empty())
  {
    out.plan.message = "malformed request: " + why;
    return out;
  }
  const Eigen::VectorXd start = request.start_q.empty() ? current_q : toEigen(request.start_q);
  const uint64_t checks_before = checker_->checks();
  allowed_contact_ = request.allowed_contact;
  switch (request.kind)
  {
    case MotionPlanRequest::Kind::TO_JOINTS:
      out = planJoints(request, start, toEigen(request.goal_q), seed, cancel);
      break;
    case MotionPlanRequest::Kind::TO_TOOL_POSE:
    {
      const sim::ArmModel& arm = checker_->arm();
      // IK from the start first, then from seeds drawn from the query's seed: the first
      // collision-free solution is the goal.
      std::mt19937_64 rng(seed);
      const Eigen::VectorXd lower = limits(arm, false), upper = limits(arm, true);
      // The closest solve by the IK's own error norm, to say which part of the pose failed.
      double best_error_m = INFINITY, best_position_error_m = INFINITY, best_orientation_error_rad = INFINITY;
      std::string last_contact;
      Eigen::VectorXd goal;
      int solves = 0;
      for (int attempt = 0; attempt <= options_.ik_restarts && goal.size() == 0; ++attempt)
      {
        Eigen::VectorXd seed_q = start;
        if (attempt > 0)
          for (Eigen::Index i = 0; i < seed_q.size(); ++i)
            seed_q[i] = std::uniform_real_distribution<double>(lower[i], upper[i])(rng);
        const auto ik = arm.inverseKinematics(request.goal_tool_pose, seed_q, options_.cartesian.ik);
        ++solves;
        const double error_m =
            ik.position_error_m + options_.cartesian.ik.orientation_weight * ik.orientation_error_rad;
        if (error_m < best_error_m)
        {
          best_error_m = error_m;
          best_position_error_m = ik.position_error_m;
          best_orientation_error_rad = ik.orientation_error_rad;
        }
        if (!ik.converged)
          continue;
        last_contact = checker_->describeContact(ik.q, request.allowed_contact);
        if (last_contact.empty())
          goal = ik.q;
      }
      if (goal.size() == 0)
      {
        std::ostringstream why;
        why.precision(3);
        const Eigen::Vector3d p = request.goal_tool_pose.translation();
        why << "the goal tool pose at (" << p.x() << ", " << p.y() << ", " << p.z() << ") m ";
        const double orientation_error_deg = best_orientation_error_rad * 180.0 / M_PI;
        if (!last_contact.empty())
          why << "is reachable only in collision: " << last_contact;
        else if (best_position_error_m <= options_.cartesian.ik.position_tolerance_m)
          why << "cannot be taken: its position is within reach but IK from " << solves << " seeds came no closer than "
              << orientation_error_deg << " deg to its orientation (the joint limits do not allow it there)";
        else
          why << "is unreachable: IK from " << solves << " seeds came no closer than " << best_position_error_m * 1000
              << " mm and " << orientation_error_deg << " deg (beyond the arm's reach or its joint limits)";
        out.plan.message = why.str();
        out.work.ik_solves = solves;
        break;
      }
      out = planJoints(request, start, goal, seed, cancel);
      out.work.ik_solves += solves;
      break;
    }
    case MotionPlanRequest::Kind::CARTESIAN:
      out = planCartesian(request, start, cancel);
      break;
  }
  allowed_contact_.clear();
  out.work.collision_checks = checker_->checks() - checks_before;
  return out;
}

PlanningOutcome PlanningEngine::planJoints(const MotionPlanRequest& request, const Eigen::VectorXd& start,
                                           const Eigen::VectorXd& goal, uint64_t seed,
                                           const std::atomic<bool>* cancel) const
{
  PlanningOutcome out;
  const JointPath path = joint_planner_.plan(start, goal, seed, options_.joint, cancel);
  out.work.iterations = path.iterations;
  out.plan.iterations = path.iterations;
  if (setUnsolved(out, path.canceled, path.solved, path.message))
  {
    // Name what touches, for a start or goal in collision.
    if (path.message == "the start is in collision")
      out.plan.message += ": " + checker_->describeContact(start, request.allowed_contact);
    else if (path.message == "the goal is in collision")
      out.plan.message += ": " + checker_->describeContact(goal, request.allowed_contact);
    return out;
  }
  const std::vector<Eigen::VectorXd> after_start(path.waypoints.begin() + 1, path.waypoints.end());
  setTimedPath(out, start, after_start, velocity_limit_rad_s_, request.speed_factor, {},
               "RRTConnect: " + std::to_string(path.iterations) + " iterations, " + std::to_string(after_start.size()) +
                   " segments after shortcutting");
  return out;
}

PlanningOutcome PlanningEngine::planCartesian(const MotionPlanRequest& request, const Eigen::VectorXd& start,
                                              const std::atomic<bool>* cancel) const
{
  PlanningOutcome out;
  const CartesianPlanner cartesian(*checker_);
  const CartesianPath path =
      cartesian.plan(start, request.waypoints, request.allowed_contact, options_.cartesian, cancel);
  out.work.ik_solves = path.ik_solves;
  if (setUnsolved(out, path.canceled, path.solved, path.message))
    return out;
  // The tool speeds bound each sample's duration; the joint limits may stretch it further.
  std::vector<double> min_segment_s;
  const double linear = request.linear_speed_m_s * request.speed_factor;
  const double angular = request.angular_speed_rad_s * request.speed_factor;
  for (size_t k = 0; k < path.q.size(); ++k)
    min_segment_s.push_back(std::max(path.segment_length_m[k] / linear, path.segment_angle_rad[k] / angular));
  setTimedPath(out, start, path.q, velocity_limit_rad_s_, request.speed_factor, min_segment_s,
               "Cartesian: " + std::to_string(path.q.size()) + " samples through " +
                   std::to_string(request.waypoints.size()) + " waypoints");
  return out;
}

}  // namespace adaptive_bt::planning
