#include "adaptive_bt/lockstep/sim_gripper.h"

namespace adaptive_bt::lockstep
{
SimGripper::SimGripper(std::shared_ptr<sim::Simulator> sim) : sim_(std::move(sim)) {}

std::string SimGripper::command(bool close, double max_effort_nm)
{
  sim_->commandGripper(close, max_effort_nm);
  return "";
}

bool SimGripper::isGrasping() const
{
  return sim_->graspKind() != sim::Simulator::GraspKind::NONE;
}

double SimGripper::position() const
{
  return sim_->gripperAngle();
}

}  // namespace adaptive_bt::lockstep
