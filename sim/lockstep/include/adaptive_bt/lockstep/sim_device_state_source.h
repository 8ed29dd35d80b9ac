#pragma once

#include <memory>
#include <optional>
#include <string>

#include "adaptive_bt/proprioception/button_stroke_tracker.h"
#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/sim/simulator.h"
#include "adaptive_bt/sim/wrist_valve_tracker.h"

namespace adaptive_bt::lockstep
{
/// One device of the simulator as a DeviceStateSource, stamped with the simulated time.
///
/// A valve's rotation (closing positive, unwrapped) is measured the way the robot can: through
/// the grasped wrist. While the gripper holds the valve, the tool's rotation about the valve's
/// axis between two joint-state readings — forward kinematics of the *measured* joint angles,
/// noise included — is the handle's; while it does not, the reading stays where it was (a
/// camera can tell the handle's angle only modulo its symmetry, so it cannot unwrap it). The
/// simulator's own valve angle is never read (sim::WristValveTracker, which the ROS executor's
/// WristDeviceStateSource shares; "holds" is the gripper's report that it holds something). An e-stop's
/// stroke and latch are measured from the tool's position along the button's axis
/// (proprioception::ButtonStrokeTracker, on the same forward kinematics of the measured joints):
/// the simulator's own stroke and latch are never read; the latch the button starts with is the
/// scene's (what the robot is told). "Holding" its head is the gripper's own report that it
/// holds something (SimGripper::isGrasping).
///
/// Throws std::invalid_argument naming the device and the scene's valves and e-stops when the
/// scene has neither of that name.
class SimDeviceStateSource : public DeviceStateSource
{
public:
  SimDeviceStateSource(std::shared_ptr<sim::Simulator> sim, std::string device);
  DeviceReading latest() const override;

private:
  void trackButton() const;

  std::shared_ptr<sim::Simulator> sim_;
  std::string device_;
  // The wrist tracking, for a valve (latest() is called on the tick thread; it ignores a
  // reading it has already seen).
  mutable std::optional<sim::WristValveTracker> tracker_;
  // The button tracking, for an e-stop (its placement in the base frame is set from the scene
  // at each reading: the base may have walked).
  size_t estop_index_ = 0;
  mutable std::unique_ptr<proprioception::ButtonStrokeTracker> button_;
  mutable double button_stamp_s_ = -1.0;
};

}  // namespace adaptive_bt::lockstep
