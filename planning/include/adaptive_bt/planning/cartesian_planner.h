#pragma once

#include <Eigen/Geometry>
#include <atomic>
#include <string>
#include <vector>

#include "adaptive_bt/planning/collision_checker.h"

namespace adaptive_bt::planning
{
struct CartesianOptions
{
  /// The tool is solved for every this much along a straight line, and every
  /// `orientation_step_rad` of rotation, whichever gives more samples.
  double position_step_m = 0.005;
  double orientation_step_rad = 0.03;
  /// A larger change of any joint between two samples means the arm left the path (a
  /// singularity, or a switch of elbow or wrist), so the path fails there.
  double max_joint_jump_rad = 0.2;
  /// Joint-space distance between collision checks between two samples.
  double max_step_rad = 0.003;
  sim::ArmModel::IkOptions ik;
};

/// The tool along Cartesian waypoints, solved to joint configurations.
struct CartesianPath
{
  bool solved = false;
  bool canceled = false;
  std::vector<Eigen::VectorXd> q;         ///< one per sample, after the start
  std::vector<double> segment_length_m;   ///< tool travel to each sample
  std::vector<double> segment_angle_rad;  ///< tool rotation to each sample
  int ik_solves = 0;
  std::string message;  ///< why and where it failed
};

/// Straight lines (positions) and slerps (orientations) of the tool between waypoints, each
/// sampled finely and solved by damped least-squares IK seeded from the previous sample, so the
/// arm stays on one branch; the path fails, saying which waypoint and how far along, when IK
/// does not converge (out of reach, a joint limit), a joint jumps (continuity), or a motion
/// between samples collides.
///
/// Threading: as its CollisionChecker (one planning thread); `cancel` from any thread.
class CartesianPlanner
{
public:
  explicit CartesianPlanner(const CollisionChecker& checker) : checker_(checker) {}

  CartesianPath plan(const Eigen::VectorXd& start_q, const std::vector<Eigen::Isometry3d>& waypoints,
                     const std::string& allowed_contact, const CartesianOptions& options,
                     const std::atomic<bool>* cancel = nullptr) const;

private:
  const CollisionChecker& checker_;
};

}  // namespace adaptive_bt::planning
