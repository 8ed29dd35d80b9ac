// Perception speed on one core: detection plus handle angle on one 848 × 480 image of the
// synthetic wrist camera (target < 10 ms, issue 8), and what drawing the image costs.

#include <benchmark/benchmark.h>

#include "adaptive_bt/perception/device_perceiver.h"
#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/sim_camera/camera_scene.h"
#include "adaptive_bt/sim_camera/wrist_camera_renderer.h"

namespace
{
using namespace adaptive_bt;

/// The needle valve 0.5 m away, 20° off its axis, noisy, its T-bar at 1 rad.
struct NeedleValveView
{
  sim::SceneConfig scene = sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml");
  std::vector<sim::SceneDevice> devices = sim::sceneDevices(scene);
  sim::WristCameraRenderer camera { scene.camera, scene.seed };
  sim::CameraSnapshot snapshot;

  NeedleValveView()
  {
    const sim::SceneDevice& d = devices.front();
    const Eigen::Vector3d dir =
        Eigen::AngleAxisd(20.0 * M_PI / 180.0, d.world_T_device.linear().col(1)) * d.world_T_device.linear().col(2);
    snapshot.world_T_camera =
        sim::opticalFrameLookingAt(d.world_T_device.translation() + 0.5 * dir, d.world_T_device.translation());
    snapshot.devices = devices;
    snapshot.handle_angle_rad.assign(devices.size(), 1.0);
    snapshot.push_m.assign(devices.size(), 0.0);
  }
};

void BM_DetectTags848x480(benchmark::State& state)
{
  NeedleValveView view;
  const perception::GrayImage image = view.camera.render(view.snapshot);
  perception::DevicePerceiver perceiver(sim::deviceModels(view.devices), view.camera.intrinsics());
  for (auto _ : state)
  {
    DeviceObservation obs = perceiver.perceive("needle_valve", image, Eigen::Isometry3d::Identity());
    if (!obs.found || obs.handle_symmetry_rad == 0.0)
    {
      state.SkipWithError(("the valve or its handle was not perceived: " + obs.message).c_str());
      break;
    }
    benchmark::DoNotOptimize(obs);
  }
}
BENCHMARK(BM_DetectTags848x480)->Unit(benchmark::kMillisecond);

void BM_HandleAngle(benchmark::State& state)
{
  NeedleValveView view;
  const perception::GrayImage image = view.camera.render(view.snapshot);
  perception::HandleAngleEstimator estimator(view.devices.front().handle);
  const Eigen::Isometry3d camera_T_device =
      view.snapshot.world_T_camera.inverse() * view.devices.front().world_T_device;
  for (auto _ : state)
    benchmark::DoNotOptimize(estimator.estimate(image, view.camera.intrinsics(), camera_T_device));
}
BENCHMARK(BM_HandleAngle)->Unit(benchmark::kMillisecond);

void BM_RenderWristCamera848x480(benchmark::State& state)
{
  NeedleValveView view;
  for (auto _ : state)
  {
    ++view.snapshot.frame_index;
    benchmark::DoNotOptimize(view.camera.render(view.snapshot));
  }
}
BENCHMARK(BM_RenderWristCamera848x480)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
