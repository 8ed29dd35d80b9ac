#include "adaptive_bt/lockstep/sim_device_perception.h"

#include <cmath>

namespace adaptive_bt::lockstep
{
namespace
{
constexpr double kWrongShiftM = 0.10;  // beyond the hub search (3 cm): the handle cannot undo it
constexpr double kWrongTurnRad = 0.35;
constexpr int kTag36h11Codes = 587;
}  // namespace

SimDevicePerception::SimDevicePerception(std::shared_ptr<sim::Simulator> sim)
    : sim_(std::move(sim)),
      devices_(sim::sceneDevices(sim_->config())),
      renderer_(sim_->config().camera, sim_->config().seed),
      perceiver_(sim::deviceModels(devices_), renderer_.intrinsics()),
      rng_(sim_->config().seed ^ 0x5eedf00dULL)
{
}

SimDevicePerception::~SimDevicePerception() = default;

std::string SimDevicePerception::request(const std::string& device)
{
  if (!perceiver_.find(device))
    return "unknown device '" + device + "'; the scene's camera can perceive " + perceiver_.deviceNames();
  const double rate_hz = sim_->config().camera.rate_hz;
  const double now = sim_->now();
  // The next frame: the first multiple of the frame period at or after now (1e-9: a request
  // exactly on a frame takes that frame, despite rounding).
  const double frame = std::ceil(now * rate_hz - 1e-9);
  device_ = device;
  exposure_s_ = frame / rate_hz;
  answer_s_ = exposure_s_ + sim_->config().camera.processing_s;
  captured_ = false;
  state_ = State::PENDING;
  update();
  return "";
}

void SimDevicePerception::cancel()
{
  if (state_ == State::PENDING)
    state_ = State::CANCELED;
}

void SimDevicePerception::update()
{
  if (state_ != State::PENDING)
    return;
  const double now = sim_->now() + 1e-9;
  if (!captured_ && now >= exposure_s_)
    capture();
  if (captured_ && now >= answer_s_)
  {
    result_ = pending_;
    state_ = result_.found ? State::SUCCEEDED : State::FAILED;
  }
}

void SimDevicePerception::capture()
{
  captured_ = true;
  ++frames_taken_;
  pending_ = DeviceObservation();
  pending_.device = device_;
  pending_.stamp_s = sim_->now();
  if (sim_->perceptionDropout())
  {
    pending_.message = "perception dropout (a scene fault): no image";
    return;
  }
  const auto& reading = sim_->reading();
  const Eigen::Index dof = Eigen::Index(sim_->arm().dof());
  if (!reading.published || reading.position_rad.size() < dof || !reading.position_rad.head(dof).allFinite())
  {
    pending_.message = "no valid joint reading at the exposure: the camera's pose in link00 is unknown";
    return;
  }
  const uint64_t frame_index = uint64_t(std::llround(exposure_s_ * sim_->config().camera.rate_hz));
  image_ = renderer_.render(sim::takeSnapshot(*sim_, devices_, frame_index));
  const Eigen::Isometry3d base_T_camera =
      sim::cameraInArmBase(sim_->arm(), sim_->config().camera, reading.position_rad.head(dof));
  std::vector<TagObservation> tags = perceiver_.detectTags(image_, device_);
  if (sim_->wrongDetection())
    corrupt(tags, *perceiver_.find(device_));
  pending_ = perceiver_.observe(device_, tags, image_, base_T_camera);
}

void SimDevicePerception::corrupt(std::vector<TagObservation>& tags, const perception::DeviceModel& model)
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

}  // namespace adaptive_bt::lockstep
