#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace adaptive_bt
{
/// Joint state with efforts. Every reading carries its timestamp (seconds of the host's clock:
/// simulated time in lockstep, ROS time under ROS) so a condition can tell stale data.
struct JointStateReading
{
  double stamp_s = -1.0;  ///< < 0: nothing received yet
  std::vector<std::string> names;
  std::vector<double> position_rad;
  std::vector<double> velocity_rad_s;
  std::vector<double> effort_nm;

  bool received() const { return stamp_s >= 0.0; }
};

/// Latest joint state of the arm. Threading: read on the tick thread; latest() never blocks
/// and returns a reading that stays valid until the next root tick.
class JointStateSource
{
public:
  virtual ~JointStateSource() = default;
  virtual const JointStateReading& latest() const = 0;
};

/// What is measured about the manipulated device: the handle's rotation (unwrapped, rad,
/// positive in the closing direction) for a valve, the stroke and latch for a button.
struct DeviceReading
{
  double stamp_s = -1.0;
  double rotation_rad = 0.0;
  double stroke_m = 0.0;
  bool engaged = false;  ///< button latched down
  bool received() const { return stamp_s >= 0.0; }
};

/// Latest device measurement (perception, or joint angles while grasped). Same threading
/// contract as JointStateSource.
class DeviceStateSource
{
public:
  virtual ~DeviceStateSource() = default;
  virtual DeviceReading latest() const = 0;
};

/// State of an asynchronous arm motion.
struct MotionStatus
{
  enum class State
  {
    IDLE,
    RUNNING,
    SUCCEEDED,
    FAILED,  ///< the arm stopped it (overload, lost heartbeat...); see `message`
    CANCELED,
  };
  State state = State::IDLE;
  double progress = 0.0;  ///< 0..1
  std::string message;
};

/// Joint-space arm motion: start, poll, cancel (never blocks). In lockstep it drives the
/// simulator's trajectory executor; under ROS, the arm action of the hardware nodelet.
/// Threading: tick thread.
class ArmMotion
{
public:
  virtual ~ArmMotion() = default;
  virtual const std::vector<std::string>& jointNames() const = 0;
  virtual std::vector<double> currentPositions() const = 0;
  /// Position limits of joint `index` (rad).
  virtual std::pair<double, double> jointLimits(size_t index) const = 0;
  /// Starts moving through `positions` (one vector per waypoint, in jointNames() order) at
  /// `times_from_start_s`; "" when accepted, else why not.
  virtual std::string start(const std::vector<std::vector<double>>& positions,
                            const std::vector<double>& times_from_start_s) = 0;
  virtual MotionStatus status() const = 0;
  /// Stops the arm where it is.
  virtual void cancel() = 0;
};

/// The legged base: walk to a planar pose in the world, poll, cancel (never blocks). In
/// lockstep it drives the simulator's compliant base; under ROS, the base action of the
/// hardware nodelet. Threading: tick thread.
class BaseMotion
{
public:
  virtual ~BaseMotion() = default;
  /// Starts walking to (x, y, yaw) in the world frame; "" when accepted, else why not.
  virtual std::string start(double x_m, double y_m, double yaw_rad) = 0;
  /// RUNNING while walking; SUCCEEDED on arrival; CANCELED after cancel().
  virtual MotionStatus status() const = 0;
  /// Stops the base where it is.
  virtual void cancel() = 0;
};

/// The gripper: close (grasping what is between the jaws) or open, with a torque limit.
/// Threading: tick thread; never blocks.
class GripperControl
{
public:
  virtual ~GripperControl() = default;
  /// Sends the command (a newer one replaces the one under way); "" when it was sent, else why
  /// not (under ROS: the gripper action is not connected), as ArmMotion::start() reports.
  virtual std::string command(bool close, double max_effort_nm) = 0;
  /// Why the last command sent failed after it was sent (the hardware aborted or rejected it,
  /// with its words); "" while it runs, once it succeeded, and where commands cannot fail.
  virtual std::string lastCommandFailure() const { return {}; }
  virtual bool isGrasping() const = 0;
  /// Jaw joint angle (rad; more negative = more open).
  virtual double position() const = 0;
};

/// Named joint-effort snapshots that strategies take at defined moments ("pre_lift",
/// "post_lift") and estimators read (the object's weight from the effort change when lifting).
/// Threading: tick thread only.
class EffortSnapshots
{
public:
  void record(const std::string& name, double stamp_s, std::vector<double> effort_nm)
  {
    snapshots_[name] = { stamp_s, std::move(effort_nm) };
  }
  const std::vector<double>* find(const std::string& name) const
  {
    auto it = snapshots_.find(name);
    return it == snapshots_.end() ? nullptr : &it->second.effort_nm;
  }
  void clear() { snapshots_.clear(); }

private:
  struct Snapshot
  {
    double stamp_s;
    std::vector<double> effort_nm;
  };
  std::map<std::string, Snapshot> snapshots_;
};

}  // namespace adaptive_bt
