// A Hardware backend for the hardware nodelet's rostests: a kinematic arm, gripper and base
// (no physics), whose calls throw on demand, and which can force the interleaving where the
// nodelet's control thread runs between a goal's hand-over and its acceptance.
#include <ros/ros.h>
#include <sched.h>
#include <std_srvs/Trigger.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <set>
#include <stdexcept>
#include <thread>

#include "adaptive_bt/hardware.h"

namespace adaptive_bt_test_plugins
{
/// A scripted robot (`adaptive_bt_test_plugins/ScriptedHardware`): joints joint1..joint6 and
/// jointGripper, a base that walks at 0.3 m/s. It keeps simulated time, advanced by write().
/// Trajectories interpolate linearly between their points; one whose last point is at 0 s
/// has succeeded as soon as it starts.
///
/// Scripted at run time through the service `scripted_hardware/apply` (std_srvs/Trigger, in
/// the manager's namespace), which reads these parameters and applies them at once:
/// \code
///   scripted_hardware/failing_calls: [write, stopTrajectory]   these calls throw until the next apply
///   scripted_hardware/starve_goal_callbacks: false
/// \endcode
/// `starve_goal_callbacks` forces the hand-over race: startTrajectory(), commandGripper() and
/// navigateTo() (called by the nodelet's goal callbacks with its mutex held) move their thread
/// onto the control thread's CPU in the SCHED_IDLE class and then hold the mutex for 100 ms,
/// so the control thread blocks on it and falls 50 periods behind its wall-clock schedule.
/// When the goal callback releases the mutex, the control thread (a normal task on the same
/// CPU) wakes and preempts it at once — the scheduler always preempts a SCHED_IDLE task for a
/// waking normal one — and runs its backlog of periods back to back before the goal callback
/// gets the CPU again. The goal callback's thread stays pinned and in SCHED_IDLE afterwards, so
/// use it only in a manager of its own.
class ScriptedHardware : public adaptive_bt::Hardware
{
public:
  double controlPeriodS() const override { return kPeriodS; }
  bool isSimulated() const override { return true; }

  void read(adaptive_bt::HardwareState& state) override
  {
    failIfScripted("read");
    state.stamp_s = now_s_;
    state.joint_names = kJointNames;
    state.position_rad.assign(arm_rad_.begin(), arm_rad_.end());
    state.position_rad.push_back(gripper_rad_);
    state.velocity_rad_s.assign(kJointNames.size(), 0.0);
    state.effort_nm.assign(kJointNames.size(), 0.0);
    state.published = true;
    state.estop_engaged = false;
  }

  void write() override
  {
    failIfScripted("write");
    if (starve_goal_callbacks_ && !control_thread_pinned_)
    {
      control_cpu_ = sched_getcpu();
      pinToCpu(control_cpu_);
      control_thread_pinned_ = true;
    }
    now_s_ += kPeriodS;
    advanceArm();
    const double gripper_step_rad = kGripperSpeedRadS * kPeriodS;
    gripper_rad_ += std::clamp(gripper_target_rad_ - gripper_rad_, -gripper_step_rad, gripper_step_rad);
    if (walking_)
    {
      walk_elapsed_s_ = std::min(walk_duration_s_, walk_elapsed_s_ + kPeriodS);
      const double f = walk_elapsed_s_ / walk_duration_s_;
      base_x_m_ = walk_from_x_m_ + f * (walk_to_x_m_ - walk_from_x_m_);
      base_y_m_ = walk_from_y_m_ + f * (walk_to_y_m_ - walk_from_y_m_);
      walking_ = walk_elapsed_s_ < walk_duration_s_;
    }
  }

  std::string startTrajectory(const std::vector<std::string>& joint_names,
                              const std::vector<std::vector<double>>& positions,
                              const std::vector<double>& times_from_start_s) override
  {
    failIfScripted("startTrajectory");
    starveThisGoalCallback();
    if (joint_names.size() != kArmJoints || positions.empty() || positions.size() != times_from_start_s.size())
      return "scripted hardware: need the 6 arm joints and one time per point";
    std::array<size_t, kArmJoints> goal_index {};
    for (size_t j = 0; j < kArmJoints; ++j)
    {
      const auto it = std::find(joint_names.begin(), joint_names.end(), kJointNames[j]);
      if (it == joint_names.end())
        return "scripted hardware: the goal does not name joint '" + kJointNames[j] + "'";
      goal_index[j] = size_t(it - joint_names.begin());
    }
    points_.clear();
    for (size_t p = 0; p < positions.size(); ++p)
    {
      if (positions[p].size() != kArmJoints || !(times_from_start_s[p] >= 0.0))
        return "scripted hardware: point " + std::to_string(p) + " needs 6 positions and a time >= 0";
      Point point;
      for (size_t j = 0; j < kArmJoints; ++j)
        point.q_rad[j] = positions[p][goal_index[j]];
      point.time_s = times_from_start_s[p];
      points_.push_back(point);
    }
    from_rad_ = arm_rad_;
    start_s_ = now_s_;
    status_ = State::RUNNING;
    advanceArm();
    return "";
  }

  void stopTrajectory() override
  {
    failIfScripted("stopTrajectory");
    if (status_ == State::RUNNING)
      status_ = State::CANCELED;
  }

  adaptive_bt::TrajectoryStatus trajectoryStatus() const override
  {
    failIfScripted("trajectoryStatus");
    adaptive_bt::TrajectoryStatus status;
    status.state = status_;
    const double duration_s = points_.empty() ? 0.0 : points_.back().time_s;
    status.progress = duration_s > 0.0 ? std::min(1.0, (now_s_ - start_s_) / duration_s) : 1.0;
    status.peak_effort_nm.assign(kArmJoints, 0.0);
    return status;
  }

  void commandGripper(bool close, double max_effort_nm) override
  {
    failIfScripted("commandGripper");
    starveThisGoalCallback();
    gripper_target_rad_ = close ? 0.0 : kGripperOpenRad;
  }
  bool isGrasping() const override
  {
    failIfScripted("isGrasping");
    return false;
  }
  double gripperPosition() const override
  {
    failIfScripted("gripperPosition");
    return gripper_rad_;
  }

  double navigateTo(double x_m, double y_m, double yaw_rad) override
  {
    failIfScripted("navigateTo");
    starveThisGoalCallback();
    walk_from_x_m_ = base_x_m_;
    walk_from_y_m_ = base_y_m_;
    walk_to_x_m_ = x_m;
    walk_to_y_m_ = y_m;
    walk_duration_s_ = std::hypot(x_m - base_x_m_, y_m - base_y_m_) / kWalkSpeedMS;
    walk_elapsed_s_ = 0.0;
    walking_ = walk_duration_s_ > 0.0;
    return walk_duration_s_;
  }
  void stopNavigation() override
  {
    failIfScripted("stopNavigation");
    walking_ = false;
  }
  bool isNavigating() const override
  {
    failIfScripted("isNavigating");
    return walking_;
  }

  std::vector<adaptive_bt::NamedFrame> frames() const override
  {
    failIfScripted("frames");
    return { { "world", "base", Eigen::Isometry3d(Eigen::Translation3d(base_x_m_, base_y_m_, 0.0)) } };
  }

protected:
  void onInitialize(const adaptive_bt::ParameterMap&, const adaptive_bt::ResourceRegistry&) override
  {
    ros::NodeHandle nh("scripted_hardware");
    apply_service_ = nh.advertiseService("apply", &ScriptedHardware::applyCb, this);
  }

private:
  using State = adaptive_bt::MotionStatus::State;
  static constexpr size_t kArmJoints = 6;
  static constexpr double kPeriodS = 0.002;
  static constexpr double kGripperSpeedRadS = 2.0;
  static constexpr double kGripperOpenRad = -1.0;
  static constexpr double kWalkSpeedMS = 0.3;
  inline static const std::vector<std::string> kJointNames = { "joint1", "joint2", "joint3",      "joint4",
                                                               "joint5", "joint6", "jointGripper" };
  struct Point
  {
    std::array<double, kArmJoints> q_rad {};
    double time_s = 0.0;
  };

  bool applyCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
  {
    ros::NodeHandle nh("scripted_hardware");
    std::vector<std::string> calls;
    nh.param("failing_calls", calls, std::vector<std::string>());
    bool starve = false;
    nh.param("starve_goal_callbacks", starve, false);
    {
      std::lock_guard<std::mutex> lock(script_mutex_);
      failing_calls_ = std::set<std::string>(calls.begin(), calls.end());
    }
    starve_goal_callbacks_ = starve;
    res.success = true;
    res.message = std::to_string(calls.size()) + " failing calls" + (starve ? ", goal callbacks starved" : "");
    return true;
  }

  void failIfScripted(const std::string& call) const
  {
    std::lock_guard<std::mutex> lock(script_mutex_);
    if (failing_calls_.count(call))
      throw std::runtime_error("scripted failure of " + call + "()");
  }

  void advanceArm()
  {
    if (status_ != State::RUNNING)
      return;
    const double t_s = now_s_ - start_s_;
    auto next = std::find_if(points_.begin(), points_.end(), [t_s](const Point& p) { return p.time_s > t_s; });
    if (next == points_.end())
    {
      arm_rad_ = points_.back().q_rad;
      status_ = State::SUCCEEDED;
      return;
    }
    const auto& a = next == points_.begin() ? from_rad_ : std::prev(next)->q_rad;
    const double t0_s = next == points_.begin() ? 0.0 : std::prev(next)->time_s;
    const double f = (t_s - t0_s) / (next->time_s - t0_s);
    for (size_t j = 0; j < kArmJoints; ++j)
      arm_rad_[j] = a[j] + f * (next->q_rad[j] - a[j]);
  }

  static void pinToCpu(int cpu)
  {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    if (sched_setaffinity(0, sizeof(set), &set) != 0)
      throw std::runtime_error("scripted hardware: cannot pin a thread to CPU " + std::to_string(cpu));
  }

  // Called with the nodelet's mutex held, on a goal callback's thread (see the class comment).
  void starveThisGoalCallback()
  {
    if (!starve_goal_callbacks_ || control_cpu_ < 0)
      return;
    pinToCpu(control_cpu_);
    sched_param param {};
    if (sched_setscheduler(0, SCHED_IDLE, &param) != 0)
      throw std::runtime_error("scripted hardware: cannot move a goal callback's thread to SCHED_IDLE");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }

  double now_s_ = 0.0;
  std::array<double, kArmJoints> arm_rad_ { 0.0, 1.0, -1.0, 0.0, 0.0, 0.0 };
  std::array<double, kArmJoints> from_rad_ {};
  std::vector<Point> points_;
  double start_s_ = 0.0;
  State status_ = State::IDLE;
  double gripper_rad_ = kGripperOpenRad;
  double gripper_target_rad_ = kGripperOpenRad;
  double base_x_m_ = 0.0, base_y_m_ = 0.0;
  double walk_from_x_m_ = 0.0, walk_from_y_m_ = 0.0, walk_to_x_m_ = 0.0, walk_to_y_m_ = 0.0;
  double walk_duration_s_ = 0.0, walk_elapsed_s_ = 0.0;
  bool walking_ = false;

  ros::ServiceServer apply_service_;
  mutable std::mutex script_mutex_;  // the service thread writes the script, the nodelet reads it
  std::set<std::string> failing_calls_;
  std::atomic<bool> starve_goal_callbacks_ { false };
  std::atomic<int> control_cpu_ { -1 };
  bool control_thread_pinned_ = false;  // control thread only
};

}  // namespace adaptive_bt_test_plugins

PLUGINLIB_EXPORT_CLASS(adaptive_bt_test_plugins::ScriptedHardware, adaptive_bt::Hardware)
