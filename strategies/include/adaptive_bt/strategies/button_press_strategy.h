#pragma once

#include <memory>
#include <string>

#include "adaptive_bt/motion_planner.h"
#include "adaptive_bt/perception.h"
#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/strategy.h"

namespace adaptive_bt::strategies
{
/// Presses a push-lock button (an e-stop) along its axis a bounded stroke, as the paper's
/// "manipulate device" (Fig. 5): approach, push, retract.
///
/// One attempt (PressNode): the gripper closes (the closed jaws are the pusher: the tool point,
/// the grasp centre, lies between them); perception finds the device, whose frame has +z out of
/// the button and its origin at the head's top; the planner plans a collision-free approach to a
/// pre-press pose `approach_offset_m` out along +z, the tool pointing along −z; the tool then
/// pushes in a straight line at `push_speed_m_s` until the DeviceStateSource measures the stroke
/// `press_stroke_m` (past the latch, short of the end stop), at most `max_push_m` below the
/// head's top as planned (short of the end stop too, so that the plan alone cannot reach it),
/// and retracts in a straight line to the pre-press pose at `retract_speed_m_s`. The push and the retract are planned
/// with the device as allowed contact. An attempt that finishes without the task being done (the latch not measured) is
/// a "strategy finished" re-attempt, not counted; each failure notes its reason (Strategy::noteFailure).
///
/// Needs ArmMotion, GripperControl, DevicePerception, MotionPlanner and DeviceStateSource (the
/// button's measured stroke).
/// \code
///   device: estop                the device to perceive and press (required)
///   press_stroke_m: 0.00775      the measured stroke that ends the push
///   max_push_m: 0.00875           the push as planned, below the head's top
///   push_speed_m_s: 0.01         along the axis while pushing
///   retract_speed_m_s: 0.05      back out to the pre-press pose
///   approach_offset_m: 0.02      the pre-press pose in front of the head's top
///   approach_speed_factor: 0.2   of the joint velocity limits
///   min_perception_quality: 0.2
///   grip_effort_nm: 5            closing the jaws into a pusher
///   (plus the standard Strategy parameters: joints, effort_limits_nm, nominal_*)
/// \endcode
class ButtonPressStrategy : public Strategy
{
public:
  std::string subtreeXml() const override;

  const std::string& device() const { return device_; }
  double pressStrokeM() const { return press_stroke_m_; }
  double maxPushM() const { return max_push_m_; }
  double pushSpeedMS() const { return push_speed_m_s_; }
  double retractSpeedMS() const { return retract_speed_m_s_; }
  double approachOffsetM() const { return approach_offset_m_; }
  double approachSpeedFactor() const { return approach_speed_factor_; }
  double minPerceptionQuality() const { return min_perception_quality_; }
  double gripEffortNm() const { return grip_effort_nm_; }
  ArmMotion& arm() const { return *arm_; }
  GripperControl& gripper() const { return *gripper_; }
  DevicePerception& perception() const { return *perception_; }
  MotionPlanner& planner() const { return *planner_; }
  const DeviceStateSource& deviceState() const { return *device_state_; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;
  void onRegisterNodes(NodeFactory& factory) override;

private:
  std::shared_ptr<ArmMotion> arm_;
  std::shared_ptr<GripperControl> gripper_;
  std::shared_ptr<DevicePerception> perception_;
  std::shared_ptr<MotionPlanner> planner_;
  std::shared_ptr<DeviceStateSource> device_state_;
  std::string device_;
  double press_stroke_m_ = 0.00775;
  double max_push_m_ = 0.00875;
  double push_speed_m_s_ = 0.01;
  double retract_speed_m_s_ = 0.05;
  double approach_offset_m_ = 0.02;
  double approach_speed_factor_ = 0.2;
  double min_perception_quality_ = 0.2;
  double grip_effort_nm_ = 5.0;
};

}  // namespace adaptive_bt::strategies
