#pragma once

#include <algorithm>

namespace adaptive_bt_test_plugins
{
/// An integrator's new kind of resource: a force sensor behind a tool pressed against a spring
/// contact. The reading is the contact's stiffness times the depth the tool is pressed to, so
/// the depth at which a strategy reaches a force follows from the stiffness the sensor was
/// configured with (SimulatedForceSensorProvider, from its ROS parameters).
///
/// Threading: the tick thread only (the strategy presses, the condition reads).
class SimulatedForceSensor
{
public:
  explicit SimulatedForceSensor(double stiffness_n_per_mm) : stiffness_n_per_mm_(stiffness_n_per_mm) {}

  /// Moves the tool to `depth_mm` into the contact (0 or less: not touching).
  void pressTo(double depth_mm) { depth_mm_ = std::max(0.0, depth_mm); }
  double depthMm() const { return depth_mm_; }
  /// The measured contact force.
  double forceN() const { return stiffness_n_per_mm_ * depth_mm_; }
  double stiffnessNPerMm() const { return stiffness_n_per_mm_; }

private:
  double stiffness_n_per_mm_;
  double depth_mm_ = 0.0;
};

}  // namespace adaptive_bt_test_plugins
