#pragma once

#include <memory>

#include "adaptive_bt/hardware.h"
#include "adaptive_bt/sim/simulator.h"
#include "adaptive_bt/sim_camera/camera_scene.h"
#include "adaptive_bt/sim_camera/wrist_camera_renderer.h"

namespace adaptive_bt::nodelets
{
/// The simulator as hardware (`adaptive_bt/SimHardware`), with the scene's wrist camera: an
/// exposure is a snapshot of the simulator (SimCameraExposure), drawn by the synthetic camera
/// (`adaptive_bt_sim_camera`) when the nodelet develops it on its camera thread.
/// \code
///   scene: /path/to/scene.yaml     (required)
///   seed: 1                        overrides the scene's seed when given
/// \endcode
class SimHardware : public Hardware
{
public:
  double controlPeriodS() const override { return sim_->dt(); }
  bool isSimulated() const override { return true; }
  void read(HardwareState& state) override;
  void write() override { sim_->step(); }
  std::string startTrajectory(const std::vector<std::string>& joint_names,
                              const std::vector<std::vector<double>>& positions,
                              const std::vector<double>& times_from_start_s) override;
  void stopTrajectory() override;
  TrajectoryStatus trajectoryStatus() const override;
  void commandGripper(bool close, double max_effort_nm) override { sim_->commandGripper(close, max_effort_nm); }
  bool isGrasping() const override { return sim_->graspKind() != sim::Simulator::GraspKind::NONE; }
  double gripperPosition() const override { return sim_->gripperAngle(); }
  double navigateTo(double x_m, double y_m, double yaw_rad) override;
  void stopNavigation() override { sim_->base().stopWalking(); }
  bool isNavigating() const override { return sim_->base().isWalking(); }
  std::vector<NamedFrame> frames() const override;

  bool hasCamera() const override { return true; }
  CameraCalibration cameraCalibration() const override;
  std::unique_ptr<CameraExposure> exposeCamera() override;

  sim::Simulator& simulator() { return *sim_; }

protected:
  void onInitialize(const ParameterMap& params, const ResourceRegistry& resources) override;

private:
  std::unique_ptr<sim::Simulator> sim_;
  std::vector<sim::SceneDevice> devices_;  ///< what the camera draws, from the scene, once
  std::shared_ptr<const sim::WristCameraRenderer> renderer_;
};

}  // namespace adaptive_bt::nodelets
