#pragma once

#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/sim/trajectory_executor.h"

namespace adaptive_bt::lockstep
{
/// The simulator's trajectory-executor state as the MotionStatus state strategies see, in
/// lockstep (SimArmMotion) and under ROS (the hardware nodelet's SimHardware): one mapping for
/// both, so a strategy cannot tell them apart. An executor abort (overload, arrival timeout)
/// is FAILED.
MotionStatus::State toMotionState(sim::TrajectoryExecutor::State state);

}  // namespace adaptive_bt::lockstep
