#include "adaptive_bt/strategies/button_press_strategy.h"

#include "press_node.h"

namespace adaptive_bt::strategies
{
std::string ButtonPressStrategy::subtreeXml() const
{
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"" + subtreeId() + "\"><" + nodeId("Press") +
         "/></BehaviorTree></root>";
}

void ButtonPressStrategy::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  device_ = params.require<std::string>("device");
  press_stroke_m_ = params.get<double>("press_stroke_m", press_stroke_m_);
  max_push_m_ = params.get<double>("max_push_m", max_push_m_);
  push_speed_m_s_ = params.get<double>("push_speed_m_s", push_speed_m_s_);
  retract_speed_m_s_ = params.get<double>("retract_speed_m_s", retract_speed_m_s_);
  approach_offset_m_ = params.get<double>("approach_offset_m", approach_offset_m_);
  approach_speed_factor_ = params.get<double>("approach_speed_factor", approach_speed_factor_);
  min_perception_quality_ = params.get<double>("min_perception_quality", min_perception_quality_);
  grip_effort_nm_ = params.get<double>("grip_effort_nm", grip_effort_nm_);
  if (device_.empty() || !(press_stroke_m_ > 0.0) || !(max_push_m_ >= press_stroke_m_) || !(push_speed_m_s_ > 0.0) ||
      !(retract_speed_m_s_ > 0.0) || !(approach_offset_m_ > 0.0) || !(approach_speed_factor_ > 0.0) ||
      approach_speed_factor_ > 1.0 || min_perception_quality_ < 0.0 || min_perception_quality_ > 1.0 ||
      !(grip_effort_nm_ > 0.0))
    throw RuntimeError(describe() +
                       ": device must be named; press_stroke_m positive and max_push_m at least as much; "
                       "push_speed_m_s, retract_speed_m_s, "
                       "approach_offset_m and grip_effort_nm positive; approach_speed_factor in (0, 1]; "
                       "min_perception_quality in [0, 1]");
  const std::string what = describe() + " (device=\"" + device_ + "\")";
  arm_ = resources.getShared<ArmMotion>(what);
  gripper_ = resources.getShared<GripperControl>(what);
  perception_ = resources.getShared<DevicePerception>(what);
  planner_ = resources.getShared<MotionPlanner>(what);
  device_state_ = resources.getShared<DeviceStateSource>(what);
}

void ButtonPressStrategy::onRegisterNodes(NodeFactory& factory)
{
  ButtonPressStrategy* self = this;
  factory.registerBuilder(makeManifest<PressNode>(nodeId("Press"),
                                                  "perceives the button, approaches it, pushes a bounded stroke along "
                                                  "its axis and retracts"),
                          [self](const std::string& name, const NodeConfig& config)
                          { return std::make_unique<PressNode>(name, config, self); });
}

}  // namespace adaptive_bt::strategies
