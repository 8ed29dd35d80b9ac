#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <string>

namespace adaptive_bt::sim
{
/// A grocery item (SIM_PARAMS.md §2.5).
/// \code
///   name: orange
///   mass_kg: 0.14
///   width_m: 0.075                   between the jaws when grasped
///   grip_force_limit_n: 25           a fragile item is damaged above this grip force (.inf: robust)
///   friction_coefficient: 0.6        jaw-item friction
/// \endcode
struct GroceryParams
{
  std::string name = "item";
  double mass_kg = 0.1;
  double width_m = 0.06;
  double grip_force_limit_n = std::numeric_limits<double>::infinity();
  double friction_coefficient = 0.6;
};

/// An item's state: where it is, whether it is held, damaged or dropped.
class GroceryItem
{
public:
  GroceryItem(const GroceryParams& params, const Eigen::Isometry3d& pose_world);
  const GroceryParams& params() const { return p_; }
  const Eigen::Isometry3d& pose() const { return pose_; }
  void setPose(const Eigen::Isometry3d& pose) { pose_ = pose; }

  /// The largest acceleration-plus-gravity load the grip can hold: 2 jaws × μ × F.
  double holdableForceN(double grip_force_n) const { return 2.0 * p_.friction_coefficient * grip_force_n; }
  /// Force the grip must hold when the gripper accelerates at `accel_world`: m |a − g|.
  double requiredHoldForceN(const Eigen::Vector3d& accel_world, const Eigen::Vector3d& gravity) const
  {
    return p_.mass_kg * (accel_world - gravity).norm();
  }
  bool isDamagedBy(double grip_force_n) const { return grip_force_n > p_.grip_force_limit_n; }

  /// Whether the tool at `tool_position_world` has carried the item off where it rests: more
  /// than `kLiftOffM` from it. Until then the support (the table) carries its weight.
  bool leftSupportAt(const Eigen::Vector3d& tool_position_world) const
  {
    return (tool_position_world - rest_position_world).norm() > kLiftOffM;
  }
  static constexpr double kLiftOffM = 0.003;

  bool held = false;
  bool damaged = false;
  bool dropped = false;
  /// Stands on a support (ItemSpec::on_support). Let go of, an item stays where it is (the
  /// simulator does not model falling), so this does not change.
  bool on_support = false;
  /// Carried off its support (or grasped without one) since it was grasped: its weight and inertia load the grip and
  /// the arm, and it can slip. Cleared when it is released.
  bool carried = false;
  /// Where it rests when not carried: where the scene placed it, where the gripper let go of it,
  /// and while grasped, where the tool was when the jaws closed on it.
  Eigen::Vector3d rest_position_world = Eigen::Vector3d::Zero();

private:
  GroceryParams p_;
  Eigen::Isometry3d pose_;
};

}  // namespace adaptive_bt::sim
