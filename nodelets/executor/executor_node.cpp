// The standalone executor: the same ExecutorHost as adaptive_bt/ExecutorNodelet, in a process of
// its own (messages over TCPROS), for users who run no nodelet manager.
//   executor _tree:=/path/tree.xml _plugins:="[my_pkg/MyNodes]" ...   (docs/executor.md)
// Exit status: 0 after a clean shutdown, 1 when it cannot start (the message says why).
#include <ros/ros.h>

#include "executor_host.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "executor");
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
    // One thread serves every callback: ticks, goals, the heartbeat.
    if (status == 0)
      ros::spin();
  }
  return status;
}
