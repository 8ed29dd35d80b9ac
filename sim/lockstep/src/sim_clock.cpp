#include "adaptive_bt/lockstep/sim_clock.h"

#include <chrono>

namespace adaptive_bt::lockstep
{
SimClock::SimClock(std::shared_ptr<const sim::Simulator> sim) : sim_(std::move(sim)) {}

Clock::Duration SimClock::now() const
{
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(sim_->now()));
}

}  // namespace adaptive_bt::lockstep
