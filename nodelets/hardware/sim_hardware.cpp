#include "sim_hardware.h"

#include <cmath>

#include "adaptive_bt/lockstep/motion_state.h"
#include "adaptive_bt/sim/scene.h"
#include "sim_camera_exposure.h"

namespace adaptive_bt::nodelets
{
void SimHardware::onInitialize(const ParameterMap& params, const ResourceRegistry&)
{
  const std::string scene_path = params.require<std::string>("scene");
  sim::SceneConfig scene;
  try
  {
    scene = sim::loadScene(scene_path);
  }
  catch (const std::exception& ex)
  {
    throw RuntimeError(describe() + ": " + ex.what());
  }
  if (params.has("seed"))
    scene.seed = params.get<uint64_t>("seed", scene.seed);
  sim_ = std::make_unique<sim::Simulator>(std::move(scene));
  devices_ = sim::sceneDevices(sim_->config());
  renderer_ = std::make_shared<const sim::WristCameraRenderer>(sim_->config().camera, sim_->config().seed);
}

void SimHardware::read(HardwareState& s)
{
  const auto& r = sim_->reading();
  s.stamp_s = r.stamp_s;
  s.joint_names = r.names;
  s.position_rad.assign(r.position_rad.data(), r.position_rad.data() + r.position_rad.size());
  s.velocity_rad_s.assign(r.velocity_rad_s.data(), r.velocity_rad_s.data() + r.velocity_rad_s.size());
  s.effort_nm.assign(r.effort_nm.data(), r.effort_nm.data() + r.effort_nm.size());
  s.published = r.published;
  s.estop_engaged = false;
  for (const auto& e : sim_->config().estops)
    s.estop_engaged = s.estop_engaged || sim_->estop(e.params.name).isLatched();
}

std::string SimHardware::startTrajectory(const std::vector<std::string>& names,
                                         const std::vector<std::vector<double>>& positions,
                                         const std::vector<double>& times)
{
  const auto& joints = sim_->arm().joints();
  if (positions.size() != times.size())
    return "positions and times differ in length";
  // Map the goal's joint order onto the arm's; every arm joint must be named once.
  std::vector<int> index(joints.size(), -1);
  for (size_t k = 0; k < names.size(); ++k)
  {
    size_t j = 0;
    while (j < joints.size() && joints[j].name != names[k])
      ++j;
    if (j == joints.size())
    {
      std::string known;
      for (const auto& jp : joints)
        known += (known.empty() ? "" : ", ") + jp.name;
      return "unknown joint '" + names[k] + "'; the arm's joints are " + known;
    }
    if (index[j] >= 0)
      return "joint '" + names[k] + "' is named twice";
    index[j] = int(k);
  }
  for (size_t j = 0; j < joints.size(); ++j)
    if (index[j] < 0)
      return "the goal does not name joint '" + joints[j].name + "'";
  std::vector<sim::TrajectoryPoint> points;
  for (size_t p = 0; p < positions.size(); ++p)
  {
    if (positions[p].size() != names.size())
      return "point " + std::to_string(p) + " has " + std::to_string(positions[p].size()) + " positions for " +
             std::to_string(names.size()) + " joints";
    sim::TrajectoryPoint tp;
    tp.q.resize(Eigen::Index(joints.size()));
    for (size_t j = 0; j < joints.size(); ++j)
      tp.q[Eigen::Index(j)] = positions[p][size_t(index[j])];
    tp.time_from_start_s = times[p];
    points.push_back(std::move(tp));
  }
  return sim_->startTrajectory(points);
}

void SimHardware::stopTrajectory()
{
  sim_->executor().cancel();
}

TrajectoryStatus SimHardware::trajectoryStatus() const
{
  auto& ex = sim_->executor();
  TrajectoryStatus s;
  s.state = lockstep::toMotionState(ex.state());
  s.progress = ex.progress(sim_->now());
  s.peak_effort_nm.assign(ex.peak_effort_nm.data(), ex.peak_effort_nm.data() + ex.peak_effort_nm.size());
  s.message = ex.abortReason();
  s.not_arrived = ex.abortCause() == sim::TrajectoryExecutor::AbortCause::NOT_ARRIVED;
  return s;
}

double SimHardware::navigateTo(double x, double y, double yaw)
{
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw))
    throw RuntimeError("navigateTo: the goal is not a finite pose");
  const double z = sim_->base().nominalPose().translation().z();
  return sim_->base().walkTo(Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

std::vector<NamedFrame> SimHardware::frames() const
{
  std::vector<NamedFrame> out;
  auto& sim = *sim_;
  out.push_back({ "world", "base", sim.base().nominalPose() });
  out.push_back({ "base", "link00", Eigen::Isometry3d(Eigen::Translation3d(sim.base().params().arm_mount_m)) });
  const auto f = sim.arm().frames(sim.q());
  for (size_t i = 0; i + 1 < f.size(); ++i)
    out.push_back({ "link00", "link0" + std::to_string(i + 1), f[i] });
  out.push_back({ "link00", "tool", f.back() });
  // The camera's frames are fixed to its link: the nodelet broadcasts them once, as static
  // transforms, from cameraCalibration().
  for (const auto& v : sim.config().valves)
  {
    Eigen::Isometry3d handle =
        Eigen::Translation3d(v.hub_world) * Eigen::AngleAxisd(sim.valve(v.params.name).angle(), v.axis_world);
    out.push_back({ "world", v.params.name + "_handle", handle });
  }
  for (const auto& e : sim.config().estops)
    out.push_back({ "world", e.params.name + "_head", Eigen::Isometry3d(Eigen::Translation3d(e.cap_world)) });
  return out;
}

CameraCalibration SimHardware::cameraCalibration() const
{
  const sim::WristCameraParams& camera = sim_->config().camera;
  const perception::CameraIntrinsics k = sim::cameraIntrinsics(camera);
  CameraCalibration c;
  c.parent_frame = camera.parent;
  c.body_frame = "wrist_camera";
  c.optical_frame = "wrist_camera_optical";
  c.parent_T_body = Eigen::Translation3d(camera.xyz_m) *
                    Eigen::AngleAxisd(camera.rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(camera.rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(camera.rpy_rad.x(), Eigen::Vector3d::UnitX());
  c.body_T_optical = c.parent_T_body.inverse() * camera.parentToOptical();
  c.width_px = k.width;
  c.height_px = k.height;
  c.fx_px = k.fx;
  c.fy_px = k.fy;
  c.cx_px = k.cx;
  c.cy_px = k.cy;
  c.max_rate_hz = camera.rate_hz;
  return c;
}

std::unique_ptr<CameraExposure> SimHardware::exposeCamera()
{
  // The frame's index seeds its noise and lighting, as in lockstep (SimDevicePerception).
  const uint64_t frame_index = uint64_t(std::llround(sim_->now() * sim_->config().camera.rate_hz));
  return std::make_unique<SimCameraExposure>(renderer_, sim::takeSnapshot(*sim_, devices_, frame_index));
}

}  // namespace adaptive_bt::nodelets
