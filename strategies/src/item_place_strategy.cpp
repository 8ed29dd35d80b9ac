#include "adaptive_bt/strategies/item_place_strategy.h"

#include "item_place_node.h"
#include "lift_and_weigh_node.h"

namespace adaptive_bt::strategies
{
std::string ItemPlaceStrategy::subtreeXml() const
{
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"" + subtreeId() + "\"><" + nodeId("Place") +
         " speed_factor=\"{parameter}\" item=\"" + item_port_ + "\"/></BehaviorTree></root>";
}

Eigen::Vector3d ItemPlaceStrategy::nextDropPointBase() const
{
  return place_position_base_ + double(placed_ % slots_) * slot_step_base_;
}

void ItemPlaceStrategy::onConfigure(const ParameterMap& params, const ResourceRegistry& resources)
{
  arm_ = resources.getShared<ArmMotion>(describe());
  gripper_ = resources.getShared<GripperControl>(describe());
  joints_ = resources.getShared<JointStateSource>(describe());
  planner_ = resources.getShared<MotionPlanner>(describe());
  snapshots_ = resources.getShared<EffortSnapshots>(describe());
  item_port_ = params.get<std::string>("item", item_port_);
  const auto place = params.require<std::vector<double>>("place_position_base");
  if (place.size() != 3)
    throw RuntimeError(describe() + ": place_position_base must be x;y;z (m, the arm's base frame), got " +
                       std::to_string(place.size()) + " values");
  place_position_base_ = Eigen::Vector3d(place[0], place[1], place[2]);
  const auto step = params.get<std::vector<double>>("slot_step_base", { 0.0, 0.0, 0.0 });
  if (step.size() != 3)
    throw RuntimeError(describe() + ": slot_step_base must be dx;dy;dz (m), got " + std::to_string(step.size()) +
                       " values");
  slot_step_base_ = Eigen::Vector3d(step[0], step[1], step[2]);
  slots_ = params.get<int>("slots", slots_);
  carry_height_m_ = params.get<double>("carry_height_m", carry_height_m_);
  retract_m_ = params.get<double>("retract_m", carry_height_m_);
  max_speed_factor_ = params.get<double>("max_speed_factor", max_speed_factor_);
  max_linear_speed_m_s_ = params.get<double>("max_linear_speed_m_s", max_linear_speed_m_s_);
  lift_m_ = params.get<double>("lift_m", lift_m_);
  lift_speed_m_s_ = params.get<double>("lift_speed_m_s", lift_speed_m_s_);
  post_lift_snapshot_ = params.get<std::string>("post_lift_snapshot", post_lift_snapshot_);
  snapshot_readings_ = params.get<int>("snapshot_readings", snapshot_readings_);
  settle_s_ = params.get<double>("settle_s", settle_s_);
  if (slots_ < 1 || !(carry_height_m_ > 0.0) || !(retract_m_ > 0.0) || !(max_speed_factor_ > 0.0) ||
      max_speed_factor_ > 1.0 || !(max_linear_speed_m_s_ > 0.0) || !(lift_m_ > 0.0) || !(lift_speed_m_s_ > 0.0) ||
      snapshot_readings_ < 1 || settle_s_ < 0.0)
    throw RuntimeError(describe() +
                       ": need settle_s not negative; slots and snapshot_readings at least 1; "
                       "carry_height_m, retract_m, max_linear_speed_m_s, lift_m and lift_speed_m_s positive; "
                       "max_speed_factor in (0, 1]");
  if (!range_.continuous)
    throw RuntimeError(describe() + ": the place's speed factor is a continuous parameter: give parameter_min (a_L)");
}

void ItemPlaceStrategy::onRegisterNodes(NodeFactory& factory)
{
  ItemPlaceStrategy* self = this;
  factory.registerBuilder(
      makeManifest<ItemPlaceNode>(nodeId("Place"),
                                  "carries the held item to the basket at the selected speed factor, "
                                  "releases it and retracts"),
      [self](const std::string& name, const NodeConfig& config)
      { return std::make_unique<ItemPlaceNode>(name, config, self); });
  factory.registerBuilder(
      makeManifest<LiftAndWeighNode>(
          nodeId("LiftAndWeigh"), "lifts the held item above where it was grasped and records the post-lift efforts"),
      [self](const std::string& name, const NodeConfig& config)
      { return std::make_unique<LiftAndWeighNode>(name, config, self); });
}

}  // namespace adaptive_bt::strategies
