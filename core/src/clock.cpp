#include "adaptive_bt/core/clock.h"

namespace adaptive_bt
{
uint64_t TimerQueue::add(Duration delay, Callback cb)
{
  const uint64_t id = next_id_++;
  timers_.emplace(clock_->now() + delay, Timer { id, std::move(cb) });
  return id;
}

void TimerQueue::cancel(uint64_t id)
{
  for (auto it = timers_.begin(); it != timers_.end(); ++it)
  {
    if (it->second.id == id)
    {
      timers_.erase(it);
      return;
    }
  }
}

TimerQueue::Duration TimerQueue::nextDeadline() const
{
  return timers_.empty() ? Duration::max() : timers_.begin()->first;
}

int TimerQueue::fireDue()
{
  int fired = 0;
  const Duration now = clock_->now();
  // A callback may add or cancel timers, so take one at a time from the front.
  while (!timers_.empty() && timers_.begin()->first <= now)
  {
    Callback cb = std::move(timers_.begin()->second.cb);
    timers_.erase(timers_.begin());
    cb();
    ++fired;
  }
  return fired;
}

}  // namespace adaptive_bt
