#include "grasp_owner.h"

#include <map>

namespace adaptive_bt::strategies
{
namespace
{
std::map<const GripperControl*, const void*>& owners()
{
  static std::map<const GripperControl*, const void*> by_gripper;
  return by_gripper;
}
}  // namespace

void noteGraspOwner(const GripperControl& gripper, const void* owner)
{
  owners()[&gripper] = owner;
}

bool holdsOwnGrasp(const GripperControl& gripper, const void* owner)
{
  if (!gripper.isGrasping())
    return false;
  const auto it = owners().find(&gripper);
  return it != owners().end() && it->second == owner;
}

bool holdsOthersGrasp(const GripperControl& gripper, const void* owner)
{
  if (!gripper.isGrasping())
    return false;
  const auto it = owners().find(&gripper);
  return it != owners().end() && it->second != nullptr && it->second != owner;
}

}  // namespace adaptive_bt::strategies
