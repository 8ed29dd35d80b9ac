// adaptive_bt/ExecutorNodelet: the ROS executor (executor_host.h, docs/executor.md) in a nodelet
// manager, beside the hardware, perception and planning nodelets (zero-copy messages).
// Bad input (a tree that does not load, an unknown plugin, a missing or invalid parameter)
// stops the start with one fatal message naming what and where; the nodelet then stays inert,
// and the manager and the other nodelets keep running (never exit() in a manager).
#include <nodelet/nodelet.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "adaptive_bt/nodelets/callback_thread.h"
#include "executor_host.h"

namespace adaptive_bt::nodelets
{
class ExecutorNodelet : public nodelet::Nodelet
{
public:
  ~ExecutorNodelet() override
  {
    // No callback may run while the host goes; the host (its subscriptions, timers and action
    // server) goes before the queue they are on.
    callbacks_.stop();
    host_.reset();
  }

private:
  void onInit() override
  {
    // Every callback (ticks, goals, the heartbeat) on one queue served by one thread of the
    // executor's own, so they never run concurrently, and a joint state wakes the tick thread
    // straight from the publisher (callback_thread.h) rather than through the manager's dispatch.
    auto host = std::make_unique<ExecutorHost>(callbacks_.handle(getNodeHandle()),
                                               callbacks_.handle(getPrivateNodeHandle()), getName());
    try
    {
      host->start();
    }
    catch (const std::exception& ex)
    {
      // The thread never started: the half-made host goes with no callback running.
      NODELET_FATAL("executor '%s': cannot start: %s", getName().c_str(), ex.what());
      return;
    }
    host_ = std::move(host);
    const std::string refused = callbacks_.start(host_->parameters().tick_thread_priority);
    if (!refused.empty())
      NODELET_WARN("executor '%s': ~tick_thread_priority: %s", getName().c_str(), refused.c_str());
  }

  CallbackThread callbacks_ { "executor_tick" };  // before host_: its queue outlives the host
  std::unique_ptr<ExecutorHost> host_;
};

}  // namespace adaptive_bt::nodelets

PLUGINLIB_EXPORT_CLASS(adaptive_bt::nodelets::ExecutorNodelet, nodelet::Nodelet)
