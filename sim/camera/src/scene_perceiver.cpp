#include "adaptive_bt/sim_camera/scene_perceiver.h"

namespace adaptive_bt::sim
{
namespace
{
constexpr double kWrongShiftM = 0.10;  // beyond the hub search (3 cm): the handle cannot undo it
constexpr double kWrongTurnRad = 0.35;
constexpr int kTag36h11Codes = 587;
}  // namespace

ScenePerceiver::ScenePerceiver(const std::vector<SceneDevice>& devices, const perception::CameraIntrinsics& intrinsics,
                               uint64_t scene_seed)
    : perceiver_(deviceModels(devices), intrinsics), rng_(scene_seed ^ 0x5eedf00dULL)
{
}

std::vector<std::string> ScenePerceiver::deviceNames() const
{
  std::vector<std::string> names;
  for (const auto& d : perceiver_.devices())
    names.push_back(d.name);
  return names;
}

std::string ScenePerceiver::checkDevice(const std::string& device) const
{
  return perceiver_.find(device) ? "" : unknownDeviceMessage(device, deviceNames());
}

DeviceObservation ScenePerceiver::dropout(const std::string& device, double stamp_s)
{
  DeviceObservation obs;
  obs.device = device;
  obs.stamp_s = stamp_s;
  obs.message = "perception dropout (a scene fault): no image";
  return obs;
}

DeviceObservation ScenePerceiver::perceive(const std::string& device, const perception::GrayImage& image,
                                           const Eigen::Isometry3d& base_T_camera, bool wrong_detection)
{
  std::vector<TagObservation> tags = perceiver_.detectTags(image, device);
  if (wrong_detection)
    if (const perception::DeviceModel* model = perceiver_.find(device))
      corrupt(tags, *model);
  return perceiver_.observe(device, tags, image, base_T_camera);
}

void ScenePerceiver::corrupt(std::vector<TagObservation>& tags, const perception::DeviceModel& model)
{
  for (auto& tag : tags)
  {
    bool of_device = false;
    for (const auto& t : model.tags)
      of_device = of_device || t.id == tag.id;
    if (!of_device)
      continue;
    if (wrong_detections_++ % 2 == 0)
    {
      // A wrong pose: the corners decoded a little off, as on a reflection or a misfit quad.
      tag.pose_camera.translation() += kWrongShiftM * tag.pose_camera.linear().col(0);
      tag.pose_camera.linear() =
          tag.pose_camera.linear() * Eigen::AngleAxisd(kWrongTurnRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
    else
    {
      // A wrong id: another device's tag if there is one, else an id no device uses.
      int wrong = -1;
      for (const auto& other : perceiver_.devices())
        for (const auto& t : other.tags)
          if (wrong < 0 && other.name != model.name)
            wrong = t.id;
      for (int id = int(rng_() % kTag36h11Codes); wrong < 0; id = (id + 1) % kTag36h11Codes)
      {
        bool used = false;
        for (const auto& d : perceiver_.devices())
          for (const auto& t : d.tags)
            used = used || t.id == id;
        if (!used)
          wrong = id;
      }
      tag.id = wrong;
    }
    return;  // one tag per image
  }
}

}  // namespace adaptive_bt::sim
