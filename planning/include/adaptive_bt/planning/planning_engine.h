#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "adaptive_bt/motion_planner.h"
#include "adaptive_bt/planning/cartesian_planner.h"
#include "adaptive_bt/planning/collision_checker.h"
#include "adaptive_bt/planning/joint_space_planner.h"

namespace adaptive_bt::planning
{
struct PlanningOptions
{
  /// Joint-space planning. Its max_step_rad is derived from max_tool_step_m (below) when ≤ 0.
  JointPlannerOptions joint { 5000, 0.0, 0.0, 60 };
  /// Collision checks along a motion are at most this far apart at any point of the robot: less
  /// than half the thinnest solid in the scenes (the 10 mm valve stem, the 12.6 mm T-bar), so a
  /// motion cannot step through one (SIM_PARAMS.md §4 pitfall 4).
  double max_tool_step_m = 0.005;
  CartesianOptions cartesian;
  /// TO_TOOL_POSE: IK seeds tried after the start configuration, drawn from the query's seed.
  int ik_restarts = 8;
};

/// What a query cost: the input of the simulated-time charge (planning_charge.h).
struct PlanningWork
{
  int iterations = 0;  ///< RRTConnect iterations
  int ik_solves = 0;   ///< IK problems solved (goal poses, Cartesian samples)
  uint64_t collision_checks = 0;
};

struct PlanningOutcome
{
  enum class Status
  {
    SUCCEEDED,
    FAILED,
    CANCELED,
  };
  Status status = Status::FAILED;
  MotionPlan plan;  ///< timed when SUCCEEDED; `message` says why otherwise
  PlanningWork work;
};

/// Turns a MotionPlanRequest into a timed MotionPlan within the arm's limits: TO_JOINTS and
/// TO_TOOL_POSE (IK, then a collision-free joint-space path) with OMPL's RRTConnect,
/// CARTESIAN through CartesianPlanner. Deterministic for a request, start and seed. A plan's
/// `positions` start after the start configuration (the executor starts from where the arm
/// is); `planning_time_s` is left 0 for the caller to fill (simulated or wall time).
///
/// Threading: plan() on one thread at a time (the nodelet's worker); `cancel` may be set from
/// any thread and stops the query within one planner iteration or one Cartesian sample.
class PlanningEngine
{
public:
  explicit PlanningEngine(std::shared_ptr<CollisionChecker> checker, PlanningOptions options = {});

  /// "" when `request` is well formed for this arm, else what is wrong with it.
  std::string validate(const MotionPlanRequest& request) const;

  PlanningOutcome plan(const MotionPlanRequest& request, const Eigen::VectorXd& current_q, uint64_t seed,
                       const std::atomic<bool>* cancel = nullptr) const;

  CollisionChecker& checker() { return *checker_; }
  const PlanningOptions& options() const { return options_; }
  /// The joint-space step that keeps every point of the robot within max_tool_step_m.
  double maxStepRad() const { return options_.joint.max_step_rad; }

private:
  PlanningOutcome planJoints(const MotionPlanRequest& request, const Eigen::VectorXd& start,
                             const Eigen::VectorXd& goal, uint64_t seed, const std::atomic<bool>* cancel) const;
  PlanningOutcome planCartesian(const MotionPlanRequest& request, const Eigen::VectorXd& start,
                                const std::atomic<bool>* cancel) const;

  std::shared_ptr<CollisionChecker> checker_;
  PlanningOptions options_;
  JointSpacePlanner joint_planner_;
  Eigen::VectorXd velocity_limit_rad_s_;
  /// The allowed contact of the query in progress, read by the joint planner's validity check.
  mutable std::string allowed_contact_;
};

}  // namespace adaptive_bt::planning
