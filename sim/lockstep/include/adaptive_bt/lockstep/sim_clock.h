#pragma once

#include <memory>

#include "adaptive_bt/core/clock.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::lockstep
{
/// The tree's clock in lockstep: the simulator's time. It moves only when the simulator steps,
/// so a tree ticked between steps sees one instant per control period.
class SimClock : public Clock
{
public:
  explicit SimClock(std::shared_ptr<const sim::Simulator> sim);
  Duration now() const override;

private:
  std::shared_ptr<const sim::Simulator> sim_;
};

}  // namespace adaptive_bt::lockstep
