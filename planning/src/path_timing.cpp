#include "adaptive_bt/planning/path_timing.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace adaptive_bt::planning
{
namespace
{
constexpr double kMinSegmentS = 1e-3;
}

std::vector<double> timeJointPath(const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& waypoints,
                                  const Eigen::VectorXd& velocity_limit_rad_s, double speed_factor,
                                  const std::vector<double>& min_segment_s)
{
  if (!(speed_factor > 0.0 && speed_factor <= 1.0))
    throw std::invalid_argument("timeJointPath: speed_factor must be in (0, 1], not " + std::to_string(speed_factor));
  if (!min_segment_s.empty() && min_segment_s.size() != waypoints.size())
    throw std::invalid_argument("timeJointPath: " + std::to_string(min_segment_s.size()) +
                                " minimum segment durations for " + std::to_string(waypoints.size()) + " waypoints");
  std::vector<double> times;
  times.reserve(waypoints.size());
  double t = 0.0;
  Eigen::VectorXd prev = start;
  for (size_t k = 0; k < waypoints.size(); ++k)
  {
    const Eigen::VectorXd& q = waypoints[k];
    if (q.size() != velocity_limit_rad_s.size() || prev.size() != q.size())
      throw std::invalid_argument("timeJointPath: waypoint " + std::to_string(k) + " has " + std::to_string(q.size()) +
                                  " joints; the velocity limits " + std::to_string(velocity_limit_rad_s.size()));
    double dt = kMinSegmentS;
    for (Eigen::Index i = 0; i < q.size(); ++i)
      dt = std::max(dt, std::abs(q[i] - prev[i]) / (velocity_limit_rad_s[i] * speed_factor));
    if (!min_segment_s.empty())
      dt = std::max(dt, min_segment_s[k]);
    t += dt;
    times.push_back(t);
    prev = q;
  }
  return times;
}

double jointPathLengthRad(const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& waypoints)
{
  double length = 0.0;
  const Eigen::VectorXd* prev = &start;
  for (const auto& q : waypoints)
  {
    length += (q - *prev).norm();
    prev = &q;
  }
  return length;
}

}  // namespace adaptive_bt::planning
