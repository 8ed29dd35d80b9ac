#include "adaptive_bt/sim/trajectory_executor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace adaptive_bt::sim
{
namespace
{
/// What progress() reads for a goal that has not arrived, however late: 1 means arrived.
const double kProgressBeforeArrival = std::nextafter(1.0, 0.0);
}  // namespace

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

TrajectoryExecutor::TrajectoryExecutor(const ArmModel& model, const ArrivalCriteria& arrival) : model_(&model)
{
  setArrivalCriteria(arrival);
}

void TrajectoryExecutor::setArrivalCriteria(const ArrivalCriteria& arrival)
{
  if (!(arrival.tolerance_rad > 0.0) || !std::isfinite(arrival.tolerance_rad))
    throw std::invalid_argument("trajectory executor: the arrival tolerance is " +
                                std::to_string(arrival.tolerance_rad) + " rad; expected a positive finite number");
  if (!(arrival.settle_timeout_s >= 0.0) || !std::isfinite(arrival.settle_timeout_s))
    throw std::invalid_argument("trajectory executor: the settle timeout is " +
                                std::to_string(arrival.settle_timeout_s) +
                                " s; expected a finite number of seconds, 0 or more");
  arrival_ = arrival;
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
  abort_cause_ = AbortCause::NONE;
  peak_effort_nm = Eigen::VectorXd::Zero(Eigen::Index(n));
  return "";
}

void TrajectoryExecutor::cancel()
{
  if (state_ == State::RUNNING)
    state_ = State::CANCELED;
}

void TrajectoryExecutor::abort(const std::string& reason, AbortCause cause)
{
  if (state_ == State::RUNNING)
  {
    state_ = State::ABORTED;
    abort_reason_ = reason;
    abort_cause_ = cause;
  }
}

double TrajectoryExecutor::progress(double now_s) const
{
  if (points_.empty())
    return 0.0;
  if (state_ == State::SUCCEEDED)
    return 1.0;
  const double total = points_.back().time_from_start_s;
  const double elapsed = total > 0.0 ? std::clamp((now_s - start_s_) / total, 0.0, 1.0) : 1.0;
  return std::min(elapsed, kProgressBeforeArrival);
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
    q_des = points_.back().q;  // held until observe() sees the arm there (or gives up)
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

void TrajectoryExecutor::observe(double now_s, const Eigen::VectorXd& q_rad)
{
  if (size_t(q_rad.size()) != model_->dof())
    throw std::invalid_argument("trajectory executor: observe() got " + std::to_string(q_rad.size()) +
                                " joint positions for an arm of " + std::to_string(model_->dof()) + " joints");
  if (state_ != State::RUNNING)
    return;
  const Eigen::VectorXd& goal = points_.back().q;
  const double since_end_s = now_s - start_s_ - points_.back().time_from_start_s;
  if (since_end_s < 0.0)
    return;  // the setpoint is still on its way
  // Written so that a NaN position counts as out of tolerance.
  auto within = [&](Eigen::Index i) { return std::fabs(q_rad[i] - goal[i]) <= arrival_.tolerance_rad; };
  bool arrived = true;
  for (Eigen::Index i = 0; i < goal.size() && arrived; ++i)
    arrived = within(i);
  if (arrived)
  {
    state_ = State::SUCCEEDED;
    return;
  }
  if (since_end_s < arrival_.settle_timeout_s)
    return;
  std::string late;
  for (Eigen::Index i = 0; i < goal.size(); ++i)
    if (!within(i))
      late += (late.empty() ? "" : ", ") + model_->joints()[size_t(i)].name + " at " + std::to_string(q_rad[i]) +
              " rad is " + std::to_string(q_rad[i] - goal[i]) + " rad from its target " + std::to_string(goal[i]) +
              " rad";
  abort("not arrived " + std::to_string(since_end_s) + " s after the trajectory's end: " + late + " (tolerance " +
        std::to_string(arrival_.tolerance_rad) + " rad per joint)", AbortCause::NOT_ARRIVED);
}

}  // namespace adaptive_bt::sim
