#include "adaptive_bt/sim/trajectory_executor.h"

#include <algorithm>
#include <cmath>

namespace adaptive_bt::sim
{
const char* toStr(TrajectoryExecutor::State s)
{
  switch (s)
  {
    case TrajectoryExecutor::State::IDLE:
      return "idle";
    case TrajectoryExecutor::State::RUNNING:
      return "running";
    case TrajectoryExecutor::State::SUCCEEDED:
      return "succeeded";
    case TrajectoryExecutor::State::ABORTED:
      return "aborted";
    case TrajectoryExecutor::State::CANCELED:
      return "canceled";
  }
  return "?";
}

std::string TrajectoryExecutor::start(const std::vector<TrajectoryPoint>& points, const Eigen::VectorXd& q_now,
                                      double now_s)
{
  const auto& joints = model_->joints();
  const size_t n = joints.size();
  if (points.empty())
    return "the trajectory has no points";
  double t_prev = 0.0;
  Eigen::VectorXd q_prev = q_now;
  for (size_t k = 0; k < points.size(); ++k)
  {
    const auto& p = points[k];
    const std::string where = "point " + std::to_string(k) + ": ";
    if (size_t(p.q.size()) != n)
      return where + "has " + std::to_string(p.q.size()) + " joint positions, the arm has " + std::to_string(n) +
             " joints";
    if (!std::isfinite(p.time_from_start_s))
      return where + "time_from_start is not a number";
    for (size_t i = 0; i < n; ++i)
    {
      const double qi = p.q[Eigen::Index(i)];
      if (!std::isfinite(qi))
        return where + joints[i].name + " is not a number";
      if (qi < joints[i].lower_rad - 1e-9 || qi > joints[i].upper_rad + 1e-9)
        return where + joints[i].name + " = " + std::to_string(qi) + " rad is outside its limits [" +
               std::to_string(joints[i].lower_rad) + ", " + std::to_string(joints[i].upper_rad) + "]";
    }
    const double dt = p.time_from_start_s - t_prev;
    if (k > 0 && !(dt > 0.0))
      return where + "time_from_start does not increase";
    if (dt > 0.0)
      for (size_t i = 0; i < n; ++i)
      {
        const double v = std::fabs(p.q[Eigen::Index(i)] - q_prev[Eigen::Index(i)]) / dt;
        if (v > joints[i].velocity_limit_rad_s * (1.0 + 1e-6))
          return where + joints[i].name + " would move at " + std::to_string(v) + " rad/s, above its limit of " +
                 std::to_string(joints[i].velocity_limit_rad_s) + " rad/s";
      }
    else if (k == 0 && (p.q - q_now).cwiseAbs().maxCoeff() > 1e-6)
      return where + "reaches a new position at time 0";
    t_prev = p.time_from_start_s;
    q_prev = p.q;
  }
  points_.clear();
  points_.push_back({ q_now, 0.0 });
  for (const auto& p : points)
    if (p.time_from_start_s > 0.0)
      points_.push_back(p);
  start_s_ = now_s;
  state_ = State::RUNNING;
  abort_reason_.clear();
  hold_ = points_.back().q;
  peak_effort_nm = Eigen::VectorXd::Zero(Eigen::Index(n));
  return "";
}

void TrajectoryExecutor::cancel()
{
  if (state_ == State::RUNNING)
    state_ = State::CANCELED;
}

void TrajectoryExecutor::abort(const std::string& reason)
{
  if (state_ == State::RUNNING)
  {
    state_ = State::ABORTED;
    abort_reason_ = reason;
  }
}

double TrajectoryExecutor::progress(double now_s) const
{
  if (points_.empty())
    return 0.0;
  if (state_ == State::SUCCEEDED)
    return 1.0;
  const double total = points_.back().time_from_start_s;
  return total > 0.0 ? std::clamp((now_s - start_s_) / total, 0.0, 1.0) : 1.0;
}

void TrajectoryExecutor::setpoint(double now_s, Eigen::VectorXd& q_des, Eigen::VectorXd& qd_des)
{
  const Eigen::Index n = Eigen::Index(model_->dof());
  qd_des = Eigen::VectorXd::Zero(n);
  if (state_ != State::RUNNING)
    return;  // the caller holds its position
  const double t = now_s - start_s_;
  if (t >= points_.back().time_from_start_s)
  {
    q_des = points_.back().q;
    state_ = State::SUCCEEDED;
    return;
  }
  for (size_t k = 1; k < points_.size(); ++k)
    if (t < points_[k].time_from_start_s)
    {
      const auto& a = points_[k - 1];
      const auto& b = points_[k];
      const double seg = b.time_from_start_s - a.time_from_start_s;
      const double f = (t - a.time_from_start_s) / seg;
      q_des = a.q + f * (b.q - a.q);
      qd_des = (b.q - a.q) / seg;
      return;
    }
}

}  // namespace adaptive_bt::sim
