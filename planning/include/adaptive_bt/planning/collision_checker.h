#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/planning/robot_geometry.h"
#include "adaptive_bt/planning/scene_geometry.h"
#include "adaptive_bt/sim/arm_model.h"

namespace adaptive_bt::planning
{
/// Boolean collision checks of the arm at a configuration against the scene and itself (FCL
/// `collide()`, never its distance queries: FCL 0.7's box distances are wrong with the default
/// solver, SIM_PARAMS.md §4 pitfall 5). Pairs the robot geometry disables are skipped; every
/// other pair of different bodies is checked, after a bounding-sphere test.
///
/// Threading: not thread-safe (a check poses the shapes it keeps); one per planning thread.
class CollisionChecker
{
public:
  CollisionChecker(sim::ArmModel arm, RobotGeometry robot, std::vector<SceneObject> scene_world);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  const sim::ArmModel& arm() const { return arm_; }
  const RobotGeometry& robot() const { return robot_; }
  const std::vector<SceneObject>& scene() const { return scene_; }

  /// Where the arm's base (link00) is in the world: scene objects are posed in the world and
  /// checked in the base frame. Identity until set.
  void setArmBaseWorld(const Eigen::Isometry3d& arm_base_world);

  /// True when the arm at `q` touches the scene or itself. Bodies that may touch the allowed
  /// contact ignore the scene objects of the device named `allowed_contact` ("" for none).
  bool collide(const Eigen::VectorXd& q, const std::string& allowed_contact = {}) const;
  /// "" when `q` is free, else the first touching pair, e.g. "link03 (link03_1) touches wall".
  std::string describeContact(const Eigen::VectorXd& q, const std::string& allowed_contact = {}) const;

  /// True when every configuration on the straight joint-space segment a→b is free, checked at
  /// most `max_step_rad` apart (Euclidean in joint space), both ends included.
  bool segmentFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double max_step_rad,
                   const std::string& allowed_contact = {}) const;

  /// collide() calls so far (what a plan cost).
  uint64_t checks() const { return checks_; }

  /// The most any point of the robot can move per radian of joint-space (Euclidean) motion: a
  /// bound from each joint's distance to the farthest shape beyond it. A segment checked every
  /// δ rad is checked every ≤ δ·bound metres in Cartesian space.
  double maxPointSpeedPerJointRad() const { return max_point_speed_m_per_rad_; }

private:
  struct Impl;
  /// Index of the first touching pair, or -1 (robot–scene pairs after the self pairs).
  long firstContact(const Eigen::VectorXd& q, const std::string& allowed_contact) const;

  sim::ArmModel arm_;
  RobotGeometry robot_;
  std::vector<SceneObject> scene_;
  std::unique_ptr<Impl> impl_;
  double max_point_speed_m_per_rad_ = 0.0;
  mutable uint64_t checks_ = 0;
};

}  // namespace adaptive_bt::planning
