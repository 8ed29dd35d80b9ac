#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "adaptive_bt/plugin_base.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt
{
/// Measurements of one control period.
struct HardwareState
{
  double stamp_s = -1.0;                 ///< the hardware's clock (simulated time for the simulator)
  std::vector<std::string> joint_names;  ///< arm joints, then the gripper
  std::vector<double> position_rad;
  std::vector<double> velocity_rad_s;
  std::vector<double> effort_nm;
  bool published = true;  ///< false: no new joint reading this period (a dropped message)
  bool estop_engaged = false;
};

struct TrajectoryStatus
{
  using State = MotionStatus::State;
  State state = State::IDLE;
  double progress = 0.0;
  std::vector<double> peak_effort_nm;
  std::string message;  ///< why it aborted
  /// FAILED because the arm had not arrived at the final point in time (not an overload).
  bool not_arrived = false;
};

/// A frame for tf: `child` relative to `parent`.
struct NamedFrame
{
  std::string parent;
  std::string child;
  Eigen::Isometry3d transform;
};

/// The robot's hardware behind the hardware nodelet, in ros_control's RobotHW idiom: read()
/// and write() once per control period, commands in between. A real driver is a plugin of
/// this base (`adaptive_bt/SimHardware` is the simulator).
///
/// Threading and errors, as the nodelet (`nodelets/hardware/hardware_nodelet.cpp`) calls it:
/// - One call at a time: the nodelet holds one mutex around every call, so no two methods run
///   at once and each sees what the previous one did. Methods need no locking of their own
///   for state only they touch.
/// - From several threads, though: the control thread calls write(), read(),
///   trajectoryStatus(), gripperPosition(), isGrasping(), isNavigating(), frames() and
///   stopTrajectory() (heartbeat lost); goal callbacks (the nodelet manager's threads) call
///   startTrajectory(), commandGripper() with gripperPosition(), and navigateTo(); cancel
///   callbacks call stopTrajectory() and stopNavigation(); the `~reset` service calls read(),
///   stopTrajectory() and stopNavigation(). A driver bound to one thread queues commands for
///   write(). initialize(), controlPeriodS() and isSimulated() are called once, at start-up.
/// - Blocking: while a method runs, the control thread and every callback wait for it. A
///   simulated backend returns at once and the nodelet paces it against the wall clock; a real
///   one paces the loop itself, read() or write() blocking until the next period (the nodelet
///   does not sleep for it). Every other method returns promptly.
/// - Any method may throw. The nodelet then latches a fault: it calls stopTrajectory() and
///   stopNavigation(), aborts every goal with the message, publishes it on `~fault` and
///   rejects new goals until `~reset` succeeds (which calls read(), stopTrajectory() and
///   stopNavigation() again). While latched it keeps calling write() (to hold the stopped arm)
///   and read() (to publish joint states), unless write() or a stop threw: then write() is
///   not called again until the reset.
/// - Invalid goals are not exceptions: startTrajectory() returns why it refuses one, and the
///   nodelet checks the gripper's and the base's goals for NaN before calling in.
class Hardware : public PluginBase
{
public:
  /// Control period in seconds (the Z1: 0.002).
  virtual double controlPeriodS() const = 0;
  /// Simulated hardware advances its own time; the nodelet then publishes /clock.
  virtual bool isSimulated() const = 0;
  /// The measurements of this period. Throwing skips the period's joint states and tf.
  virtual void read(HardwareState& state) = 0;
  /// Applies the commands; simulated hardware advances one control period.
  virtual void write() = 0;

  /// Starts an arm trajectory (positions in `joint_names` order), replacing a running one.
  /// "" or why it was rejected (nothing moves then).
  virtual std::string startTrajectory(const std::vector<std::string>& joint_names,
                                      const std::vector<std::vector<double>>& positions,
                                      const std::vector<double>& times_from_start_s) = 0;
  /// Stops the arm where it is; it then holds still through write(). Harmless when idle.
  virtual void stopTrajectory() = 0;
  /// The trajectory last started (its final state stays until the next start).
  virtual TrajectoryStatus trajectoryStatus() const = 0;

  virtual void commandGripper(bool close, double max_effort_nm) = 0;
  virtual bool isGrasping() const = 0;
  virtual double gripperPosition() const = 0;

  /// Starts walking the base to (x, y, yaw), replacing a walk under way; returns the expected
  /// duration in seconds.
  virtual double navigateTo(double x_m, double y_m, double yaw_rad) = 0;
  /// Stops the base where it is (a cancelled goal, a fault). Harmless when it stands.
  virtual void stopNavigation() = 0;
  virtual bool isNavigating() const = 0;

  /// Frames to broadcast: the base in the world, the arm links, the tool, the camera and the
  /// device handles.
  virtual std::vector<NamedFrame> frames() const = 0;

private:
  std::string kindName() const final { return "hardware"; }
};

}  // namespace adaptive_bt
