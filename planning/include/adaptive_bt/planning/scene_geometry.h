#pragma once

#include <string>
#include <vector>

#include "adaptive_bt/planning/collision_shape.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::planning
{
/// A fixed solid of the world, its pose in the world frame. `device` names the device or item
/// it belongs to when it is something the gripper may be allowed to touch (a valve's handle, an
/// e-stop's head, an item); mounts, walls, tables and the basket have none.
struct SceneObject
{
  CollisionShape shape;
  std::string device;
};

/// The planner's view of a scene:
/// - each valve's handle as the disc it sweeps in a full turn (a T-bar of the authors' 6.3 mm
///   radius and the valve's handle_radius_m; a handwheel 19 mm thick), so the model holds at any
///   handle angle (SIM_PARAMS.md §2.1);
/// - each e-stop's head (cap r 16.5 mm × 14 mm and shaft r 14 mm × 11 mm, §2.1);
/// - each item as a sphere of its jaw width;
/// - the basket's floor and four walls (5 mm [EST]);
/// - the scene's `obstacles:` (mounts, walls, tables).
std::vector<SceneObject> sceneObjects(const sim::SceneConfig& scene);

}  // namespace adaptive_bt::planning
