#include "tf_device_state_provider.h"

#include <pluginlib/class_list_macros.hpp>

#include "adaptive_bt/sim/scene.h"

namespace adaptive_bt::nodelets
{
void TfDeviceStateProvider::onProvide(ros::NodeHandle& node_handle, ros::NodeHandle& private_handle,
                                      ResourceRegistry& resources)
{
  const std::string where = private_handle.getNamespace() + "/";
  std::string device, frame, scene, parent = "world";
  private_handle.getParam("device", device);
  private_handle.getParam("parent_frame", parent);
  if (!private_handle.getParam("frame", frame))
  {
    if (device.empty())
      throw RuntimeError(where + "device (or " + where + "frame) is not set; expected the valve's name");
    frame = device + "_handle";
  }
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  std::vector<double> axis_list;
  if (private_handle.getParam("axis", axis_list))
  {
    if (axis_list.size() != 3)
      throw RuntimeError(where + "axis has " + std::to_string(axis_list.size()) + " values; expected [x, y, z]");
    axis = Eigen::Vector3d(axis_list[0], axis_list[1], axis_list[2]);
  }
  else if (private_handle.getParam("scene", scene))
  {
    sim::SceneConfig config;
    try
    {
      config = sim::loadScene(scene);
    }
    catch (const std::exception& ex)
    {
      throw RuntimeError(where + "scene: " + ex.what());
    }
    std::string valves;
    for (const auto& v : config.valves)
    {
      valves += (valves.empty() ? "" : ", ") + v.params.name;
      if (v.params.name == device)
        axis = v.axis_world;
    }
    if (axis.norm() == 0.0)
      throw RuntimeError(where + "device: the scene " + scene + " has no valve '" + device +
                         "'; its valves: " + (valves.empty() ? std::string("(none)") : valves));
  }
  else
    throw RuntimeError(where + "axis (or " + where + "scene with " + where + "device) is not set; expected the " +
                       "valve's closing axis in " + parent);
  if (!(axis.norm() > 0.0) || !axis.allFinite())
    throw RuntimeError(where + "axis must be a non-zero vector");
  source_ = std::make_shared<TfDeviceStateSource>(parent, frame, axis);
  auto source = source_;
  tf_sub_ = node_handle.subscribe<tf2_msgs::TFMessage>(
      "/tf", 20, [source](const tf2_msgs::TFMessage::ConstPtr& m) { source->update(m); });
  resources.add<DeviceStateSource>(source_);
}

}  // namespace adaptive_bt::nodelets

PLUGINLIB_EXPORT_CLASS(adaptive_bt::nodelets::TfDeviceStateProvider, adaptive_bt::ResourceProvider)
