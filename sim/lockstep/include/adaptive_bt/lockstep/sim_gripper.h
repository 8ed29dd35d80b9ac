#pragma once

#include <memory>

#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::lockstep
{
/// The simulator's gripper as GripperControl: every command is taken (command() returns "").
class SimGripper : public GripperControl
{
public:
  explicit SimGripper(std::shared_ptr<sim::Simulator> sim);
  std::string command(bool close, double max_effort_nm) override;
  bool isGrasping() const override;
  double position() const override;

private:
  std::shared_ptr<sim::Simulator> sim_;
};

}  // namespace adaptive_bt::lockstep
