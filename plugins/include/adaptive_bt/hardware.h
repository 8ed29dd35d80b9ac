#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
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

/// A camera on the robot: a pinhole without distortion, where it sits, how often it can expose.
///
/// Pixel convention (perception's): pixel (i, j) covers [i, i+1) × [j, j+1), so its centre is at
/// (i + 0.5, j + 0.5) and (cx, cy) is the principal point in that convention. (ROS's
/// sensor_msgs/CameraInfo puts pixel centres at integers: the nodelet publishes cx − 0.5.)
struct CameraCalibration
{
  std::string parent_frame;                                         ///< the link it is fixed to (link06)
  std::string body_frame;                                           ///< the camera body (x forward, y left, z up)
  std::string optical_frame;                                        ///< z forward, x right, y down: images' frame_id
  Eigen::Isometry3d parent_T_body = Eigen::Isometry3d::Identity();  ///< the mount, m
  Eigen::Isometry3d body_T_optical = Eigen::Isometry3d::Identity();
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
  double max_rate_hz = 0.0;  ///< frames are exposed at multiples of 1 / max_rate_hz (the wrist camera: 15)
};

/// One image: 8-bit grey levels (mono8), row by row, `width_px` bytes per row.
struct CameraImage
{
  double stamp_s = -1.0;  ///< the exposure, on the hardware's clock
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> pixels;
};

/// An image whose exposure is fixed (what the camera sees, when) but not yet read out or drawn.
/// Hardware::exposeCamera() makes one on the control thread; the nodelet develops it on a thread
/// of its own, so reading out or rendering never holds up the control loop.
class CameraExposure
{
public:
  virtual ~CameraExposure() = default;
  /// The exposure's time on the hardware's clock.
  virtual double stampS() const = 0;
  /// The image. Called once, on the nodelet's camera thread, while the control thread goes on
  /// calling the Hardware: it must not touch the Hardware's state (an exposure holds its own
  /// copy of what it needs). May block for as long as reading out or rendering takes; may throw
  /// (the image is then lost and the nodelet logs why).
  virtual CameraImage develop() = 0;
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
/// - The camera (optional: hasCamera() and cameraCalibration() are called once, at start-up):
///   images are taken on request, never per frame. On a request, the control thread calls
///   exposeCamera() in the first control period at or after the next frame time (a multiple of
///   1 / max_rate_hz on the hardware's clock), under the same mutex as every other method; the
///   CameraExposure it returns is developed on the nodelet's camera thread, outside the mutex
///   (see CameraExposure::develop()). An exception from exposeCamera() loses that image only:
///   the camera does not move the arm, so it latches no fault.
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

  /// Frames to broadcast: the base in the world, the arm links, the tool and the device
  /// handles. (A camera's mount is cameraCalibration()'s; the nodelet sends it as static tf.)
  virtual std::vector<NamedFrame> frames() const = 0;

  /// Whether the hardware has a camera; without one the nodelet serves no images.
  virtual bool hasCamera() const { return false; }
  /// The camera's frames, intrinsics and rate (only called when hasCamera()).
  virtual CameraCalibration cameraCalibration() const { return {}; }
  /// Fixes an image of now: what the camera sees and when (only called when hasCamera()). Returns
  /// promptly; the slow part is the exposure's develop().
  virtual std::unique_ptr<CameraExposure> exposeCamera() { return nullptr; }

private:
  std::string kindName() const final { return "hardware"; }
};

}  // namespace adaptive_bt
