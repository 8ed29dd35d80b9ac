// One control step of the simulator (issue 4: under 2 µs for the arm plus a device, i.e. at
// least 1000x faster than the Z1's 2 ms control period).

#include <benchmark/benchmark.h>

#include <cmath>

#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/sim/simulator.h"

using namespace adaptive_bt::sim;

namespace
{
/// The arm following a trajectory, nothing grasped.
void BM_SimStep(benchmark::State& state)
{
  SceneConfig scene;
  Simulator sim(scene);
  Eigen::VectorXd q = sim.q();
  q[0] += 1.0;
  sim.startTrajectory({ { q, 1e6 } });
  for (auto _ : state)
    sim.step();
  state.counters["realtime_factor"] =
      benchmark::Counter(sim.dt() * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimStep);

/// The arm twisting a grasped needle valve head-on (the device coupling each step).
void BM_SimStepValveGrasped(benchmark::State& state)
{
  SceneConfig scene = loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml");
  scene.valves[0].rotation_from_closed_rad = 30.0;
  scene.sensors.grasp_offset_m = 0.0;
  scene.grasp_alignment_tolerance_rad = M_PI;  // this measures the coupling, not the jaw alignment
  Simulator sim(scene);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = sim.armBaseWorld().inverse() * sim.valveSpec("needle_valve").hub_world;
  const auto ik = sim.arm().inverseKinematics(target, sim.q());
  sim.startTrajectory({ { ik.q, 3.0 } });
  sim.stepFor(3.2);
  sim.commandGripper(true, 10.0);
  sim.stepFor(0.5);
  if (sim.graspKind() != Simulator::GraspKind::VALVE_HEAD_ON)
    state.SkipWithError("the valve was not grasped");
  Eigen::VectorXd q = sim.q();
  q[5] -= 2.5;
  sim.startTrajectory({ { q, 1e4 } });
  for (auto _ : state)
    sim.step();
  state.counters["realtime_factor"] =
      benchmark::Counter(sim.dt() * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimStepValveGrasped);

}  // namespace

BENCHMARK_MAIN();
