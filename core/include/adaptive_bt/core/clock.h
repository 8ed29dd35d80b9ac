#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>

namespace adaptive_bt
{
/// Time as seen by a tree. Injected so that the same tree runs on wall-clock time, on ROS
/// time, or on simulated time in lockstep (where a 2 ms control step costs microseconds).
class Clock
{
public:
  using Duration = std::chrono::nanoseconds;
  virtual ~Clock() = default;
  /// Monotonic time since an arbitrary epoch.
  virtual Duration now() const = 0;
};

/// std::chrono::steady_clock.
class SteadyClock : public Clock
{
public:
  Duration now() const override
  {
    return std::chrono::duration_cast<Duration>(std::chrono::steady_clock::now().time_since_epoch());
  }
};

/// A clock that only moves when told to: lockstep simulation and tests.
class ManualClock : public Clock
{
public:
  Duration now() const override { return now_; }
  void advance(Duration dt) { now_ += dt; }
  void set(Duration t) { now_ = t; }

private:
  Duration now_ { 0 };
};

/// One timer queue per tree, serving Timeout, Delay and Sleep.
///
/// Callbacks run on the thread that calls fireDue(), never on a thread of their own: the tree
/// calls it before each tick, and a runner that waits between ticks (bt_run's `sleep:MS`, the
/// executors) calls it when a deadline passes, so a Timeout halts its child at its deadline as
/// in BehaviorTree.CPP, but without a thread per timer node.
class TimerQueue
{
public:
  using Callback = std::function<void()>;
  using Duration = Clock::Duration;

  explicit TimerQueue(const Clock* clock) : clock_(clock) {}

  const Clock& clock() const { return *clock_; }

  /// Schedules `cb` at now() + delay. Returns an id for cancel().
  uint64_t add(Duration delay, Callback cb);
  /// Removes a pending timer; a no-op when it already fired or was cancelled.
  void cancel(uint64_t id);
  bool empty() const { return timers_.empty(); }
  /// Earliest pending deadline, or Duration::max() when none.
  Duration nextDeadline() const;
  /// Runs, in deadline order, every callback whose deadline is <= now(). Returns how many ran.
  int fireDue();

private:
  struct Timer
  {
    uint64_t id;
    Callback cb;
  };
  const Clock* clock_;
  std::multimap<Duration, Timer> timers_;
  uint64_t next_id_ = 1;
};

}  // namespace adaptive_bt
