#include "adaptive_bt/sim_camera/camera_scene.h"

#include <stdexcept>

#include "adaptive_bt/sim/device_frame.h"

namespace adaptive_bt::sim
{
namespace
{
double wallDepth(const SceneDevice& d)
{
  if (d.tags.empty())
    return d.body_depth_m + 0.03;
  const Eigen::Vector3d in_device = d.world_T_device.inverse() * d.tags.front().pose_world.translation();
  return std::max(0.0, -in_device.z());
}
}  // namespace

std::vector<SceneDevice> sceneDevices(const SceneConfig& scene)
{
  std::vector<SceneDevice> out;
  for (const auto& v : scene.valves)
  {
    SceneDevice d;
    d.name = v.params.name;
    d.kind = SceneDevice::Kind::VALVE;
    d.tags = tagsAttachedTo(scene, d.name);
    d.world_T_device = deviceFrameWorld(v.hub_world, v.axis_world, d.tags);
    d.handle.kind =
        v.params.handle == "handwheel" ? perception::HandleModel::Kind::WHEEL : perception::HandleModel::Kind::T_BAR;
    d.handle.radius_m = v.params.handle_radius_m;
    d.handle.width_m = v.params.handle_width_m;
    d.handle.spokes = d.handle.kind == perception::HandleModel::Kind::WHEEL ? v.params.spokes : 0;
    d.handle.brighter_than_background = true;  // bare metal on a painted body, as drawn
    // The body behind the handle: a needle valve's block (SIM_PARAMS §2.1: 65 × 50 mm), a
    // globe valve's yoke (a column 40 mm wide, along the device's y: up when the tag's x is
    // horizontal) well behind its wheel.
    if (d.handle.kind == perception::HandleModel::Kind::T_BAR)
    {
      d.body_half_m = { 0.0325, 0.025 };
      d.body_depth_m = 0.03;
    }
    else
    {
      d.body_half_m = { 0.02, 0.14 };
      d.body_depth_m = 0.05;
    }
    d.wall_depth_m = wallDepth(d);
    out.push_back(d);
  }
  for (const auto& e : scene.estops)
  {
    SceneDevice d;
    d.name = e.params.name;
    d.kind = SceneDevice::Kind::ESTOP;
    d.tags = tagsAttachedTo(scene, d.name);
    d.world_T_device = deviceFrameWorld(e.cap_world, e.axis_out_world, d.tags);
    d.head_radius_m = 0.5 * e.params.head_dia_m;
    d.body_half_m = { 0.03, 0.03 };  // the 60 × 60 mm station (SIM_PARAMS §2.1)
    d.body_depth_m = 0.025;
    d.wall_depth_m = wallDepth(d);
    out.push_back(d);
  }
  for (const auto& item : scene.items)
  {
    SceneDevice d;
    d.name = item.params.name;
    d.kind = SceneDevice::Kind::ITEM;
    d.tags = tagsAttachedTo(scene, d.name);
    d.world_T_device = deviceFrameWorld(item.pose_world.translation(), Eigen::Vector3d::UnitZ(), d.tags);
    out.push_back(d);
  }
  return out;
}

std::vector<perception::DeviceModel> deviceModels(const std::vector<SceneDevice>& devices)
{
  std::vector<perception::DeviceModel> out;
  for (const auto& d : devices)
  {
    perception::DeviceModel m;
    m.name = d.name;
    m.handle = d.handle;
    for (const auto& tag : d.tags)
      m.tags.push_back({ tag.id, tag.size_m, d.world_T_device.inverse() * tag.pose_world });
    out.push_back(m);
  }
  return out;
}

perception::CameraIntrinsics cameraIntrinsics(const WristCameraParams& camera)
{
  return perception::CameraIntrinsics::fromFieldOfView(camera.width_px, camera.height_px, camera.h_fov_rad,
                                                       camera.v_fov_rad);
}

Eigen::Isometry3d cameraInArmBase(const ArmModel& arm, const WristCameraParams& camera, const Eigen::VectorXd& q)
{
  const int index = camera.parentFrameIndex();
  if (index < 0 || index > int(arm.dof()))
    throw std::invalid_argument("camera: parent '" + camera.parent + "' is not a link of the arm (link00 to link0" +
                                std::to_string(arm.dof()) + ")");
  const Eigen::Isometry3d parent = index == 0 ? Eigen::Isometry3d::Identity() : arm.frames(q)[size_t(index - 1)];
  return parent * camera.parentToOptical();
}

Eigen::Isometry3d opticalFrameLookingAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                                        const Eigen::Vector3d& up)
{
  const Eigen::Vector3d forward = target - eye;
  if (forward.norm() < 1e-9)
    throw std::invalid_argument("opticalFrameLookingAt: the eye and the target coincide");
  const Eigen::Vector3d z = forward.normalized();
  const Eigen::Vector3d right = z.cross(up);
  if (right.norm() < 1e-9)
    throw std::invalid_argument("opticalFrameLookingAt: the view is along the up direction");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = right.normalized();
  t.linear().col(1) = z.cross(t.linear().col(0));
  t.linear().col(2) = z;
  t.translation() = eye;
  return t;
}

CameraSnapshot takeSnapshot(Simulator& sim, const std::vector<SceneDevice>& devices, uint64_t frame_index)
{
  CameraSnapshot s;
  s.time_s = sim.now();
  s.frame_index = frame_index;
  // The mount as it really is (deflected by the wrench on the base): the true tool pose
  // times the inverse of the tool in the arm base.
  const Eigen::Isometry3d world_T_arm_base = sim.toolPoseWorld() * sim.arm().toolPose(sim.q()).inverse();
  s.world_T_camera = world_T_arm_base * cameraInArmBase(sim.arm(), sim.config().camera, sim.q());
  s.devices = devices;
  for (const auto& d : devices)
  {
    if (d.kind == SceneDevice::Kind::VALVE)
    {
      s.handle_angle_rad.push_back(sim.valve(d.name).angle());
      s.push_m.push_back(0.0);
    }
    else
    {
      s.handle_angle_rad.push_back(0.0);
      s.push_m.push_back(d.kind == SceneDevice::Kind::ESTOP ? std::max(0.0, sim.estop(d.name).stroke()) : 0.0);
    }
  }
  for (const auto& tag : sim.config().tags)
  {
    bool attached = false;
    for (const auto& d : devices)
      attached = attached || tag.attached_to == d.name;
    if (!attached)
      s.loose_tags.push_back(tag);
  }
  return s;
}

}  // namespace adaptive_bt::sim
