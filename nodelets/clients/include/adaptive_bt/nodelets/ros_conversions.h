#pragma once

#include <string>
#include <vector>

#include "adaptive_bt/PerceivedDevice.h"
#include "adaptive_bt/PlanMotionAction.h"
#include "adaptive_bt/motion_planner.h"
#include "adaptive_bt/perception.h"

namespace adaptive_bt::nodelets
{
/// The robot interfaces' types and the messages of the perception and planning nodelets, both
/// ways, so that what a strategy reads under ROS is what it reads in lockstep.
///
/// Stamps: a DeviceObservation's stamp_s < 0 ("no image") is a zero ROS time, and back.

adaptive_bt::PerceivedDevice toMsg(const DeviceObservation& observation, const std::string& base_frame,
                                   const std::string& camera_frame);
DeviceObservation fromMsg(const adaptive_bt::PerceivedDevice& msg);

adaptive_bt::PlanMotionGoal toGoal(const MotionPlanRequest& request);
/// A goal's kind that is none of the three becomes a Kind that validation refuses.
MotionPlanRequest fromGoal(const adaptive_bt::PlanMotionGoal& goal);

adaptive_bt::PlanMotionResult toResult(const MotionPlan& plan, const std::vector<std::string>& joint_names);
MotionPlan fromResult(const adaptive_bt::PlanMotionResult& result);

}  // namespace adaptive_bt::nodelets
