// The only file of the planning library that includes OMPL (SIM_PARAMS.md §4: OMPL's headers
// are heavy to compile).
#include "adaptive_bt/planning/joint_space_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <stdexcept>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace adaptive_bt::planning
{
namespace
{
/// Uniform samples over the joint box from an RNG seeded for this query alone.
class SeededSampler : public ob::RealVectorStateSampler
{
public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space)
  {
    rng_.setLocalSeed(seed);
  }
};

Eigen::VectorXd toEigen(const ob::State* s, size_t n)
{
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(Eigen::Index(n));
  for (size_t i = 0; i < n; ++i)
    q[Eigen::Index(i)] = v->values[i];
  return q;
}

std::string outOfLimits(const char* what, const Eigen::VectorXd& q, const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper)
{
  if (q.size() != lower.size())
    return std::string(what) + " has " + std::to_string(q.size()) + " joint positions; the arm has " +
           std::to_string(lower.size()) + " joints";
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (!(q[i] >= lower[i] && q[i] <= upper[i]))
      return std::string(what) + " is outside the joint limits: joint " + std::to_string(i + 1) + " = " +
             std::to_string(q[i]) + " rad, limits [" + std::to_string(lower[i]) + ", " + std::to_string(upper[i]) + "]";
  return "";
}

/// The seed as OMPL's RNG takes it (32 bits), mixed so that nearby seeds differ in every bit.
std::uint_fast32_t mixSeed(uint64_t seed)
{
  uint64_t z = seed + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return std::uint_fast32_t((z ^ (z >> 31)) & 0xFFFFFFFFull);
}

}  // namespace

JointSpacePlanner::JointSpacePlanner(Eigen::VectorXd lower_rad, Eigen::VectorXd upper_rad, ValidityFn valid)
    : lower_rad_(std::move(lower_rad)), upper_rad_(std::move(upper_rad)), valid_(std::move(valid))
{
  if (lower_rad_.size() == 0 || lower_rad_.size() != upper_rad_.size())
    throw std::invalid_argument("JointSpacePlanner: the lower and upper limits must be non-empty and of one size");
  for (Eigen::Index i = 0; i < lower_rad_.size(); ++i)
    if (!(lower_rad_[i] < upper_rad_[i]))
      throw std::invalid_argument("JointSpacePlanner: joint " + std::to_string(i + 1) + " has lower >= upper");
  if (!valid_)
    throw std::invalid_argument("JointSpacePlanner: no validity function");
  // RRTConnect logs every query at INFO; keep warnings and errors.
  static const bool quiet = []
  {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
  }();
  (void)quiet;
}

JointPath JointSpacePlanner::plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, uint64_t seed,
                                  const JointPlannerOptions& options, const std::atomic<bool>* cancel) const
{
  JointPath out;
  if (!(options.max_step_rad > 0.0) || options.max_iterations < 1)
    throw std::invalid_argument("JointSpacePlanner::plan: max_step_rad must be positive and max_iterations >= 1");
  const size_t n = size_t(lower_rad_.size());
  if (auto why = outOfLimits("the start", start, lower_rad_, upper_rad_); !why.empty())
    return out.message = why, out;
  if (auto why = outOfLimits("the goal", goal, lower_rad_, upper_rad_); !why.empty())
    return out.message = why, out;
  if (!valid_(start))
    return out.message = "the start is in collision", out;
  if (!valid_(goal))
    return out.message = "the goal is in collision", out;

  auto space = std::make_shared<ob::RealVectorStateSpace>(unsigned(n));
  ob::RealVectorBounds bounds { unsigned(n) };
  for (size_t i = 0; i < n; ++i)
  {
    bounds.setLow(unsigned(i), lower_rad_[Eigen::Index(i)]);
    bounds.setHigh(unsigned(i), upper_rad_[Eigen::Index(i)]);
  }
  space->setBounds(bounds);
  const std::uint_fast32_t rng_seed = mixSeed(seed);
  space->setStateSamplerAllocator([rng_seed](const ob::StateSpace* s)
                                  { return std::make_shared<SeededSampler>(s, rng_seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([this, n](const ob::State* s) { return valid_(toEigen(s, n)); });
  // The motion check steps by a fraction of the space's extent: make it max_step_rad.
  si->setStateValidityCheckingResolution(options.max_step_rad / space->getMaximumExtent());
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> s0(space), s1(space);
  for (size_t i = 0; i < n; ++i)
  {
    s0[unsigned(i)] = start[Eigen::Index(i)];
    s1[unsigned(i)] = goal[Eigen::Index(i)];
  }
  pdef->setStartAndGoalStates(s0, s1);

  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setProblemDefinition(pdef);
  if (options.range_rad > 0.0)
    planner->setRange(options.range_rad);
  // Exact linear search instead of the default GNAT, whose pivots come from an RNG of its own
  // that no seed reaches. setNearestNeighbors() also sets the planner up.
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();

  // One evaluation per RRTConnect iteration (its loop tests the condition once per sample).
  int evaluations = 0;
  bool was_canceled = false;
  const ob::PlannerTerminationCondition ptc(
      [&]
      {
        if (cancel && cancel->load(std::memory_order_relaxed))
          return was_canceled = true;
        return ++evaluations > options.max_iterations;
      });
  const ob::PlannerStatus status = planner->solve(ptc);
  out.iterations = std::min(evaluations, options.max_iterations);
  if (was_canceled)
  {
    out.canceled = true;
    out.message = "canceled after " + std::to_string(out.iterations) + " iterations";
    return out;
  }
  if (status != ob::PlannerStatus::EXACT_SOLUTION)
  {
    out.message = "no collision-free path within " + std::to_string(options.max_iterations) +
                  " iterations (OMPL: " + status.asString() + ")";
    return out;
  }
  const auto path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  std::vector<Eigen::VectorXd> raw;
  for (const ob::State* s : path->getStates())
    raw.push_back(toEigen(s, n));

  // Greedy shortcutting: from each kept waypoint, jump to the farthest one in free sight.
  // Deterministic, and bounded by the motion checks it may spend.
  auto free_motion = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b)
  {
    ++out.shortcut_checks;
    ob::ScopedState<ob::RealVectorStateSpace> sa(space), sb(space);
    for (size_t i = 0; i < n; ++i)
    {
      sa[unsigned(i)] = a[Eigen::Index(i)];
      sb[unsigned(i)] = b[Eigen::Index(i)];
    }
    return si->checkMotion(sa.get(), sb.get());
  };
  out.waypoints.push_back(raw.front());
  size_t i = 0;
  while (i + 1 < raw.size())
  {
    size_t next = i + 1;
    for (size_t j = raw.size() - 1; j > i + 1; --j)
    {
      if (out.shortcut_checks >= options.shortcut_max_checks || (cancel && cancel->load(std::memory_order_relaxed)))
        break;
      if (free_motion(raw[i], raw[j]))
      {
        next = j;
        break;
      }
    }
    out.waypoints.push_back(raw[next]);
    i = next;
  }
  if (cancel && cancel->load(std::memory_order_relaxed))
  {
    out.canceled = true;
    out.waypoints.clear();
    out.message = "canceled while shortcutting";
    return out;
  }
  out.solved = true;
  return out;
}

}  // namespace adaptive_bt::planning
