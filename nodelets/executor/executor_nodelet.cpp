// adaptive_bt/ExecutorNodelet: the ROS executor (executor_host.h, docs/executor.md) in a nodelet
// manager, beside the hardware, perception and planning nodelets (zero-copy messages).
// Bad input (a tree that does not load, an unknown plugin, a missing or invalid parameter)
// stops the start with one fatal message naming what and where; the nodelet then stays inert,
// and the manager and the other nodelets keep running (never exit() in a manager).
#include <nodelet/nodelet.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "executor_host.h"

namespace adaptive_bt::nodelets
{
class ExecutorNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    // getNodeHandle(): one callback queue served by one thread at a time, so the ticks, the
    // action callbacks and the heartbeat never run concurrently.
    auto host = std::make_unique<ExecutorHost>(getNodeHandle(), getPrivateNodeHandle(), getName());
    try
    {
      host->start();
    }
    catch (const std::exception& ex)
    {
      NODELET_FATAL("executor '%s': cannot start: %s", getName().c_str(), ex.what());
      return;
    }
    host_ = std::move(host);
  }

  std::unique_ptr<ExecutorHost> host_;
};

}  // namespace adaptive_bt::nodelets

PLUGINLIB_EXPORT_CLASS(adaptive_bt::nodelets::ExecutorNodelet, nodelet::Nodelet)
