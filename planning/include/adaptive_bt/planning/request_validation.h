#pragma once

#include <cstddef>
#include <string>

#include "adaptive_bt/motion_planner.h"

namespace adaptive_bt::planning
{
/// "" when `request` is well formed for an arm of `dof` joints, else what is wrong with it:
/// joint vectors of the wrong size or with NaN, a speed factor outside (0, 1], a pose that is
/// not a rigid transform of finite numbers, a Cartesian request without waypoints or speeds.
/// PlanningEngine::validate() is this for its arm; the ROS MotionPlanner client checks requests
/// with it before they leave, so that both refuse a malformed request in request() alike.
/// (Light: no collision model, OMPL or FCL behind it.)
std::string validateRequest(const MotionPlanRequest& request, size_t dof);

}  // namespace adaptive_bt::planning
