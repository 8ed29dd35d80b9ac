#include "wrist_device_state_provider.h"

#include <pluginlib/class_list_macros.hpp>

#include "adaptive_bt/sim/scene.h"
#include "resources/wrist_device_state_source.h"

namespace adaptive_bt::nodelets
{
void WristDeviceStateProvider::onProvide(ros::NodeHandle&, ros::NodeHandle& private_handle, ResourceRegistry& resources)
{
  const std::string where = private_handle.getNamespace() + "/";
  std::string device, scene;
  private_handle.getParam("device", device);
  Eigen::Vector3d axis_base = Eigen::Vector3d::Zero();
  std::vector<double> axis_list;
  if (private_handle.getParam("axis", axis_list))
  {
    if (axis_list.size() != 3)
      throw RuntimeError(where + "axis has " + std::to_string(axis_list.size()) +
                         " values; expected [x, y, z] in the arm's base frame");
    axis_base = Eigen::Vector3d(axis_list[0], axis_list[1], axis_list[2]);
    if (!axis_base.allFinite() || !(axis_base.norm() > 0.0))
      throw RuntimeError(where + "axis must be a finite, non-zero vector");
  }
  else if (private_handle.getParam("scene", scene))
  {
    if (device.empty())
      throw RuntimeError(where + "device is not set; expected the name of the scene's valve");
    try
    {
      axis_base = sim::valveAxisInArmBase(sim::loadScene(scene), device);
    }
    catch (const std::exception& ex)
    {
      throw RuntimeError(where + "scene " + scene + ": " + ex.what());
    }
  }
  else
    throw RuntimeError(where + "scene (with " + where + "device) or " + where +
                       "axis is not set; expected the valve's closing axis");
  const sim::ArmModel z1 = sim::ArmModel::z1();
  std::vector<std::string> joint_names;
  for (const auto& j : z1.joints())
    joint_names.push_back(j.name);
  resources.add<DeviceStateSource>(std::make_shared<WristDeviceStateSource>(
      resources.getShared<JointStateSource>(describe()), resources.getShared<GripperControl>(describe()),
      std::move(joint_names), sim::WristValveTracker(z1, axis_base)));
}

}  // namespace adaptive_bt::nodelets

PLUGINLIB_EXPORT_CLASS(adaptive_bt::nodelets::WristDeviceStateProvider, adaptive_bt::ResourceProvider)
