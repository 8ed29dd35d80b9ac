// The standalone executor: the same ExecutorHost as adaptive_bt/ExecutorNodelet, in a process of
// its own (messages over TCPROS), for users who run no nodelet manager.
//   executor _tree:=/path/tree.xml _plugins:="[my_pkg/MyNodes]" ...   (docs/executor.md)
// Exit status: 0 after a clean shutdown, 1 when it cannot start (the message says why).
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <atomic>
#include <csignal>

#include "adaptive_bt/nodelets/callback_thread.h"
#include "executor_host.h"

namespace
{
// Set by SIGINT / SIGTERM. roscpp's own SIGINT handler would shut ROS down before the host's
// destructor could halt the running motion: its cancel and direct stop would go nowhere, and
// the arm would stop only through the heartbeat's timeout.
std::atomic<bool> g_stop_requested { false };

void requestStop(int)
{
  g_stop_requested = true;
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "executor", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  int status = 0;
  {
    adaptive_bt::nodelets::ExecutorHost host(nh, pnh, ros::this_node::getName());
    try
    {
      host.start();
    }
    catch (const std::exception& ex)
    {
      ROS_FATAL("executor '%s': cannot start: %s", ros::this_node::getName().c_str(), ex.what());
      status = 1;
    }
    // One thread serves every callback: ticks, goals, the heartbeat. callAvailable waits on the
    // queue (a callback runs as soon as it is queued); the timeout only bounds how late a stop
    // request is seen.
    ros::CallbackQueue& queue = *ros::getGlobalCallbackQueue();
    if (status == 0)
    {
      const std::string refused =
          adaptive_bt::nodelets::setFifoPriority(pthread_self(), host.parameters().tick_thread_priority);
      if (!refused.empty())
        ROS_WARN("executor '%s': ~tick_thread_priority: %s", ros::this_node::getName().c_str(), refused.c_str());
    }
    while (status == 0 && ros::ok() && !g_stop_requested)
      queue.callAvailable(ros::WallDuration(0.05));
  }
  // The host's destructor halted the tree (the arm's cancel and direct stop published) while
  // ROS was still up; give the transport a moment to deliver them, then shut down.
  if (status == 0)
    ros::WallDuration(0.2).sleep();
  ros::shutdown();
  return status;
}
