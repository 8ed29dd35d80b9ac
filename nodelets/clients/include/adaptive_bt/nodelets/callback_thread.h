#pragma once

#include <pthread.h>
#include <ros/callback_queue.h>
#include <ros/node_handle.h>
#include <sched.h>

#include <atomic>
#include <cstring>
#include <string>
#include <thread>

namespace adaptive_bt::nodelets
{
/// Asks for SCHED_FIFO at `priority` (1-99) for `thread`; 0 leaves its scheduling alone.
/// Returns "" on success, else why not (it needs CAP_SYS_NICE or an rtprio limit): the caller
/// logs it and goes on with the default scheduling.
inline std::string setFifoPriority(pthread_t thread, int priority)
{
  if (priority <= 0)
    return "";
  sched_param param {};
  param.sched_priority = priority;
  const int error = pthread_setschedparam(thread, SCHED_FIFO, &param);
  if (error == 0)
    return "";
  return "SCHED_FIFO priority " + std::to_string(priority) + " refused (" + std::strerror(error) +
         "); the thread keeps the default scheduling";
}

/// A callback queue with a thread of its own, for the callbacks on the stop path.
///
/// Why: a nodelet's own callback queue is served by the manager's CallbackQueueManager, which
/// hands each ready queue from its dispatch thread to a worker thread: two thread wake-ups per
/// message. On these 2-core machines that hop measured p50 176 µs and p99 1.35 ms of a direct
/// stop's path (bench_reaction's breakdown, docs/performance.md). A queue with its own thread
/// wakes that thread straight from publish(): one wake-up, as in a bare roscpp loop. The message
/// is still handed over as the publisher's shared pointer (zero-copy in the manager).
///
/// Callbacks on the queue run one at a time, in arrival order, on this thread only, from
/// start() on (they wait in the queue before). Stop the thread (stop(), or the destructor)
/// before anything whose callbacks are on the queue is destroyed, and destroy those
/// (subscriptions, timers, action servers) before this object.
class CallbackThread
{
public:
  /// `name` names the thread (for top -H and gdb; the kernel keeps 15 characters).
  explicit CallbackThread(std::string name) : name_(std::move(name)) {}
  CallbackThread(const CallbackThread&) = delete;
  CallbackThread& operator=(const CallbackThread&) = delete;
  ~CallbackThread() { stop(); }

  /// A copy of `base` (same namespace and remappings) whose callbacks go on this queue.
  ros::NodeHandle handle(const ros::NodeHandle& base)
  {
    ros::NodeHandle copy(base);
    copy.setCallbackQueue(&queue_);
    return copy;
  }

  /// Starts serving the queue, at SCHED_FIFO `priority` when it is 1-99 (setFifoPriority());
  /// returns "" or why the priority was refused. Once only.
  std::string start(int priority = 0)
  {
    running_ = true;
    thread_ = std::thread(
        [this]
        {
          while (running_.load(std::memory_order_relaxed))
            queue_.callAvailable(ros::WallDuration(0.1));
        });
    pthread_setname_np(thread_.native_handle(), name_.substr(0, 15).c_str());
    const std::string refused = setFifoPriority(thread_.native_handle(), priority);
    return refused.empty() ? refused : "thread '" + name_ + "': " + refused;
  }

  /// Waits for the callback in progress, if any; the callbacks left in the queue are dropped
  /// when it goes.
  void stop()
  {
    running_ = false;
    if (thread_.joinable())
      thread_.join();
  }

private:
  std::string name_;
  ros::CallbackQueue queue_;
  std::atomic<bool> running_ { false };
  std::thread thread_;
};

}  // namespace adaptive_bt::nodelets
