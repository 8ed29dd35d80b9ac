#pragma once

#include "adaptive_bt/planning/planning_engine.h"

namespace adaptive_bt::planning
{
/// What a plan costs in simulated time in lockstep, as a function of the work it did, so that
/// the same query costs the same simulated time on any machine (wall time would make trials
/// irreproducible):
///
///   charge_s = fixed_s + per_iteration_s · iterations + per_ik_solve_s · ik_solves
///
/// The defaults are this machine's measured costs rounded up (docs/planning.md, "The
/// simulated-time charge"): a query's set-up and shortcutting, one RRTConnect iteration with
/// its motion checks, one IK solve with its collision checks.
struct PlanningCharge
{
  double fixed_s = 0.003;
  double per_iteration_s = 0.0005;
  double per_ik_solve_s = 0.00002;

  double chargeS(const PlanningWork& work) const
  {
    return fixed_s + per_iteration_s * work.iterations + per_ik_solve_s * work.ik_solves;
  }
};

}  // namespace adaptive_bt::planning
