#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace adaptive_bt::planning
{
struct JointPlannerOptions
{
  /// RRTConnect iterations (one sample and its tree extensions each) before giving up.
  int max_iterations = 5000;
  /// Joint-space (Euclidean) distance between the configurations checked along a motion.
  double max_step_rad = 0.003;
  /// RRTConnect's extension length; 0 keeps OMPL's default (a fifth of the space's extent).
  double range_rad = 0.0;
  /// Motion checks the shortcutting may spend; bounded by count, never by time.
  int shortcut_max_checks = 60;
};

/// A collision-free joint-space path, or why there is none.
struct JointPath
{
  bool solved = false;
  bool canceled = false;
  std::vector<Eigen::VectorXd> waypoints;  ///< start first, goal last
  int iterations = 0;                      ///< RRTConnect iterations used
  int shortcut_checks = 0;                 ///< motion checks the shortcutting used
  std::string message;                     ///< why it failed
};

/// Joint-space planning with OMPL's RRTConnect over a box of joint limits, deterministic for a
/// seed: planning is bounded by iterations (never by time), the samples come from a sampler
/// seeded per query (a StateSamplerAllocator; OMPL's global RNG::setSeed works only before the
/// first RNG exists, SIM_PARAMS.md §4 pitfall 2), nearest neighbours are searched exactly
/// (linear search: no randomised index), and the shortcutting is greedy. Only an EXACT solution
/// counts (RRTConnect reports an approximate one otherwise, pitfall 3). Each motion is checked
/// every `max_step_rad` (pitfall 4: OMPL's default of 1 % of the extent steps ~0.1 rad).
///
/// Threading: plan() may run on any thread; `cancel` may be set from another thread and stops
/// planning within one iteration. The validity function is called on the planning thread.
class JointSpacePlanner
{
public:
  /// True when a configuration is collision-free.
  using ValidityFn = std::function<bool(const Eigen::VectorXd&)>;

  JointSpacePlanner(Eigen::VectorXd lower_rad, Eigen::VectorXd upper_rad, ValidityFn valid);

  /// A path from `start` to `goal`; both must be within the limits and valid (checked first,
  /// with the reason). `cancel` may be null.
  JointPath plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, uint64_t seed,
                 const JointPlannerOptions& options, const std::atomic<bool>* cancel = nullptr) const;

private:
  Eigen::VectorXd lower_rad_, upper_rad_;
  ValidityFn valid_;
};

}  // namespace adaptive_bt::planning
