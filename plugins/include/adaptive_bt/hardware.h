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
};

/// A frame for tf: `child` relative to `parent`.
struct NamedFrame
{
  std::string parent;
  std::string child;
  Eigen::Isometry3d transform;
};

/// The robot's hardware behind the hardware nodelet, in ros_control's RobotHW idiom: the
/// nodelet calls read() and write() once per control period on its own thread; the command
/// methods are called on that thread too, between them. A real driver is a plugin of this
/// base (`adaptive_bt/SimHardware` is the simulator).
class Hardware : public PluginBase
{
public:
  /// Control period in seconds (the Z1: 0.002).
  virtual double controlPeriodS() const = 0;
  /// Simulated hardware advances its own time; the nodelet then publishes /clock.
  virtual bool isSimulated() const = 0;
  virtual void read(HardwareState& state) = 0;
  /// Applies the commands; simulated hardware advances one control period.
  virtual void write() = 0;

  /// Starts an arm trajectory (positions in `joint_names` order). "" or why it was rejected.
  virtual std::string startTrajectory(const std::vector<std::string>& joint_names,
                                      const std::vector<std::vector<double>>& positions,
                                      const std::vector<double>& times_from_start_s) = 0;
  /// Stops the arm where it is.
  virtual void stopTrajectory() = 0;
  virtual TrajectoryStatus trajectoryStatus() const = 0;

  virtual void commandGripper(bool close, double max_effort_nm) = 0;
  virtual bool isGrasping() const = 0;
  virtual double gripperPosition() const = 0;

  /// Starts walking the base to (x, y, yaw); returns the expected duration in seconds.
  virtual double navigateTo(double x_m, double y_m, double yaw_rad) = 0;
  /// Stops the base where it is (a cancelled navigation goal).
  virtual void stopNavigation() = 0;
  virtual bool isNavigating() const = 0;

  /// Frames to broadcast: the base in the world, the arm links, the tool, the camera and the
  /// device handles.
  virtual std::vector<NamedFrame> frames() const = 0;

private:
  std::string kindName() const final { return "hardware"; }
};

}  // namespace adaptive_bt
