#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "adaptive_bt/adaptive_runtime.h"

namespace adaptive_bt::nodelets
{
/// A resource provider named in `~resource_providers`.
struct ProviderSpec
{
  std::string name;
  std::string type;
};

/// The executor's private parameters (docs/executor.md), read and checked before anything is
/// created. Every problem names the parameter and what was expected.
struct ExecutorParameters
{
  std::string tree;                     ///< ~tree: the tree document (required)
  std::vector<std::string> plugins;     ///< ~plugins: lookup names to load or check (a list, or text "a, b")
  std::string experience = ":memory:";  ///< ~experience: SQLite file, ":memory:" by default
  /// ~report_dir: where each goal's report goes (a folder per goal); default $ROS_HOME/reports
  /// ($HOME/.ros/reports without ROS_HOME); "" (given as such) writes no report.
  std::string report_dir;
  RuntimeOptions runtime;           ///< ~run, ~ablation, ~device_instance, ~seed, ~trial_index, ~include_earlier_trials
  double min_tick_rate_hz = 50.0;   ///< ~min_tick_rate_hz: ticks without joint states
  double heartbeat_rate_hz = 20.0;  ///< ~heartbeat_rate_hz
  double status_rate_hz = 10.0;     ///< ~status_rate_hz: ~status with the headroom
  /// ~tick_thread_priority: 0 (default scheduling), or 1-99 for SCHED_FIFO on the thread that
  /// ticks (needs CAP_SYS_NICE or an rtprio limit; refused, it warns and goes on).
  int tick_thread_priority = 0;
  std::vector<ProviderSpec> resource_providers;  ///< ~resource_providers
  // Where the hardware is (resolved in the executor's namespace).
  std::string joint_states_topic = "joint_states";
  std::string arm_action = "arm/execute_trajectory";
  std::string gripper_action = "gripper/command";
  std::string base_action = "base/navigate";
  std::string heartbeat_topic = "heartbeat";
  std::string fault_topic = "hardware/fault";
  std::string arm_stop_topic = "arm/stop";  ///< ~arm_stop_topic: the direct stop (ArmStop)
  bool direct_stop = true;                  ///< ~direct_stop: false leaves stopping to the cancel
  std::string gripper_joint = "jointGripper";
  // Where perception and planning are (resolved in the executor's namespace); "" provides no
  // DevicePerception / MotionPlanner.
  std::string perception_action = "perceive_device";
  std::string planning_action = "plan_motion";
  /// ~wait_for_perception_planning: take goals only once both servers are connected.
  bool wait_for_perception_planning = false;
};

/// Reads ~… of `private_handle`; throws std::runtime_error "parameter ~NAME: what is wrong;
/// expected …" at the first problem. A private parameter it does not know (checkParameterNames)
/// is such a problem, found before any value is read.
ExecutorParameters readExecutorParameters(const ros::NodeHandle& private_handle);

/// The private parameters readExecutorParameters() reads (docs/executor.md, "Parameters").
const std::vector<std::string>& executorParameterNames();
/// Private names that ROS code of the executor reads itself: `run_task` (actionlib's server of
/// ~run_task reads ~run_task/status_frequency and ~run_task/status_list_timeout) and
/// `actionlib_status_frequency` (which that server searches for upwards).
const std::vector<std::string>& rosPrivateParameterNames();
/// "" when each of `names` (the top-level names under the executor's private namespace) is an
/// executor parameter, a resource provider's namespace (its name in `providers`) or one of
/// rosPrivateParameterNames(); else one message naming the first unknown one and the closest
/// known name, where the known ones are documented, and any further unknown ones.
std::string checkParameterNames(const std::vector<std::string>& names, const std::vector<ProviderSpec>& providers);

}  // namespace adaptive_bt::nodelets
