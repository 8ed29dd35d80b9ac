#include "adaptive_bt/lockstep/motion_state.h"

namespace adaptive_bt::lockstep
{
MotionStatus::State toMotionState(sim::TrajectoryExecutor::State state)
{
  switch (state)
  {
    case sim::TrajectoryExecutor::State::RUNNING:
      return MotionStatus::State::RUNNING;
    case sim::TrajectoryExecutor::State::SUCCEEDED:
      return MotionStatus::State::SUCCEEDED;
    case sim::TrajectoryExecutor::State::ABORTED:
      return MotionStatus::State::FAILED;
    case sim::TrajectoryExecutor::State::CANCELED:
      return MotionStatus::State::CANCELED;
    case sim::TrajectoryExecutor::State::IDLE:
      break;
  }
  return MotionStatus::State::IDLE;
}

}  // namespace adaptive_bt::lockstep
