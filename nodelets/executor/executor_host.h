#pragma once

#include <actionlib/server/action_server.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "adaptive_bt/HardwareFault.h"
#include "adaptive_bt/RunTaskAction.h"
#include "adaptive_bt/executor/task_executor.h"
#include "adaptive_bt/plugin_loader.h"
#include "adaptive_bt/resource_provider.h"
#include "executor_parameters.h"
#include "report_worker.h"
#include "runtime_event_publisher.h"

namespace pluginlib
{
template <class T>
class ClassLoader;
}

namespace adaptive_bt::nodelets
{
class RosArmMotion;
class RosBaseMotion;
class RosDevicePerception;
class RosMotionPlanner;
class RosGripperControl;
class RosJointStateSource;

/// The ROS executor (docs/executor.md): what ExecutorNodelet and the standalone `executor` node
/// both run. It builds the robot interfaces over ROS, the resource providers, the plugins, the
/// adaptive runtime and a TaskExecutor from its parameters, and serves:
/// - `~run_task` (adaptive_bt/RunTask): one goal at a time, feedback per adaptive task,
///   cancel as stop with recovery (PREEMPTED once the recovery completed);
/// - `~status` (TaskStatus), `~tree_state` (TreeState, on change), `~events` (RuntimeEvent);
/// - the heartbeat the hardware nodelet waits for, on the same callback queue as the ticks, so a
///   tick that hangs stops it and the hardware stops the arm.
/// It ticks the tree on every joint-state message and from a minimum-rate timer, all on the
/// callback queue of `node_handle` (one thread), so a violation is acted on within one sensor
/// period. A latched hardware fault (`hardware/fault`) aborts the running goal at once (the
/// hardware has stopped and refuses goals, so no recovery can move) and refuses new goals
/// until it clears. `~run_task` starts once the arm, gripper and base actions are connected
/// and a joint state has arrived (and perception and planning, with
/// ~wait_for_perception_planning).
///
/// start() throws std::runtime_error with one message naming what is wrong and where (a
/// parameter, a plugin, the tree's file and line); the caller logs it and stays up.
class ExecutorHost
{
public:
  /// `node_handle` resolves the hardware's topics and actions and carries every callback;
  /// `private_handle` holds the parameters and the executor's own topics; `name` is for messages.
  ExecutorHost(ros::NodeHandle node_handle, ros::NodeHandle private_handle, std::string name);
  ~ExecutorHost();
  ExecutorHost(const ExecutorHost&) = delete;
  ExecutorHost& operator=(const ExecutorHost&) = delete;

  void start();
  /// The parameters start() read (defaults before it).
  const ExecutorParameters& parameters() const { return params_; }

private:
  using Server = actionlib::ActionServer<adaptive_bt::RunTaskAction>;

  void createResources();
  void createProviders();
  void loadPlugins();
  void advertise();

  void jointStateCb(const sensor_msgs::JointState::ConstPtr& message);
  void faultCb(const adaptive_bt::HardwareFault::ConstPtr& fault);
  void goalCb(Server::GoalHandle goal);
  void cancelCb(Server::GoalHandle goal);
  void readinessCb();
  void tick();
  /// Publishes what the last tick, start or cancel changed: results, feedback, status, tree state.
  void publishChanges();
  /// ~status: one message per adaptive task, with the headroom from the latest reading.
  void publishStatus();
  void publishEvent(const RuntimeEvent& event);
  void sendResult(const GoalResult& result);
  /// Queues the ended goal's report (docs/executor.md, "The report"); returns its folder, or
  /// "" when no report is written.
  std::string startReport(const GoalResult& result, const std::string& goal_id);
  std::string goalIdOf(uint64_t goal) const;

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  std::string name_;
  ExecutorParameters params_;

  // Declared first, destroyed last: the libraries whose code everything below runs.
  std::unique_ptr<pluginlib::ClassLoader<ResourceProvider>> provider_loader_;
  std::vector<std::shared_ptr<ResourceProvider>> providers_;
  std::unique_ptr<PluginLoader> plugin_loader_;

  std::shared_ptr<ResourceRegistry> resources_;
  std::shared_ptr<RosJointStateSource> joint_states_;
  std::shared_ptr<RosArmMotion> arm_;
  std::shared_ptr<RosGripperControl> gripper_;
  std::shared_ptr<RosBaseMotion> base_;
  std::shared_ptr<RosDevicePerception> perception_;  // null when ~perception_action is ""
  std::shared_ptr<RosMotionPlanner> planner_;        // null when ~planning_action is ""
  std::shared_ptr<PluginCatalog> catalog_;
  std::shared_ptr<AdaptiveRuntime> runtime_;
  std::shared_ptr<NodeFactory> factory_;
  std::unique_ptr<TaskExecutor> executor_;
  std::unique_ptr<ReportWorker> reports_;  // null: no reports (~report_dir "", or the store in memory)

  std::unique_ptr<Server> server_;
  bool server_started_ = false;
  std::map<uint64_t, Server::GoalHandle> goals_;
  std::optional<adaptive_bt::HardwareFault> fault_;
  uint64_t published_progress_ = 0;
  uint64_t published_tree_state_ = 0;
  std::chrono::steady_clock::time_point last_tick_;
  ros::SteadyTime last_not_ready_log_;

  ros::Publisher heartbeat_pub_, status_pub_, tree_state_pub_;
  RuntimeEventPublisher events_;
  ros::Subscriber joint_state_sub_, fault_sub_;
  ros::SteadyTimer tick_timer_, heartbeat_timer_, status_timer_, readiness_timer_;
};

}  // namespace adaptive_bt::nodelets
