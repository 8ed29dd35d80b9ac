#include "adaptive_bt/sim/grocery_item.h"

#include <stdexcept>

namespace adaptive_bt::sim
{
GroceryItem::GroceryItem(const GroceryParams& params, const Eigen::Isometry3d& pose_world)
    : rest_position_world(pose_world.translation()), p_(params), pose_(pose_world)
{
  if (!(p_.mass_kg > 0) || !(p_.width_m > 0) || !(p_.friction_coefficient > 0) || !(p_.grip_force_limit_n > 0))
    throw std::invalid_argument("grocery item " + p_.name +
                                ": mass_kg, width_m, friction_coefficient and grip_force_limit_n must be positive");
}

}  // namespace adaptive_bt::sim
