// Motion planning speed (docs/planning.md): the approach query the issue sets a target for,
// and the parts it is made of.
#include <benchmark/benchmark.h>

#include "adaptive_bt/motion_requests.h"
#include "adaptive_bt/planning/collision_checker.h"
#include "adaptive_bt/planning/planning_engine.h"
#include "adaptive_bt/planning/robot_geometry.h"
#include "adaptive_bt/planning/scene_geometry.h"
#include "adaptive_bt/sim/scene.h"

using namespace adaptive_bt;
using namespace adaptive_bt::planning;

namespace
{
const Eigen::VectorXd kForward = (Eigen::VectorXd(6) << 0, 1.5, -1.0, -0.54, 0, 0).finished();

struct NeedleValveScene
{
  sim::SceneConfig scene = sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml");
  Eigen::Isometry3d arm_base_world = scene.base_pose * Eigen::Translation3d(scene.base.arm_mount_m);
  std::shared_ptr<CollisionChecker> checker;

  NeedleValveScene()
  {
    checker = std::make_shared<CollisionChecker>(scene.arm, z1OnQuadrupedGeometry(scene.base.arm_mount_m),
                                                 sceneObjects(scene));
    checker->setArmBaseWorld(arm_base_world);
  }

  /// The head-on grasp of the needle valve's handle at angle 0 (its +x along world +z).
  Eigen::Isometry3d grasp() const
  {
    const auto& v = scene.valves.front();
    Eigen::Isometry3d device = Eigen::Isometry3d::Identity();
    device.linear().col(2) = v.axis_world.normalized();
    device.linear().col(0) = Eigen::Vector3d::UnitZ();
    device.linear().col(1) = device.linear().col(2).cross(device.linear().col(0));
    device.translation() = v.hub_world;
    return motion_requests::headOnGraspPose(arm_base_world.inverse() * device, 0.0);
  }
};

/// Plans `request` from "forward" once per benchmark iteration, each with a new seed; reports
/// the mean RRTConnect iterations a query used.
void planFromForwardWithNewSeeds(benchmark::State& state, const PlanningEngine& engine,
                                 const MotionPlanRequest& request)
{
  uint64_t seed = 0;
  int64_t iterations = 0;
  for (auto _ : state)
  {
    const auto out = engine.plan(request, kForward, ++seed);
    if (out.status != PlanningOutcome::Status::SUCCEEDED)
      state.SkipWithError(out.plan.message.c_str());
    iterations += out.work.iterations;
    benchmark::DoNotOptimize(out.plan.positions.data());
  }
  state.counters["rrt_iterations"] = benchmark::Counter(double(iterations), benchmark::Counter::kAvgIterations);
}

/// From "forward" to 10 cm in front of the needle valve's handle, with the scene's obstacles:
/// IK of the pre-grasp pose, RRTConnect, shortcutting and timing. A new seed each query.
void BM_PlanApproach(benchmark::State& state)
{
  NeedleValveScene s;
  PlanningEngine engine(s.checker);
  const auto request = motion_requests::toToolPose(motion_requests::preGraspPose(s.grasp(), 0.10));
  planFromForwardWithNewSeeds(state, engine, request);
}
BENCHMARK(BM_PlanApproach)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

/// A swing of joint 1 by −0.7 rad that a vertical plate beside the forearm blocks: RRTConnect
/// has to go around it. Gives the cost of an iteration for the simulated-time charge.
void BM_PlanAroundPlate(benchmark::State& state)
{
  NeedleValveScene s;
  sim::ObstacleSpec plate;
  plate.name = "plate";
  plate.size_m = { 0.30, 0.01, 0.20 };
  plate.pose_world =
      Eigen::Translation3d(s.arm_base_world * Eigen::Vector3d(0.45, -0.15, 0.40)) * Eigen::Quaterniond::Identity();
  s.scene.obstacles.push_back(plate);
  s.checker = std::make_shared<CollisionChecker>(s.scene.arm, z1OnQuadrupedGeometry(s.scene.base.arm_mount_m),
                                                 sceneObjects(s.scene));
  s.checker->setArmBaseWorld(s.arm_base_world);
  PlanningEngine engine(s.checker);
  MotionPlanRequest request;
  request.goal_q = { -0.7, 1.5, -1.0, -0.54, 0, 0 };
  planFromForwardWithNewSeeds(state, engine, request);
}
BENCHMARK(BM_PlanAroundPlate)->Unit(benchmark::kMillisecond);

/// The straight approach into the grasp, 10 cm at 5 mm samples.
void BM_PlanGraspCartesian(benchmark::State& state)
{
  NeedleValveScene s;
  PlanningEngine engine(s.checker);
  const auto pre =
      engine.plan(motion_requests::toToolPose(motion_requests::preGraspPose(s.grasp(), 0.10)), kForward, 1);
  const Eigen::VectorXd start = Eigen::Map<const Eigen::VectorXd>(pre.plan.positions.back().data(), 6);
  const auto request = motion_requests::cartesian({ s.grasp() }, "needle_valve");
  for (auto _ : state)
  {
    const auto out = engine.plan(request, start, 1);
    if (out.status != PlanningOutcome::Status::SUCCEEDED)
      state.SkipWithError(out.plan.message.c_str());
    benchmark::DoNotOptimize(out.plan.positions.data());
  }
}
BENCHMARK(BM_PlanGraspCartesian)->Unit(benchmark::kMillisecond);

/// One validity check: forward kinematics and the collision model.
void BM_CollisionCheck(benchmark::State& state)
{
  NeedleValveScene s;
  for (auto _ : state)
    benchmark::DoNotOptimize(s.checker->collide(kForward));
}
BENCHMARK(BM_CollisionCheck);

}  // namespace

BENCHMARK_MAIN();
