#include "adaptive_bt/lockstep/sim_device_perception.h"

#include <cmath>

namespace adaptive_bt::lockstep
{
SimDevicePerception::SimDevicePerception(std::shared_ptr<sim::Simulator> sim)
    : sim_(std::move(sim)),
      devices_(sim::sceneDevices(sim_->config())),
      renderer_(sim_->config().camera, sim_->config().seed),
      perceiver_(devices_, renderer_.intrinsics(), sim_->config().seed)
{
}

SimDevicePerception::~SimDevicePerception() = default;

std::string SimDevicePerception::request(const std::string& device)
{
  if (auto why = perceiver_.checkDevice(device); !why.empty())
    return why;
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
    pending_ = sim::ScenePerceiver::dropout(device_, sim_->now());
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
  pending_ = perceiver_.perceive(device_, image_, base_T_camera, sim_->wrongDetection());
}

}  // namespace adaptive_bt::lockstep
