#include "adaptive_bt/lockstep/sim_arm_motion.h"

#include "adaptive_bt/lockstep/motion_state.h"

namespace adaptive_bt::lockstep
{
SimArmMotion::SimArmMotion(std::shared_ptr<sim::Simulator> sim) : sim_(std::move(sim))
{
  for (const auto& j : sim_->arm().joints())
    names_.push_back(j.name);
}

std::vector<double> SimArmMotion::currentPositions() const
{
  return std::vector<double>(sim_->q().data(), sim_->q().data() + sim_->q().size());
}

std::pair<double, double> SimArmMotion::jointLimits(size_t index) const
{
  const auto& j = sim_->arm().joints().at(index);
  return { j.lower_rad, j.upper_rad };
}

std::string SimArmMotion::start(const std::vector<std::vector<double>>& positions,
                                const std::vector<double>& times_from_start_s)
{
  if (positions.size() != times_from_start_s.size())
    return "positions and times differ in length (" + std::to_string(positions.size()) + " and " +
           std::to_string(times_from_start_s.size()) + ")";
  std::vector<sim::TrajectoryPoint> points;
  points.reserve(positions.size());
  for (size_t k = 0; k < positions.size(); ++k)
    points.push_back({ Eigen::Map<const Eigen::VectorXd>(positions[k].data(), Eigen::Index(positions[k].size())),
                       times_from_start_s[k] });
  return sim_->startTrajectory(points);
}

MotionStatus SimArmMotion::status() const
{
  MotionStatus s;
  const auto& executor = sim_->executor();
  s.state = toMotionState(executor.state());
  s.progress = executor.progress(sim_->now());
  s.message = executor.abortReason();
  return s;
}

void SimArmMotion::cancel()
{
  sim_->executor().cancel();
}

}  // namespace adaptive_bt::lockstep
