#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "adaptive_bt/perception.h"
#include "adaptive_bt/perception/device_perceiver.h"
#include "adaptive_bt/sim/simulator.h"
#include "adaptive_bt/sim_camera/camera_scene.h"
#include "adaptive_bt/sim_camera/wrist_camera_renderer.h"

namespace adaptive_bt::lockstep
{
/// DevicePerception in lockstep: the simulated wrist camera renders the scene, and the
/// perception classes detect the device in it, once per request (not per frame).
///
/// Timing, in simulated time (the scene's `camera:` section):
/// - request() at t: the image is the next frame, exposed at the first multiple of
///   1/rate_hz at or after t (at 15 Hz up to 67 ms later);
/// - the answer is there processing_s after the exposure (30 ms by default), so a request
///   takes between processing_s and 1/rate_hz + processing_s; state() is PENDING until then.
/// The image is rendered and detected on the first update() at or after the exposure time
/// (LockstepHost calls update() after every simulator step, so within one control period of
/// it), from the arm's joint reading then: the camera pose in link00 comes from forward
/// kinematics of the measured joints, while the image is drawn from where the camera truly is
/// (the deflected mount), as on the robot.
///
/// Faults (the scene's, active at the exposure):
/// - perception_dropout: the request FAILS ("perception dropout").
/// - wrong_detection: one tag of the requested device is reported wrongly, alternating per
///   request between a wrong pose (moved 10 cm along the tag's x and turned 0.35 rad about its
///   z) and a wrong id (another device's, or an id nobody uses).
///
/// Threading: tick thread (with the simulator); no method blocks.
class SimDevicePerception : public DevicePerception
{
public:
  /// Throws std::invalid_argument when the scene's devices cannot be modelled (a tag id twice).
  explicit SimDevicePerception(std::shared_ptr<sim::Simulator> sim);
  ~SimDevicePerception() override;

  std::string request(const std::string& device) override;
  State state() const override { return state_; }
  const DeviceObservation& result() const override { return result_; }
  void cancel() override;

  /// Takes the image once its exposure time has come and publishes the answer once its
  /// processing time has passed. Called by LockstepHost after every step.
  void update();

  /// The known devices, for messages.
  std::string deviceNames() const { return perceiver_.deviceNames(); }
  /// When the pending request's image is (or was) exposed and when its answer is due.
  double exposureTime() const { return exposure_s_; }
  double answerTime() const { return answer_s_; }
  /// The last image taken (for tests and for looking at it).
  const perception::GrayImage& lastImage() const { return image_; }

private:
  void capture();
  void corrupt(std::vector<TagObservation>& tags, const perception::DeviceModel& model);

  std::shared_ptr<sim::Simulator> sim_;
  std::vector<sim::SceneDevice> devices_;
  sim::WristCameraRenderer renderer_;
  perception::DevicePerceiver perceiver_;
  std::mt19937_64 rng_;
  uint64_t frames_taken_ = 0;
  uint64_t wrong_detections_ = 0;

  State state_ = State::IDLE;
  std::string device_;
  bool captured_ = false;
  double exposure_s_ = -1.0;
  double answer_s_ = -1.0;
  DeviceObservation pending_;
  DeviceObservation result_;
  perception::GrayImage image_;
};

}  // namespace adaptive_bt::lockstep
