#pragma once

#include <memory>

#include "adaptive_bt/hardware.h"
#include "adaptive_bt/sim_camera/camera_scene.h"
#include "adaptive_bt/sim_camera/wrist_camera_renderer.h"

namespace adaptive_bt::nodelets
{
/// SimHardware's camera exposure: a snapshot of the simulator taken on the control thread, drawn
/// by the synthetic wrist camera when developed (on the nodelet's camera thread). The snapshot is
/// a copy and the renderer is const, so developing touches nothing the control thread changes.
class SimCameraExposure : public CameraExposure
{
public:
  SimCameraExposure(std::shared_ptr<const sim::WristCameraRenderer> renderer, sim::CameraSnapshot snapshot)
      : renderer_(std::move(renderer)), snapshot_(std::move(snapshot))
  {
  }

  double stampS() const override { return snapshot_.time_s; }
  CameraImage develop() override;

private:
  std::shared_ptr<const sim::WristCameraRenderer> renderer_;
  sim::CameraSnapshot snapshot_;
};

}  // namespace adaptive_bt::nodelets
