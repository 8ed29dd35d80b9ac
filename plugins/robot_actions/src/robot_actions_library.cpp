#include "adaptive_bt/robot_actions/robot_actions_library.h"

#include "adaptive_bt/core/exceptions.h"
#include "adaptive_bt/core/node_manifest.h"
#include "adaptive_bt/robot_actions/gripper_node.h"
#include "adaptive_bt/robot_actions/is_grasping_node.h"
#include "adaptive_bt/robot_actions/move_arm_to_joints_node.h"
#include "adaptive_bt/robot_actions/stop_arm_node.h"
#include "adaptive_bt/robot_actions/walk_base_node.h"

namespace adaptive_bt::robot_actions
{
namespace
{
/// Registers `manifest`: built with the resource when the host provides it; otherwise the build
/// (the tree's load) fails naming the node and the missing type.
template <typename Resource, typename Make>
void registerWith(NodeFactory& factory, const ResourceRegistry& resources, const NodeManifest& manifest, Make make)
{
  std::shared_ptr<Resource> resource;
  std::string missing;
  try
  {
    resource = resources.getShared<Resource>("node " + manifest.registration_id);
  }
  catch (const MissingResourceError& ex)
  {
    missing = ex.what();
  }
  factory.registerBuilder(
      manifest,
      [resource, missing, make](const std::string& name, const NodeConfig& config) -> std::unique_ptr<TreeNode>
      {
        if (!resource)
          throw RuntimeError(config.path + ": " + missing);
        return make(name, config, resource);
      });
}
}  // namespace

void RobotActionsLibrary::onRegisterNodes(NodeFactory& factory, const ResourceRegistry& resources)
{
  registerWith<ArmMotion>(
      factory, resources,
      makeManifest<MoveArmToJointsNode>("adaptive_bt.MoveArmToJoints",
                                        "moves the arm to joint positions; halting cancels the motion"),
      [](const std::string& n, const NodeConfig& c, std::shared_ptr<ArmMotion> arm)
      { return std::make_unique<MoveArmToJointsNode>(n, c, std::move(arm)); });
  registerWith<ArmMotion>(factory, resources,
                          makeManifest<StopArmNode>("adaptive_bt.StopArm", "stops the arm's motion"),
                          [](const std::string& n, const NodeConfig& c, std::shared_ptr<ArmMotion> arm)
                          { return std::make_unique<StopArmNode>(n, c, std::move(arm)); });
  for (const bool close : { false, true })
  {
    NodeManifest m =
        makeManifest<GripperNode>(close ? "adaptive_bt.CloseGripper" : "adaptive_bt.OpenGripper",
                                  close ? "closes the gripper; FAILURE when nothing is held" : "opens the gripper");
    m.ports = GripperNode::providedPorts(close);
    registerWith<GripperControl>(factory, resources, m,
                                 [close](const std::string& n, const NodeConfig& c, std::shared_ptr<GripperControl> g)
                                 { return std::make_unique<GripperNode>(n, c, std::move(g), close); });
  }
  registerWith<GripperControl>(
      factory, resources, makeManifest<IsGraspingNode>("adaptive_bt.IsGrasping", "SUCCESS while something is held"),
      [](const std::string& n, const NodeConfig& c, std::shared_ptr<GripperControl> g)
      { return std::make_unique<IsGraspingNode>(n, c, std::move(g)); });
  registerWith<BaseMotion>(
      factory, resources,
      makeManifest<WalkBaseNode>("adaptive_bt.WalkBaseTo", "walks the base to a planar pose; halting stops it"),
      [](const std::string& n, const NodeConfig& c, std::shared_ptr<BaseMotion> base)
      { return std::make_unique<WalkBaseNode>(n, c, std::move(base)); });
}

}  // namespace adaptive_bt::robot_actions
