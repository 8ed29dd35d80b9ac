// The hardware nodelet: runs a Hardware backend (the simulator, or a real driver) at its
// control rate on its own thread, publishes joint states, tf and (when simulated) /clock, and
// serves the arm, gripper and base actions; with a camera, images on request.
//
// Parameters (private; hardware_parameters.h reads them, and refuses a wrong or unknown one):
//   hardware: adaptive_bt/SimHardware   lookup name of the Hardware plugin
//   scene: PATH                         SimHardware's scene YAML
//   seed: N                             SimHardware: overrides the scene's seed
//   real_time_factor: 1.0               simulated seconds per wall second
//   tf_rate_hz: 100                     at most 100
//   heartbeat_timeout_s: 0.5            the arm stops when the executor's heartbeat
//   require_heartbeat: true             (std_msgs/Empty on `heartbeat`) stops arriving
//   arm_thread_priority: 0              the arm's callback thread: 0 default, 1-99 SCHED_FIFO
// Fault latch (private): `~fault` (adaptive_bt/HardwareFault, latched) and `~reset`
// (std_srvs/Trigger); see docs/sim.md. With SimHardware, `~damage_events` (std_msgs/UInt32,
// latched): the simulator's damage events so far, for tests that must see none.
// Direct stop: `arm/stop` (adaptive_bt/ArmStop, from the executor beside the arm action's
// cancel) stops the motion of an arm goal sent before the stop's stamp at once; each one is
// answered on `~arm_stops` (adaptive_bt/ArmStopApplied) after the stop took effect.
// Camera (when the hardware has one): `camera/capture` (std_srvs/Trigger) asks for the next
// frame; it goes out on `camera/image_raw` (mono8) and `camera/camera_info`. Images are taken on
// request only (perception asks for one when a strategy asks perception), never streamed.
//
// Threading: the control loop owns the hardware; action, heartbeat and reset callbacks
// (manager threads) call into it and hand it goals under `mutex_`, so the backend is never
// called twice at once (hardware.h states the contract). Goal handles are never touched with
// `mutex_` held, not even compared: every ServerGoalHandle method (operator== and getGoalID()
// included) takes actionlib's server lock, and actionlib takes that lock in the threads that
// call our callbacks, so holding `mutex_` while waiting for it risks a lock-order deadlock.
// Goals are therefore named by their id inside the lock, and what the handles get is collected
// in an Outbox and sent after the lock is released.
// The camera: the control thread exposes (Hardware::exposeCamera(), under `mutex_`) and hands
// the exposure to the camera thread, which develops it (renders, for the simulator) and
// publishes it without `mutex_`: drawing a frame takes longer than a control period. The
// camera thread takes only `camera_mutex_`, and nothing holds `camera_mutex_` while taking
// `mutex_`.
#include <actionlib/server/action_server.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Empty.h>
#include <std_msgs/UInt32.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <pluginlib/class_list_macros.hpp>
#include <pluginlib/class_loader.hpp>
#include <thread>

#include "adaptive_bt/ArmStop.h"
#include "adaptive_bt/ArmStopApplied.h"
#include "adaptive_bt/ExecuteJointTrajectoryAction.h"
#include "adaptive_bt/GripperCommandAction.h"
#include "adaptive_bt/HardwareFault.h"
#include "adaptive_bt/NavigateBaseAction.h"
#include "adaptive_bt/nodelets/callback_thread.h"
#include "backend_error.h"
#include "goal_slot.h"
#include "hardware_parameters.h"
#include "sim_hardware.h"

namespace adaptive_bt::nodelets
{
namespace
{
// What a refused or cancelled goal's result says: only the arm's result has an error code and
// string; the gripper's and the base's carry the reason in the goal status text alone.
void describeEnding(adaptive_bt::ExecuteJointTrajectoryResult& result, int32_t code, const std::string& text)
{
  result.error_code = code;
  result.error_string = text;
}
void describeEnding(adaptive_bt::GripperCommandResult&, int32_t, const std::string&) {}
void describeEnding(adaptive_bt::NavigateBaseResult&, int32_t, const std::string&) {}

template <class Result>
Result endingResult(int32_t code, const std::string& text)
{
  Result result;
  describeEnding(result, code, text);
  return result;
}

/// CLOCK_MONOTONIC in ns (libstdc++'s steady_clock): comparable with the executor's stamps,
/// also across processes on one machine.
uint64_t monotonicNs()
{
  return uint64_t(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
          .count());
}
}  // namespace

class HardwareNodelet : public nodelet::Nodelet
{
public:
  ~HardwareNodelet() override
  {
    // First: no arm callback may run while the rest goes (the arm action and the stop are
    // destroyed before the thread's queue, by member order).
    if (arm_callbacks_)
      arm_callbacks_->stop();
    running_ = false;
    if (thread_.joinable())
      thread_.join();
    {
      std::lock_guard<std::mutex> lock(camera_mutex_);
      camera_running_ = false;
    }
    camera_cv_.notify_all();
    if (camera_thread_.joinable())
      camera_thread_.join();
  }

private:
  using TrajectoryServer = actionlib::ActionServer<adaptive_bt::ExecuteJointTrajectoryAction>;
  using GripperServer = actionlib::ActionServer<adaptive_bt::GripperCommandAction>;
  using NavigateServer = actionlib::ActionServer<adaptive_bt::NavigateBaseAction>;
  using TrajectoryResult = adaptive_bt::ExecuteJointTrajectoryResult;
  using GripperResult = adaptive_bt::GripperCommandResult;
  using NavigateResult = adaptive_bt::NavigateBaseResult;
  using TrajectorySlot = GoalSlot<TrajectoryServer::GoalHandle, TrajectoryResult>;
  using GripperSlot = GoalSlot<GripperServer::GoalHandle, GripperResult>;
  using NavigationSlot = GoalSlot<NavigateServer::GoalHandle, NavigateResult>;

  /// What goal handles get: collected with `mutex_` held, sent after it is released.
  struct Outbox
  {
    std::vector<TrajectorySlot::Completion> trajectory;
    std::vector<GripperSlot::Completion> gripper;
    std::vector<NavigationSlot::Completion> navigation;
    std::optional<TrajectoryServer::GoalHandle> feedback_goal;
    adaptive_bt::ExecuteJointTrajectoryFeedback feedback;

    void add(std::optional<TrajectorySlot::Completion> c)
    {
      if (c)
        trajectory.push_back(std::move(*c));
    }
    void add(std::optional<GripperSlot::Completion> c)
    {
      if (c)
        gripper.push_back(std::move(*c));
    }
    void add(std::optional<NavigationSlot::Completion> c)
    {
      if (c)
        navigation.push_back(std::move(*c));
    }
    void send()
    {
      for (auto& c : trajectory)
        c.send();
      for (auto& c : gripper)
        c.send();
      for (auto& c : navigation)
        c.send();
      if (feedback_goal)
        feedback_goal->publishFeedback(feedback);
      *this = Outbox();
    }
  };

  /// A latched backend failure: goals are rejected until ~reset clears it.
  struct Fault
  {
    std::string call;
    std::string message;
    ros::Time stamp;
    bool commands_halted = false;  // write() is no longer called
  };

  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    HardwareParameters parameters;
    try
    {
      parameters = readHardwareParameters(pnh);
    }
    catch (const std::exception& ex)
    {
      NODELET_FATAL("hardware nodelet '%s': cannot start: %s", getName().c_str(), ex.what());
      return;
    }
    const std::string type = parameters.hardware;
    real_time_factor_ = parameters.real_time_factor;
    tf_rate_hz_ = parameters.tf_rate_hz;
    heartbeat_timeout_s_ = parameters.heartbeat_timeout_s;
    require_heartbeat_ = parameters.require_heartbeat;
    const int arm_thread_priority = parameters.arm_thread_priority;
    ParameterMap params;
    if (parameters.scene)
      params.set("scene", *parameters.scene);
    if (parameters.seed)
      params.set("seed", std::to_string(*parameters.seed));
    for (const auto& [name, value] : parameters.driver)
      params.set(name, value);
    try
    {
      if (type == "adaptive_bt/SimHardware")
      {
        auto sim_hardware = std::make_shared<SimHardware>();
        sim_hardware_ = sim_hardware.get();
        hw_ = sim_hardware;
      }
      else
      {
        loader_ = std::make_unique<pluginlib::ClassLoader<Hardware>>("adaptive_bt", "adaptive_bt::Hardware");
        hw_ = loader_->createSharedInstance(type);
      }
      hw_->initialize(getName(), type, params, ResourceRegistry());
      period_s_ = hw_->controlPeriodS();
      simulated_ = hw_->isSimulated();
    }
    catch (const std::exception& ex)
    {
      NODELET_FATAL("hardware nodelet '%s': cannot start: hardware '%s': %s", getName().c_str(), type.c_str(),
                    ex.what());
      hw_.reset();
      return;
    }
    if (!(period_s_ > 0.0))
    {
      NODELET_FATAL(
          "hardware nodelet '%s': cannot start: hardware '%s' has a control period of %g s; it must be "
          "positive",
          getName().c_str(), type.c_str(), period_s_);
      hw_.reset();
      return;
    }

    // Before any callback can reach the hardware: a camera that cannot be used stops the start.
    if (!startCamera(nh, type))
    {
      hw_.reset();
      return;
    }
    joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
    if (simulated_)
      clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    fault_pub_ = pnh.advertise<adaptive_bt::HardwareFault>("fault", 1, true);
    if (sim_hardware_)
      damage_pub_ = pnh.advertise<std_msgs::UInt32>("damage_events", 1, true);
    reset_service_ = pnh.advertiseService("reset", &HardwareNodelet::resetCb, this);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      publishFaultLocked();
    }
    heartbeat_sub_ = nh.subscribe("heartbeat", 10, &HardwareNodelet::heartbeatCb, this);
    arm_stops_pub_ = pnh.advertise<adaptive_bt::ArmStopApplied>("arm_stops", 100);
    // The direct stop and the arm action on a thread of their own (callback_thread.h: one
    // wake-up from the executor's publish instead of the manager's two), in arrival order: in
    // one manager the executor's stop and the cancel it sends right after arrive in that order.
    arm_callbacks_ = std::make_unique<CallbackThread>("hardware_arm");
    ros::NodeHandle arm_nh = arm_callbacks_->handle(nh);
    arm_stop_sub_ =
        arm_nh.subscribe("arm/stop", 10, &HardwareNodelet::armStopCb, this, ros::TransportHints().tcpNoDelay());
    trajectory_server_ = std::make_unique<TrajectoryServer>(
        arm_nh, "arm/execute_trajectory", [this](TrajectoryServer::GoalHandle gh) { trajectoryGoalCb(gh); },
        [this](TrajectoryServer::GoalHandle gh) { trajectoryCancelCb(gh); }, false);
    gripper_server_ = std::make_unique<GripperServer>(
        nh, "gripper/command", [this](GripperServer::GoalHandle gh) { gripperGoalCb(gh); },
        [this](GripperServer::GoalHandle gh) { gripperCancelCb(gh); }, false);
    navigate_server_ = std::make_unique<NavigateServer>(
        nh, "base/navigate", [this](NavigateServer::GoalHandle gh) { navigateGoalCb(gh); },
        [this](NavigateServer::GoalHandle gh) { navigateCancelCb(gh); }, false);
    trajectory_server_->start();
    const std::string refused = arm_callbacks_->start(arm_thread_priority);
    if (!refused.empty())
      NODELET_WARN("hardware nodelet: ~arm_thread_priority: %s", refused.c_str());
    gripper_server_->start();
    navigate_server_->start();
    last_heartbeat_ = std::chrono::steady_clock::now();
    running_ = true;
    thread_ = std::thread([this] { loop(); });
    NODELET_INFO("hardware nodelet: %s at %.0f Hz, real-time factor %.2f", type.c_str(), 1.0 / period_s_,
                 real_time_factor_);
  }

  void heartbeatCb(const std_msgs::Empty::ConstPtr&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_heartbeat_ = std::chrono::steady_clock::now();
  }

  //------------------------------------------------------------------ goals, all actions
  /// The goal callbacks' common path. `start` runs with `mutex_` held and no fault latched: it
  /// gives the goal to the backend and returns "" or why the backend refuses it. The goal is
  /// then handed over to the control thread and accepted — in that order, and the outcome the
  /// control thread decides in between is sent here (see GoalSlot) — or rejected with the
  /// refusal or the fault.
  template <class Handle, class Slot>
  void startGoal(Handle& gh, Slot& slot, const std::function<std::string()>& start)
  {
    using Result = typename Slot::ResultType;
    static const std::string kReplaced = "replaced by a newer goal";
    const std::string id = gh.getGoalID().id;
    Outbox outbox;
    std::string refusal;
    int32_t refusal_code = TrajectoryResult::INVALID_GOAL;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (fault_)
      {
        refusal = faultReasonLocked();
        refusal_code = TrajectoryResult::HARDWARE_FAULT;
      }
      else
        try
        {
          refusal = start();
          if (refusal.empty())
            outbox.add(slot.handOver(gh, id, endingResult<Result>(TrajectoryResult::PREEMPTED, kReplaced), kReplaced));
        }
        catch (const BackendError& error)
        {
          latchFaultLocked(error, outbox);
          refusal = faultReasonLocked();
          refusal_code = TrajectoryResult::HARDWARE_FAULT;
        }
    }
    outbox.send();
    if (!refusal.empty())
    {
      gh.setRejected(endingResult<Result>(refusal_code, refusal), refusal);
      return;
    }
    gh.setAccepted();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      outbox.add(slot.accept(id));
    }
    outbox.send();
  }

  /// The cancel callbacks' common path: for the active goal, `stop` (if any) stops what it
  /// moves and the goal ends CANCELED with `stopped_text`; if stopping throws, the fault latch
  /// aborts the goal instead. A goal the slot does not hold has not run (or has just ended).
  template <class Handle, class Slot>
  void cancelGoal(Handle& gh, Slot& slot, const std::function<void()>& stop, const std::string& stopped_text)
  {
    using Result = typename Slot::ResultType;
    const std::string id = gh.getGoalID().id;
    Outbox outbox;
    bool held = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      held = slot.holds(id);
      if (slot.isActive(id))
        try
        {
          if (stop)
            stop();
          outbox.add(slot.finish(GoalOutcome::CANCELED, endingResult<Result>(TrajectoryResult::PREEMPTED, stopped_text),
                                 stopped_text));
        }
        catch (const BackendError& error)
        {
          latchFaultLocked(error, outbox);
        }
    }
    outbox.send();
    if (!held)
    {
      const std::string text = "cancelled before it ran";
      gh.setCanceled(endingResult<Result>(TrajectoryResult::PREEMPTED, text), text);
    }
  }

  void trajectoryGoalCb(TrajectoryServer::GoalHandle gh)
  {
    const auto goal = gh.getGoal();
    const ros::Time sent = gh.getGoalID().stamp;  // read before taking mutex_ (actionlib's lock)
    std::vector<std::vector<double>> positions;
    std::vector<double> times;
    for (const auto& p : goal->points)
    {
      positions.push_back(p.positions);
      times.push_back(p.time_from_start.toSec());
    }
    startGoal(gh, trajectory_,
              [&]
              {
                std::string refusal = callBackend(
                    "startTrajectory()", [&] { return hw_->startTrajectory(goal->joint_names, positions, times); });
                if (refusal.empty())
                {
                  feedback_countdown_ = 0;
                  trajectory_goal_sent_ = sent;
                }
                return refusal;
              });
  }

  void trajectoryCancelCb(TrajectoryServer::GoalHandle gh)
  {
    cancelGoal(
        gh, trajectory_,
        [this]
        {
          callBackend("stopTrajectory()", [this] { hw_->stopTrajectory(); });
          last_cancel_stop_ns_ = monotonicNs();
        },
        "cancelled: the arm stopped");
  }

  /// arm/stop, the executor's direct stop, on the nodelet's callback queue (a manager thread).
  /// It stops the motion here, under `mutex_`, rather than leaving it to the control thread's
  /// next period: the control thread holds `mutex_` only while it steps the backend (never
  /// while it sleeps), so the stop waits at most for one step in progress, and the control
  /// thread waits at most for the stop itself. The stop has taken effect when stopTrajectory()
  /// has returned: from then on write() holds the arm where it is. The goal ends PREEMPTED; the
  /// executor's cancel that follows finds it ended (actionlib then calls no cancel callback).
  /// Only a goal sent before the stop is stopped: a newer one (the next attempt's motion, which
  /// over TCPROS may overtake the stop) is left alone; a stop in the same ROS-time instant as its
  /// goal is left to the cancel.
  void armStopCb(const adaptive_bt::ArmStop::ConstPtr& stop)
  {
    static const std::string kStopped = "stopped: the executor's direct stop";
    Outbox outbox;
    adaptive_bt::ArmStopAppliedPtr applied(new adaptive_bt::ArmStopApplied);
    applied->received_ns = monotonicNs();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      applied->locked_ns = monotonicNs();
      if (!fault_ && trajectory_.hasActive() && trajectory_goal_sent_ < stop->header.stamp)
        try
        {
          callBackend("stopTrajectory()", [this] { hw_->stopTrajectory(); });
          applied->stopped_ns = monotonicNs();
          applied->stopped_by = adaptive_bt::ArmStopApplied::DIRECT;
          outbox.add(trajectory_.finish(
              GoalOutcome::CANCELED, endingResult<TrajectoryResult>(TrajectoryResult::PREEMPTED, kStopped), kStopped));
        }
        catch (const BackendError& error)
        {
          latchFaultLocked(error, outbox);
        }
      else if (stop->reading_arrival_ns > 0 && last_cancel_stop_ns_ >= stop->reading_arrival_ns)
      {
        applied->stopped_ns = last_cancel_stop_ns_;
        applied->stopped_by = adaptive_bt::ArmStopApplied::CANCEL;
      }
    }
    outbox.send();
    // After the stop, off its path: the answer, for tracing (bench_reaction).
    applied->stop = *stop;
    arm_stops_pub_.publish(applied);
  }

  void gripperGoalCb(GripperServer::GoalHandle gh)
  {
    const auto goal = gh.getGoal();
    if (!std::isfinite(goal->max_effort) || goal->max_effort < 0.0)
    {
      gh.setRejected(GripperResult(), "max_effort must be a non-negative number");
      return;
    }
    startGoal(gh, gripper_,
              [&]
              {
                callBackend("commandGripper()", [&] { hw_->commandGripper(goal->close, goal->max_effort); });
                gripper_last_position_ = callBackend("gripperPosition()", [&] { return hw_->gripperPosition(); });
                gripper_still_steps_ = 0;
                return std::string();
              });
  }

  void gripperCancelCb(GripperServer::GoalHandle gh)
  {
    cancelGoal(gh, gripper_, nullptr,
               "cancelled: the gripper still finishes its last command (Hardware has no gripper stop)");
  }

  void navigateGoalCb(NavigateServer::GoalHandle gh)
  {
    const auto goal = gh.getGoal();
    if (!std::isfinite(goal->x) || !std::isfinite(goal->y) || !std::isfinite(goal->yaw))
    {
      gh.setRejected(NavigateResult(), "the goal is not a finite pose: x, y and yaw must be numbers");
      return;
    }
    startGoal(gh, navigation_,
              [&]
              {
                navigation_duration_s_ =
                    callBackend("navigateTo()", [&] { return hw_->navigateTo(goal->x, goal->y, goal->yaw); });
                return std::string();
              });
  }

  void navigateCancelCb(NavigateServer::GoalHandle gh)
  {
    cancelGoal(
        gh, navigation_, [this] { callBackend("stopNavigation()", [this] { hw_->stopNavigation(); }); },
        "cancelled: the base stopped");
  }

  //--------------------------------------------------------------------------- fault latch
  /// Latches `error`: stops the arm and the base, aborts every goal with the message and
  /// publishes the fault. "Stopped" means stopTrajectory() and stopNavigation() returned, and
  /// write() keeps the backend holding still; when write() itself or a stop threw, the nodelet
  /// cannot make the backend hold, so it stops calling write() (no command reaches it any more).
  void latchFaultLocked(const BackendError& error, Outbox& outbox)
  {
    if (fault_)
      return;  // the first failure is the cause; what follows is logged where it happens
    Fault fault;
    fault.call = error.call();
    fault.stamp = ros::Time::now();
    fault.commands_halted = error.call() == "write()";
    fault.message = error.call() + " threw: " + error.what();
    const auto try_to_stop = [&](const char* call, void (Hardware::*stop)())
    {
      if (error.call() == call)
      {
        fault.commands_halted = true;  // it has just failed; the cause already says how
        return;
      }
      try
      {
        callBackend(call, [&] { (*hw_.*stop)(); });
      }
      catch (const BackendError& stop_error)
      {
        fault.commands_halted = true;
        fault.message += std::string("; then ") + stop_error.call() + " threw: " + stop_error.what();
      }
    };
    try_to_stop("stopTrajectory()", &Hardware::stopTrajectory);
    try_to_stop("stopNavigation()", &Hardware::stopNavigation);
    fault.message += fault.commands_halted ? "; write() is no longer called" : "; the arm and the base stopped";
    fault_ = fault;

    const std::string text = "hardware fault: " + fault.message;
    TrajectoryResult trajectory;
    trajectory.error_code = TrajectoryResult::HARDWARE_FAULT;
    trajectory.error_string = text;
    outbox.add(trajectory_.finish(GoalOutcome::ABORTED, trajectory, text));
    outbox.add(gripper_.finish(GoalOutcome::ABORTED, GripperResult(), text));
    outbox.add(navigation_.finish(GoalOutcome::ABORTED, NavigateResult(), text));
    NODELET_ERROR("hardware nodelet: %s; new goals are rejected until %s is called", text.c_str(),
                  reset_service_.getService().c_str());
    publishFaultLocked();
  }

  std::string faultReasonLocked() const
  {
    return "hardware fault latched at " + std::to_string(fault_->stamp.toSec()) + " s: " + fault_->message + "; call " +
           reset_service_.getService() + " (std_srvs/Trigger) to clear it";
  }

  /// Published with `mutex_` held so the latched topic's messages come in the latch's order
  /// (publish() only queues the message).
  void publishFaultLocked()
  {
    adaptive_bt::HardwareFaultPtr msg(new adaptive_bt::HardwareFault);
    msg->active = fault_.has_value();
    if (fault_)
    {
      msg->call = fault_->call;
      msg->message = fault_->message;
      msg->stamp = fault_->stamp;
      msg->commands_halted = fault_->commands_halted;
    }
    else
      msg->stamp = ros::Time::now();
    fault_pub_.publish(msg);
  }

  /// ~reset: clears the fault when the backend reads and stops without throwing again; a
  /// backend that still throws latches the fault again (here, or in the next control period).
  bool resetCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
  {
    Outbox outbox;  // stays empty: no goal runs while a fault is latched
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!fault_)
      {
        res.success = true;
        res.message = "no fault is latched";
        return true;
      }
      const std::string cleared = fault_->message;
      fault_.reset();
      try
      {
        HardwareState probe;
        callBackend("read()", [&] { hw_->read(probe); });
        callBackend("stopTrajectory()", [&] { hw_->stopTrajectory(); });
        callBackend("stopNavigation()", [&] { hw_->stopNavigation(); });
        publishFaultLocked();
        res.success = true;
        res.message = "cleared the fault: " + cleared;
        NODELET_WARN("hardware nodelet: %s", res.message.c_str());
      }
      catch (const BackendError& error)
      {
        latchFaultLocked(error, outbox);
        res.success = false;
        res.message = "the backend still fails, so the fault stays latched: " + fault_->message;
      }
    }
    outbox.send();
    return true;
  }

  //------------------------------------------------------------------------------- camera
  /// Advertises the camera's topics and service, broadcasts its mount, starts the camera
  /// thread. False (after a fatal message) when the hardware's camera cannot be used.
  bool startCamera(ros::NodeHandle& nh, const std::string& type)
  {
    try
    {
      has_camera_ = callBackend("hasCamera()", [&] { return hw_->hasCamera(); });
      if (!has_camera_)
        return true;
      camera_ = callBackend("cameraCalibration()", [&] { return hw_->cameraCalibration(); });
    }
    catch (const BackendError& error)
    {
      NODELET_FATAL("hardware nodelet '%s': cannot start: hardware '%s': %s threw: %s", getName().c_str(), type.c_str(),
                    error.call().c_str(), error.what());
      return false;
    }
    if (camera_.width_px <= 0 || camera_.height_px <= 0 || !(camera_.fx_px > 0.0) || !(camera_.fy_px > 0.0) ||
        !(camera_.max_rate_hz > 0.0) || camera_.optical_frame.empty() || camera_.body_frame.empty() ||
        camera_.parent_frame.empty())
    {
      NODELET_FATAL(
          "hardware nodelet '%s': cannot start: hardware '%s' gives a camera of %d x %d px, fx %g, fy %g px, at "
          "most %g Hz, "
          "frames '%s' -> '%s' -> '%s'; expected a positive size, focal lengths and rate and three frame "
          "names",
          getName().c_str(), type.c_str(), camera_.width_px, camera_.height_px, camera_.fx_px, camera_.fy_px,
          camera_.max_rate_hz, camera_.parent_frame.c_str(), camera_.body_frame.c_str(), camera_.optical_frame.c_str());
      return false;
    }
    // The mount does not move on its link: static transforms, sent once (latched).
    std::vector<geometry_msgs::TransformStamped> mount = { tf2::eigenToTransform(camera_.parent_T_body),
                                                           tf2::eigenToTransform(camera_.body_T_optical) };
    mount[0].header.frame_id = camera_.parent_frame;
    mount[0].child_frame_id = camera_.body_frame;
    mount[1].header.frame_id = camera_.body_frame;
    mount[1].child_frame_id = camera_.optical_frame;
    for (auto& t : mount)
      t.header.stamp = ros::Time::now();
    static_broadcaster_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
    static_broadcaster_->sendTransform(mount);
    image_pub_ = nh.advertise<sensor_msgs::Image>("camera/image_raw", 2);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 2);
    capture_service_ = nh.advertiseService("camera/capture", &HardwareNodelet::captureCb, this);
    camera_running_ = true;
    camera_thread_ = std::thread([this] { cameraLoop(); });
    NODELET_INFO("hardware nodelet: camera %d x %d px at up to %.0f Hz in '%s', on request (%s)", camera_.width_px,
                 camera_.height_px, camera_.max_rate_hz, camera_.optical_frame.c_str(),
                 capture_service_.getService().c_str());
    return true;
  }

  /// camera/capture: the next frame, at the first multiple of 1 / max_rate_hz at or after the
  /// hardware's time now, goes out on camera/image_raw. Requests before that frame share it.
  bool captureCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!capture_pending_)
    {
      // 1e-9: a request exactly on a frame takes that frame, despite rounding.
      capture_frame_s_ = std::ceil(last_stamp_s_ * camera_.max_rate_hz - 1e-9) / camera_.max_rate_hz;
      capture_pending_ = true;
    }
    res.success = true;
    res.message =
        "the frame exposed at " + std::to_string(capture_frame_s_) + " s goes out on " + image_pub_.getTopic();
    return true;
  }

  /// In a control period after read(): exposes the requested frame once its time has come and
  /// hands it to the camera thread. A camera failure loses the image, and only the image.
  void exposeIfDueLocked(const HardwareState& state)
  {
    if (state.stamp_s >= 0.0)
      last_stamp_s_ = state.stamp_s;
    if (!capture_pending_ || last_stamp_s_ + 1e-9 < capture_frame_s_)
      return;
    capture_pending_ = false;
    std::unique_ptr<CameraExposure> exposure;
    try
    {
      exposure = callBackend("exposeCamera()", [&] { return hw_->exposeCamera(); });
    }
    catch (const BackendError& error)
    {
      NODELET_ERROR("hardware nodelet: the camera lost the frame of %.6f s: exposeCamera() threw: %s", capture_frame_s_,
                    error.what());
      return;
    }
    if (!exposure)
    {
      NODELET_ERROR("hardware nodelet: the camera lost the frame of %.6f s: exposeCamera() returned nothing",
                    capture_frame_s_);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(camera_mutex_);
      // Requests share a pending frame, so more than one waiting exposure means the camera
      // thread has fallen behind by whole frames: the oldest is the least useful.
      while (exposures_.size() >= 2)
      {
        NODELET_WARN("hardware nodelet: the camera thread is behind; dropping the frame of %.6f s",
                     exposures_.front()->stampS());
        exposures_.pop_front();
      }
      exposures_.push_back(std::move(exposure));
    }
    camera_cv_.notify_one();
  }

  void cameraLoop()
  {
    while (true)
    {
      std::unique_ptr<CameraExposure> exposure;
      {
        std::unique_lock<std::mutex> lock(camera_mutex_);
        camera_cv_.wait(lock, [this] { return !camera_running_ || !exposures_.empty(); });
        if (!camera_running_)
          return;
        exposure = std::move(exposures_.front());
        exposures_.pop_front();
      }
      const double stamp_s = exposure->stampS();
      try
      {
        publishImage(exposure->develop());
      }
      catch (const std::exception& ex)
      {
        NODELET_ERROR("hardware nodelet: the camera lost the frame of %.6f s: develop() threw: %s", stamp_s, ex.what());
      }
    }
  }

  /// Publishes the image and its camera_info, both as shared pointers never touched again
  /// (zero-copy inside the manager); the pixels are moved, not copied, into the message.
  void publishImage(CameraImage image)
  {
    if (image.width_px != camera_.width_px || image.height_px != camera_.height_px ||
        image.pixels.size() != size_t(image.width_px) * size_t(image.height_px))
      throw std::runtime_error("the image is " + std::to_string(image.width_px) + " x " +
                               std::to_string(image.height_px) + " px with " + std::to_string(image.pixels.size()) +
                               " bytes; the camera's calibration is " + std::to_string(camera_.width_px) + " x " +
                               std::to_string(camera_.height_px) + " px, one byte each");
    std_msgs::Header header;
    header.stamp = ros::Time(std::max(0.0, image.stamp_s));
    header.frame_id = camera_.optical_frame;

    sensor_msgs::CameraInfoPtr info(new sensor_msgs::CameraInfo);
    info->header = header;
    info->width = uint32_t(camera_.width_px);
    info->height = uint32_t(camera_.height_px);
    info->distortion_model = "plumb_bob";
    info->D.assign(5, 0.0);
    // CameraInfo puts pixel centres at integers; ours are at +0.5 (hardware.h).
    const double cx = camera_.cx_px - 0.5, cy = camera_.cy_px - 0.5;
    info->K = { camera_.fx_px, 0.0, cx, 0.0, camera_.fy_px, cy, 0.0, 0.0, 1.0 };
    info->R = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
    info->P = { camera_.fx_px, 0.0, cx, 0.0, 0.0, camera_.fy_px, cy, 0.0, 0.0, 0.0, 1.0, 0.0 };

    sensor_msgs::ImagePtr msg(new sensor_msgs::Image);
    msg->header = header;
    msg->width = uint32_t(image.width_px);
    msg->height = uint32_t(image.height_px);
    msg->encoding = "mono8";
    msg->is_bigendian = 0;
    msg->step = uint32_t(image.width_px);
    msg->data.swap(image.pixels);
    // camera_info first: a subscriber that pairs them by stamp finds it when the image comes.
    info_pub_.publish(info);
    image_pub_.publish(msg);
  }

  //------------------------------------------------------------------------- control loop
  void loop()
  {
    const auto wall_start = std::chrono::steady_clock::now();
    const int tf_every = std::max(1, int(std::lround(1.0 / (tf_rate_hz_ * period_s_))));
    const auto period =
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(period_s_));
    uint64_t step = 0;
    HardwareState state;
    while (running_ && ros::ok())
    {
      Outbox outbox;
      std::vector<NamedFrame> frames;
      bool have_reading = false;
      bool commands_halted = false;
      int damage_events = published_damage_events_;
      try
      {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          const bool frames_due = step % uint64_t(tf_every) == 0;
          try
          {
            if (fault_)
              faultedStepLocked(state, have_reading, frames_due, frames);
            else
              controlStepLocked(state, have_reading, frames_due, frames, outbox);
          }
          catch (const BackendError& error)
          {
            latchFaultLocked(error, outbox);
          }
          catch (const std::exception& ex)
          {
            latchFaultLocked(BackendError("the control loop", ex.what()), outbox);
          }
          commands_halted = fault_ && fault_->commands_halted;
          if (sim_hardware_)
            damage_events = sim_hardware_->simulator().damageEvents();
        }
        outbox.send();
        if (have_reading)
          publish(state, frames);
        if (damage_events != published_damage_events_)
        {
          published_damage_events_ = damage_events;
          std_msgs::UInt32Ptr msg(new std_msgs::UInt32);
          msg->data = uint32_t(damage_events);
          damage_pub_.publish(msg);
        }
      }
      catch (const std::exception& ex)
      {
        NODELET_ERROR_THROTTLE(1.0, "hardware nodelet: control loop: %s", ex.what());
      }
      ++step;
      // Pace simulated time against the wall clock; a real backend paces itself in write(),
      // so without write() the loop sleeps a period instead of spinning.
      if (simulated_)
        std::this_thread::sleep_until(wall_start +
                                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                          std::chrono::duration<double>(step * period_s_ / real_time_factor_)));
      else if (commands_halted)
        std::this_thread::sleep_for(period);
    }
  }

  /// One control period without a fault; a backend exception propagates as a BackendError.
  void controlStepLocked(HardwareState& state, bool& have_reading, bool frames_due, std::vector<NamedFrame>& frames,
                         Outbox& outbox)
  {
    callBackend("write()", [&] { hw_->write(); });
    callBackend("read()", [&] { hw_->read(state); });
    have_reading = true;
    if (has_camera_)
      exposeIfDueLocked(state);
    // Once per period, for the arm and the base alike.
    const double since_heartbeat =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_heartbeat_).count();
    const bool heartbeat_lost = require_heartbeat_ && since_heartbeat > heartbeat_timeout_s_;
    if (trajectory_.hasActive())
    {
      const TrajectoryStatus st = callBackend("trajectoryStatus()", [&] { return hw_->trajectoryStatus(); });
      TrajectoryResult result;
      result.peak_effort = st.peak_effort_nm;
      if (heartbeat_lost)
      {
        callBackend("stopTrajectory()", [&] { hw_->stopTrajectory(); });
        result.error_code = TrajectoryResult::HEARTBEAT_LOST;
        result.error_string = "no heartbeat for " + std::to_string(since_heartbeat) + " s: the arm stopped";
        outbox.add(trajectory_.finish(GoalOutcome::ABORTED, result, result.error_string));
      }
      else if (st.state == TrajectoryStatus::State::SUCCEEDED)
      {
        result.error_code = TrajectoryResult::SUCCESSFUL;
        outbox.add(trajectory_.finish(GoalOutcome::SUCCEEDED, result, ""));
      }
      else if (st.state == TrajectoryStatus::State::FAILED || st.state == TrajectoryStatus::State::CANCELED)
      {
        result.error_code = st.not_arrived ? TrajectoryResult::NOT_ARRIVED : TrajectoryResult::OVERLOAD;
        result.error_string = st.message.empty() ? "stopped by the hardware" : st.message;
        outbox.add(trajectory_.finish(GoalOutcome::ABORTED, result, result.error_string));
      }
      else if (feedback_countdown_-- <= 0)
      {
        feedback_countdown_ = 10;
        outbox.feedback_goal = trajectory_.acceptedActive();
        outbox.feedback.progress = st.progress;
        outbox.feedback.peak_effort = st.peak_effort_nm;
        outbox.feedback.actual_positions = state.position_rad;
      }
    }
    if (gripper_.hasActive())
    {
      const double position_rad = callBackend("gripperPosition()", [&] { return hw_->gripperPosition(); });
      gripper_still_steps_ = std::fabs(position_rad - gripper_last_position_) < 1e-9 ? gripper_still_steps_ + 1 : 0;
      gripper_last_position_ = position_rad;
      if (gripper_still_steps_ >= 25)
      {
        GripperResult result;
        result.grasped = callBackend("isGrasping()", [&] { return hw_->isGrasping(); });
        result.effort = state.effort_nm.empty() ? 0.0 : state.effort_nm.back();
        outbox.add(gripper_.finish(GoalOutcome::SUCCEEDED, result, ""));
      }
    }
    if (navigation_.hasActive() && heartbeat_lost)
    {
      // As for the arm: nobody is watching, so the base must not walk on to its goal.
      callBackend("stopNavigation()", [&] { hw_->stopNavigation(); });
      NavigateResult result;
      result.arrived = false;
      result.duration = navigation_duration_s_;
      outbox.add(navigation_.finish(GoalOutcome::ABORTED, result,
                                    "no heartbeat for " + std::to_string(since_heartbeat) + " s: the base stopped"));
    }
    else if (navigation_.hasActive() && !callBackend("isNavigating()", [&] { return hw_->isNavigating(); }))
    {
      NavigateResult result;
      result.arrived = true;
      result.duration = navigation_duration_s_;
      outbox.add(navigation_.finish(GoalOutcome::SUCCEEDED, result, ""));
    }
    if (frames_due)
      frames = callBackend("frames()", [&] { return hw_->frames(); });
  }

  /// One control period with a fault latched: keep the backend holding still (unless commands
  /// are halted) and publish what it still reads. Joint states keep coming while read() works,
  /// so the executor and the operator see where the arm is; a reading that throws is skipped,
  /// never replaced by a stale one.
  void faultedStepLocked(HardwareState& state, bool& have_reading, bool frames_due, std::vector<NamedFrame>& frames)
  {
    if (!fault_->commands_halted)
      try
      {
        callBackend("write()", [&] { hw_->write(); });
      }
      catch (const BackendError& error)
      {
        fault_->commands_halted = true;
        fault_->message += std::string("; then write() threw: ") + error.what() + "; write() is no longer called";
        NODELET_ERROR("hardware nodelet: %s", fault_->message.c_str());
        publishFaultLocked();
      }
    try
    {
      callBackend("read()", [&] { hw_->read(state); });
      have_reading = true;
      if (has_camera_)
        exposeIfDueLocked(state);
      if (frames_due)
        frames = callBackend("frames()", [&] { return hw_->frames(); });
    }
    catch (const BackendError& error)
    {
      NODELET_WARN_THROTTLE(5.0, "hardware nodelet: with a fault latched, %s threw: %s", error.call().c_str(),
                            error.what());
    }
  }

  void publish(const HardwareState& state, const std::vector<NamedFrame>& frames)
  {
    const ros::Time stamp(std::max(0.0, state.stamp_s));
    if (simulated_)
    {
      rosgraph_msgs::ClockPtr clock(new rosgraph_msgs::Clock);
      clock->clock = stamp;
      clock_pub_.publish(clock);
    }
    if (state.published)
    {
      // Published as a shared pointer and never touched again: zero-copy inside the manager.
      sensor_msgs::JointStatePtr js(new sensor_msgs::JointState);
      js->header.stamp = stamp;
      js->name = state.joint_names;
      js->position = state.position_rad;
      js->velocity = state.velocity_rad_s;
      js->effort = state.effort_nm;
      joint_pub_.publish(js);
    }
    if (!frames.empty())
    {
      std::vector<geometry_msgs::TransformStamped> tfs;
      tfs.reserve(frames.size());
      for (const auto& f : frames)
      {
        geometry_msgs::TransformStamped t = tf2::eigenToTransform(f.transform);
        t.header.stamp = stamp;
        t.header.frame_id = f.parent;
        t.child_frame_id = f.child;
        tfs.push_back(t);
      }
      tf_broadcaster_->sendTransform(tfs);
    }
  }

  std::unique_ptr<pluginlib::ClassLoader<Hardware>> loader_;  // outlives hw_
  std::shared_ptr<Hardware> hw_;
  SimHardware* sim_hardware_ = nullptr;  // hw_ when it is the simulator
  int published_damage_events_ = -1;     // control thread only
  double period_s_ = 0.0;
  bool simulated_ = false;
  double real_time_factor_ = 1.0;
  double tf_rate_hz_ = 100.0;
  double heartbeat_timeout_s_ = 0.5;
  bool require_heartbeat_ = true;

  ros::Publisher joint_pub_, clock_pub_, fault_pub_, damage_pub_;
  std::unique_ptr<CallbackThread> arm_callbacks_;  // serves arm_stop_sub_ and trajectory_server_
  ros::Subscriber heartbeat_sub_, arm_stop_sub_;
  ros::Publisher arm_stops_pub_;
  ros::ServiceServer reset_service_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;
  std::unique_ptr<TrajectoryServer> trajectory_server_;
  std::unique_ptr<GripperServer> gripper_server_;
  std::unique_ptr<NavigateServer> navigate_server_;

  std::mutex mutex_;
  TrajectorySlot trajectory_;
  ros::Time trajectory_goal_sent_;    // the active arm goal's GoalID stamp
  uint64_t last_cancel_stop_ns_ = 0;  // CLOCK_MONOTONIC when a cancel last stopped the arm
  int feedback_countdown_ = 0;
  GripperSlot gripper_;
  int gripper_still_steps_ = 0;
  double gripper_last_position_ = 0.0;
  NavigationSlot navigation_;
  double navigation_duration_s_ = 0.0;
  std::chrono::steady_clock::time_point last_heartbeat_;
  std::optional<Fault> fault_;

  std::atomic<bool> running_ { false };
  std::thread thread_;

  // The camera (has_camera_ and camera_ are set once, before the threads start).
  bool has_camera_ = false;
  CameraCalibration camera_;
  ros::Publisher image_pub_, info_pub_;
  ros::ServiceServer capture_service_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_broadcaster_;
  bool capture_pending_ = false;  // under mutex_
  double capture_frame_s_ = 0.0;  // under mutex_: the requested frame's time
  double last_stamp_s_ = 0.0;     // under mutex_: the latest reading's time
  std::mutex camera_mutex_;       // never held while taking mutex_
  std::condition_variable camera_cv_;
  std::deque<std::unique_ptr<CameraExposure>> exposures_;  // under camera_mutex_
  bool camera_running_ = false;                            // under camera_mutex_
  std::thread camera_thread_;
};

}  // namespace adaptive_bt::nodelets

PLUGINLIB_EXPORT_CLASS(adaptive_bt::nodelets::HardwareNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(adaptive_bt::nodelets::SimHardware, adaptive_bt::Hardware)
