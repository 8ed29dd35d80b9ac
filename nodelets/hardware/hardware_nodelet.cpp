// The hardware nodelet: runs a Hardware backend (the simulator, or a real driver) at its
// control rate on its own thread, publishes joint states, tf and (when simulated) /clock, and
// serves the arm, gripper and base actions.
//
// Parameters (private):
//   hardware: adaptive_bt/SimHardware   lookup name of the Hardware plugin
//   scene: PATH                         SimHardware's scene YAML
//   seed: N                             SimHardware: overrides the scene's seed
//   real_time_factor: 1.0               simulated seconds per wall second
//   tf_rate_hz: 100                     at most 100
//   heartbeat_timeout_s: 0.5            the arm stops when the executor's heartbeat
//   require_heartbeat: true             (std_msgs/Empty on `heartbeat`) stops arriving
//
// Threading: the control loop owns the hardware; action and heartbeat callbacks (manager
// threads) hand it commands under `mutex_`. Goal handles are only touched without `mutex_`
// held, because actionlib may call our callbacks with its own lock held.
#include <actionlib/server/action_server.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Empty.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <pluginlib/class_list_macros.hpp>
#include <pluginlib/class_loader.hpp>
#include <thread>

#include "adaptive_bt/ExecuteJointTrajectoryAction.h"
#include "adaptive_bt/GripperCommandAction.h"
#include "adaptive_bt/NavigateBaseAction.h"
#include "sim_hardware.h"

namespace adaptive_bt::nodelets
{
class HardwareNodelet : public nodelet::Nodelet
{
public:
  ~HardwareNodelet() override
  {
    running_ = false;
    if (thread_.joinable())
      thread_.join();
  }

private:
  using TrajectoryServer = actionlib::ActionServer<adaptive_bt::ExecuteJointTrajectoryAction>;
  using GripperServer = actionlib::ActionServer<adaptive_bt::GripperCommandAction>;
  using NavigateServer = actionlib::ActionServer<adaptive_bt::NavigateBaseAction>;

  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string type;
    pnh.param<std::string>("hardware", type, "adaptive_bt/SimHardware");
    pnh.param("real_time_factor", real_time_factor_, 1.0);
    pnh.param("tf_rate_hz", tf_rate_hz_, 100.0);
    pnh.param("heartbeat_timeout_s", heartbeat_timeout_s_, 0.5);
    pnh.param("require_heartbeat", require_heartbeat_, true);
    if (!(real_time_factor_ > 0.0) || !(tf_rate_hz_ > 0.0) || tf_rate_hz_ > 100.0 || !(heartbeat_timeout_s_ > 0.0))
    {
      NODELET_FATAL("hardware nodelet: need real_time_factor > 0, 0 < tf_rate_hz <= 100, heartbeat_timeout_s > 0");
      return;
    }
    ParameterMap params;
    std::string scene;
    if (pnh.getParam("scene", scene))
      params.set("scene", scene);
    int seed = 0;
    if (pnh.getParam("seed", seed))
      params.set("seed", std::to_string(seed));
    try
    {
      if (type == "adaptive_bt/SimHardware")
        hw_ = std::make_shared<SimHardware>();
      else
      {
        loader_ = std::make_unique<pluginlib::ClassLoader<Hardware>>("adaptive_bt", "adaptive_bt::Hardware");
        hw_ = loader_->createSharedInstance(type);
      }
      hw_->initialize(getName(), type, params, ResourceRegistry());
    }
    catch (const std::exception& ex)
    {
      NODELET_FATAL("hardware nodelet: cannot start hardware '%s': %s", type.c_str(), ex.what());
      hw_.reset();
      return;
    }

    joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
    if (hw_->isSimulated())
      clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    heartbeat_sub_ = nh.subscribe("heartbeat", 10, &HardwareNodelet::heartbeatCb, this);
    trajectory_server_ = std::make_unique<TrajectoryServer>(
        nh, "arm/execute_trajectory", [this](TrajectoryServer::GoalHandle gh) { trajectoryGoalCb(gh); },
        [this](TrajectoryServer::GoalHandle gh) { trajectoryCancelCb(gh); }, false);
    gripper_server_ = std::make_unique<GripperServer>(
        nh, "gripper/command", [this](GripperServer::GoalHandle gh) { gripperGoalCb(gh); },
        [this](GripperServer::GoalHandle gh) { gripperCancelCb(gh); }, false);
    navigate_server_ = std::make_unique<NavigateServer>(
        nh, "base/navigate", [this](NavigateServer::GoalHandle gh) { navigateGoalCb(gh); },
        [](NavigateServer::GoalHandle gh) { gh.setCanceled(); }, false);
    trajectory_server_->start();
    gripper_server_->start();
    navigate_server_->start();
    last_heartbeat_ = std::chrono::steady_clock::now();
    running_ = true;
    thread_ = std::thread([this] { loop(); });
    NODELET_INFO("hardware nodelet: %s at %.0f Hz, real-time factor %.2f", type.c_str(), 1.0 / hw_->controlPeriodS(),
                 real_time_factor_);
  }

  void heartbeatCb(const std_msgs::Empty::ConstPtr&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_heartbeat_ = std::chrono::steady_clock::now();
  }

  //---------------------------------------------------------------------------- arm goals
  void trajectoryGoalCb(TrajectoryServer::GoalHandle gh)
  {
    const auto& goal = *gh.getGoal();
    std::vector<std::vector<double>> positions;
    std::vector<double> times;
    for (const auto& p : goal.points)
    {
      positions.push_back(p.positions);
      times.push_back(p.time_from_start.toSec());
    }
    std::string error;
    std::optional<TrajectoryServer::GoalHandle> replaced;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      error = hw_->startTrajectory(goal.joint_names, positions, times);
      if (error.empty())
      {
        if (active_trajectory_)
          replaced = active_trajectory_;
        active_trajectory_ = gh;
        feedback_countdown_ = 0;
      }
    }
    adaptive_bt::ExecuteJointTrajectoryResult result;
    if (!error.empty())
    {
      result.error_code = result.INVALID_GOAL;
      result.error_string = error;
      gh.setRejected(result, error);
      return;
    }
    if (replaced)
    {
      result.error_code = result.PREEMPTED;
      result.error_string = "replaced by a newer goal";
      replaced->setCanceled(result, result.error_string);
    }
    gh.setAccepted();
  }

  void trajectoryCancelCb(TrajectoryServer::GoalHandle gh)
  {
    bool was_active = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (active_trajectory_ && *active_trajectory_ == gh)
      {
        hw_->stopTrajectory();
        active_trajectory_.reset();
        was_active = true;
      }
    }
    adaptive_bt::ExecuteJointTrajectoryResult result;
    result.error_code = result.PREEMPTED;
    result.error_string = was_active ? "cancelled: the arm stopped" : "cancelled before it ran";
    gh.setCanceled(result, result.error_string);
  }

  //------------------------------------------------------------------------ gripper goals
  void gripperGoalCb(GripperServer::GoalHandle gh)
  {
    const auto goal = gh.getGoal();
    if (!std::isfinite(goal->max_effort) || goal->max_effort < 0.0)
    {
      gh.setRejected(adaptive_bt::GripperCommandResult(), "max_effort must be a non-negative number");
      return;
    }
    std::optional<GripperServer::GoalHandle> replaced;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      hw_->commandGripper(goal->close, goal->max_effort);
      replaced = active_gripper_;
      active_gripper_ = gh;
      gripper_still_steps_ = 0;
      gripper_last_position_ = hw_->gripperPosition();
    }
    if (replaced)
      replaced->setCanceled();
    gh.setAccepted();
  }

  void gripperCancelCb(GripperServer::GoalHandle gh)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (active_gripper_ && *active_gripper_ == gh)
        active_gripper_.reset();
    }
    gh.setCanceled();
  }

  //--------------------------------------------------------------------------- base goals
  void navigateGoalCb(NavigateServer::GoalHandle gh)
  {
    const auto goal = gh.getGoal();
    double duration = 0.0;
    try
    {
      std::lock_guard<std::mutex> lock(mutex_);
      duration = hw_->navigateTo(goal->x, goal->y, goal->yaw);
      active_navigation_ = gh;
      navigation_duration_s_ = duration;
    }
    catch (const std::exception& ex)
    {
      gh.setRejected(adaptive_bt::NavigateBaseResult(), ex.what());
      return;
    }
    gh.setAccepted();
  }

  //------------------------------------------------------------------------- control loop
  void loop()
  {
    const double dt = hw_->controlPeriodS();
    const auto wall_start = std::chrono::steady_clock::now();
    const int tf_every = std::max(1, int(std::lround(1.0 / (tf_rate_hz_ * dt))));
    uint64_t step = 0;
    HardwareState state;
    while (running_ && ros::ok())
    {
      // Everything the goal handles need is collected under the lock and sent after it.
      std::optional<TrajectoryServer::GoalHandle> traj_done, traj_feedback;
      adaptive_bt::ExecuteJointTrajectoryResult traj_result;
      adaptive_bt::ExecuteJointTrajectoryFeedback traj_fb;
      bool traj_succeeded = false;
      std::optional<GripperServer::GoalHandle> gripper_done;
      adaptive_bt::GripperCommandResult gripper_result;
      std::optional<NavigateServer::GoalHandle> navigation_done;
      adaptive_bt::NavigateBaseResult navigation_result;
      std::vector<NamedFrame> frames;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        hw_->write();
        hw_->read(state);
        if (active_trajectory_)
        {
          const double since_heartbeat =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - last_heartbeat_).count();
          const TrajectoryStatus st = hw_->trajectoryStatus();
          traj_result.peak_effort = st.peak_effort_nm;
          if (require_heartbeat_ && since_heartbeat > heartbeat_timeout_s_)
          {
            hw_->stopTrajectory();
            traj_result.error_code = traj_result.HEARTBEAT_LOST;
            traj_result.error_string = "no heartbeat for " + std::to_string(since_heartbeat) + " s: the arm stopped";
            traj_done = active_trajectory_;
          }
          else if (st.state == TrajectoryStatus::State::SUCCEEDED)
          {
            traj_result.error_code = traj_result.SUCCESSFUL;
            traj_done = active_trajectory_;
            traj_succeeded = true;
          }
          else if (st.state == TrajectoryStatus::State::FAILED || st.state == TrajectoryStatus::State::CANCELED)
          {
            traj_result.error_code = traj_result.OVERLOAD;
            traj_result.error_string = st.message.empty() ? "stopped by the hardware" : st.message;
            traj_done = active_trajectory_;
          }
          else if (feedback_countdown_-- <= 0)
          {
            feedback_countdown_ = 10;
            traj_fb.progress = st.progress;
            traj_fb.peak_effort = st.peak_effort_nm;
            traj_fb.actual_positions = state.position_rad;
            traj_feedback = active_trajectory_;
          }
          if (traj_done)
            active_trajectory_.reset();
        }
        if (active_gripper_)
        {
          const double pos = hw_->gripperPosition();
          gripper_still_steps_ = std::fabs(pos - gripper_last_position_) < 1e-9 ? gripper_still_steps_ + 1 : 0;
          gripper_last_position_ = pos;
          if (gripper_still_steps_ >= 25)
          {
            gripper_result.grasped = hw_->isGrasping();
            gripper_result.effort = state.effort_nm.empty() ? 0.0 : state.effort_nm.back();
            gripper_done = active_gripper_;
            active_gripper_.reset();
          }
        }
        if (active_navigation_ && !hw_->isNavigating())
        {
          navigation_result.arrived = true;
          navigation_result.duration = navigation_duration_s_;
          navigation_done = active_navigation_;
          active_navigation_.reset();
        }
        if (step % uint64_t(tf_every) == 0)
          frames = hw_->frames();
      }
      if (traj_done)
      {
        if (traj_succeeded)
          traj_done->setSucceeded(traj_result);
        else
          traj_done->setAborted(traj_result, traj_result.error_string);
      }
      if (traj_feedback)
        traj_feedback->publishFeedback(traj_fb);
      if (gripper_done)
        gripper_done->setSucceeded(gripper_result);
      if (navigation_done)
        navigation_done->setSucceeded(navigation_result);

      publish(state, frames);
      ++step;
      // Pace simulated time against the wall clock.
      if (hw_->isSimulated())
        std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                       std::chrono::duration<double>(step * dt / real_time_factor_)));
    }
  }

  void publish(const HardwareState& state, const std::vector<NamedFrame>& frames)
  {
    const ros::Time stamp(std::max(0.0, state.stamp_s));
    if (hw_->isSimulated())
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
  double real_time_factor_ = 1.0;
  double tf_rate_hz_ = 100.0;
  double heartbeat_timeout_s_ = 0.5;
  bool require_heartbeat_ = true;

  ros::Publisher joint_pub_, clock_pub_;
  ros::Subscriber heartbeat_sub_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;
  std::unique_ptr<TrajectoryServer> trajectory_server_;
  std::unique_ptr<GripperServer> gripper_server_;
  std::unique_ptr<NavigateServer> navigate_server_;

  std::mutex mutex_;
  std::optional<TrajectoryServer::GoalHandle> active_trajectory_;
  int feedback_countdown_ = 0;
  std::optional<GripperServer::GoalHandle> active_gripper_;
  int gripper_still_steps_ = 0;
  double gripper_last_position_ = 0.0;
  std::optional<NavigateServer::GoalHandle> active_navigation_;
  double navigation_duration_s_ = 0.0;
  std::chrono::steady_clock::time_point last_heartbeat_;

  std::atomic<bool> running_ { false };
  std::thread thread_;
};

}  // namespace adaptive_bt::nodelets

PLUGINLIB_EXPORT_CLASS(adaptive_bt::nodelets::HardwareNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(adaptive_bt::nodelets::SimHardware, adaptive_bt::Hardware)
