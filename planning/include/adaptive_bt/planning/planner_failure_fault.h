#pragma once

#include "adaptive_bt/motion_planner.h"

namespace adaptive_bt::planning
{
/// What the scene's planner-failure fault makes of a plan that was requested or due while it
/// was active: a failure that keeps what planning cost. One definition for lockstep
/// (SimMotionPlanner) and the planning nodelet, so the two fail alike. Header-only: it needs no
/// OMPL or FCL, and the nodelet needs nothing of the lockstep host.
inline MotionPlan failedByPlannerFault(const MotionPlan& planned)
{
  MotionPlan failed;
  failed.planning_time_s = planned.planning_time_s;
  failed.iterations = planned.iterations;
  failed.message = "the scene's planner-failure fault is active: planning failed";
  return failed;
}

}  // namespace adaptive_bt::planning
