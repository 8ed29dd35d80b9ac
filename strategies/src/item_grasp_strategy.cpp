#include "adaptive_bt/strategies/item_grasp_strategy.h"

#include <limits>

#include "item_grasp_node.h"

namespace adaptive_bt::strategies
{
std::string ItemGraspStrategy::subtreeXml() const
{
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"" + subtreeId() + "\"><" + nodeId("Grasp") + " item=\"" +
         item_port_ + "\" grasp_position=\"" + grasp_position_port_ + "\"/></BehaviorTree></root>";
}

bool ItemGraspStrategy::selectItem(const std::string& item)
{
  const auto it = grip_limits_n_.find(item);
  if (it == grip_limits_n_.end())
    return false;
  item_ = item;
  grip_limit_n_ = it->second;
  current_limits_ = limits_;
  current_limits_.push_back({ gripper_joint_, grip_limit_n_ * jaw_lever_m_ });
  return true;
}

std::string ItemGraspStrategy::knownItems() const
{
  std::string out;
  for (const auto& [name, limit] : grip_limits_n_)
    out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "none" : out;
}

void ItemGraspStrategy::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  arm_ = resources.getShared<ArmMotion>(describe());
  gripper_ = resources.getShared<GripperControl>(describe());
  joints_ = resources.getShared<JointStateSource>(describe());
  perception_ = resources.getShared<DevicePerception>(describe());
  planner_ = resources.getShared<MotionPlanner>(describe());
  snapshots_ = resources.getShared<EffortSnapshots>(describe());
  item_port_ = params.get<std::string>("item", item_port_);
  grasp_position_port_ = params.get<std::string>("grasp_position", grasp_position_port_);
  for (const std::string& entry : params.require<std::vector<std::string>>("grip_limits_n"))
  {
    const size_t colon = entry.find(':');
    double limit_n = 0.0;
    try
    {
      limit_n = colon == std::string::npos ? 0.0 : std::stod(entry.substr(colon + 1));
    }
    catch (const std::exception&)
    {
      limit_n = 0.0;
    }
    if (colon == 0 || colon == std::string::npos || !(limit_n > 0.0))
      throw RuntimeError(describe() + ": grip_limits_n entry '" + entry +
                         "' is not item:limit with a positive limit in N (e.g. orange:30)");
    grip_limits_n_[entry.substr(0, colon)] = limit_n;
  }
  view_q_ = params.require<std::vector<double>>("view_q");
  if (view_q_.size() != arm_->jointNames().size())
    throw RuntimeError(describe() + ": view_q has " + std::to_string(view_q_.size()) + " positions; the arm has " +
                       std::to_string(arm_->jointNames().size()) + " joints");
  gripper_joint_ = params.get<std::string>("gripper_joint", gripper_joint_);
  grip_safety_factor_ = params.get<double>("grip_safety_factor", grip_safety_factor_);
  jaw_lever_m_ = params.get<double>("jaw_lever_m", jaw_lever_m_);
  grip_ramp_nm_s_ = params.get<double>("grip_ramp_nm_s", grip_ramp_nm_s_);
  grip_ramp_start_nm_ = params.get<double>("grip_ramp_start_nm", grip_ramp_start_nm_);
  approach_offset_m_ = params.get<double>("approach_offset_m", approach_offset_m_);
  approach_speed_factor_ = params.get<double>("approach_speed_factor", approach_speed_factor_);
  grasp_speed_m_s_ = params.get<double>("grasp_speed_m_s", grasp_speed_m_s_);
  min_perception_quality_ = params.get<double>("min_perception_quality", min_perception_quality_);
  pre_lift_snapshot_ = params.get<std::string>("pre_lift_snapshot", pre_lift_snapshot_);
  snapshot_readings_ = params.get<int>("snapshot_readings", snapshot_readings_);
  hold_timeout_s_ = params.get<double>("hold_timeout_s", hold_timeout_s_);
  settle_s_ = params.get<double>("settle_s", settle_s_);
  if (!(grip_safety_factor_ >= 1.0) || !(jaw_lever_m_ > 0.0) || !(grip_ramp_nm_s_ > 0.0) ||
      !(grip_ramp_start_nm_ > 0.0) || !(approach_offset_m_ > 0.0) || !(approach_speed_factor_ > 0.0) ||
      approach_speed_factor_ > 1.0 || !(grasp_speed_m_s_ > 0.0) || min_perception_quality_ < 0.0 ||
      min_perception_quality_ > 1.0 || snapshot_readings_ < 1 || !(hold_timeout_s_ > 0.0) || settle_s_ < 0.0)
    throw RuntimeError(describe() +
                       ": need grip_safety_factor >= 1; jaw_lever_m, grip_ramp_nm_s, grip_ramp_start_nm, "
                       "approach_offset_m, grasp_speed_m_s and hold_timeout_s positive; approach_speed_factor in "
                       "(0, 1]; min_perception_quality in [0, 1]; snapshot_readings at least 1; settle_s not negative");
  // The gripper is always in the list (EffortLimitCondition indexes a strategy's joints once);
  // its limit is infinite until an item is selected.
  current_limits_ = limits_;
  current_limits_.push_back({ gripper_joint_, std::numeric_limits<double>::infinity() });
}

void ItemGraspStrategy::onRegisterNodes(NodeFactory& factory)
{
  ItemGraspStrategy* self = this;
  factory.registerBuilder(
      makeManifest<ItemGraspNode>(nodeId("Grasp"),
                                  "perceives a grocery item, approaches, grasps and closes up to its safe grip"),
      [self](const std::string& name, const NodeConfig& config)
      { return std::make_unique<ItemGraspNode>(name, config, self); });
}

}  // namespace adaptive_bt::strategies
