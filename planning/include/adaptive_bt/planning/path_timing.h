#pragma once

#include <Eigen/Core>
#include <vector>

namespace adaptive_bt::planning
{
/// Times from the start for a joint path that starts at `start` and passes `waypoints` (the
/// start itself not among them), as the trajectory executor takes them (it interpolates
/// linearly): each segment lasts as long as its slowest joint needs at `speed_factor` times
/// its velocity limit, and at least `min_segment_s[k]` when given (a Cartesian path's tool
/// speeds) and 1 ms, so times always increase.
std::vector<double> timeJointPath(const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& waypoints,
                                  const Eigen::VectorXd& velocity_limit_rad_s, double speed_factor,
                                  const std::vector<double>& min_segment_s = {});

/// Σ over segments of the Euclidean joint-space distance, from `start` through `waypoints`.
double jointPathLengthRad(const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& waypoints);

}  // namespace adaptive_bt::planning
