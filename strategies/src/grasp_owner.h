#pragma once
// Private to the strategies library.

#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::strategies
{
/// Which strategy made the grasp a gripper holds now. Two strategies of one task grasp the same
/// device differently (the needle valve's head-on and side grasps), and after a strategy switch
/// the gripper still holds what the previous one grasped: a strategy may keep twisting only a
/// grasp it made itself, else it lets go and grasps its own way. Keyed by the gripper: one
/// robot, one record. Tick thread only.
void noteGraspOwner(const GripperControl& gripper, const void* owner);
/// True when the gripper holds something and `owner` made that grasp.
bool holdsOwnGrasp(const GripperControl& gripper, const void* owner);
/// True when the gripper holds something another strategy grasped (not a grasp nobody noted,
/// such as a host's scripted one).
bool holdsOthersGrasp(const GripperControl& gripper, const void* owner);

}  // namespace adaptive_bt::strategies
