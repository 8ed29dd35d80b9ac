#pragma once

#include <memory>

#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::lockstep
{
/// The simulator's joint-state sensor as a JointStateSource. latest() converts the reading once
/// per simulated step (cached by stamp), so a tick that asks many times pays once; a stale or
/// missing reading (a scheduled fault) keeps its old stamp, which is how conditions see it.
class SimJointStateSource : public JointStateSource
{
public:
  explicit SimJointStateSource(std::shared_ptr<const sim::Simulator> sim);
  const JointStateReading& latest() const override;

private:
  std::shared_ptr<const sim::Simulator> sim_;
  mutable JointStateReading cached_;
};

}  // namespace adaptive_bt::lockstep
