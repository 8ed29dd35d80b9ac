// The needle valve's high-torque strategy (adaptive_bt/SideGraspTwistStrategy) on the simulator
// in lockstep: it perceives the T-bar, grasps its end from the side with the approach tilted
// towards the hub, and turns the valve about its stem with the whole arm. The rigid side grasp
// shares the valve's torque between a force and a moment as the arm's joints are loaded least
// (ArmModel::leastEffortWrenchAbout), so at the 2 N·m seating torque every joint stays under
// the standard safe limits of docs/tasks.md, the wrist roll carrying a small part of it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/lockstep/lockstep_host.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/sim/scene.h"

using namespace adaptive_bt;

namespace
{
// docs/tasks.md: the Z1's URDF limits over the standard factor 2.
const double kSafeLimitNm[6] = { 15.0, 30.0, 15.0, 15.0, 15.0, 15.0 };

struct SideGraspRun
{
  bool grasped_from_the_side = false;
  bool tight = false;
  double turned_rad = 0.0;
  Eigen::VectorXd peak_effort_nm = Eigen::VectorXd::Zero(6);  ///< until tight (or the end)
  int damage_events = 0;
  double ended_s = 0.0;
};

SideGraspRun runSideGrasp(double rotation_from_closed_rad, double limit_s)
{
  sim::SceneConfig scene = sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve_tighten.yaml");
  scene.valves[0].rotation_from_closed_rad = rotation_from_closed_rad;
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  lockstep::LockstepHostOptions options;
  options.store = std::make_shared<SqliteExperienceStore>(":memory:");
  lockstep::LockstepHost host(scene, catalog, options);
  sim::Simulator& sim = host.simulator();
  Tree tree = host.loadTree(std::string(ABT_SOURCE_DIR) + "/test/data/trees/side_grasp_only.xml");
  const double start_rad = sim.valve("needle_valve").angle();
  SideGraspRun run;
  while (sim.now() < limit_s && !run.tight)
  {
    host.step(tree);
    if (sim.graspKind() == sim::Simulator::GraspKind::VALVE_SIDE)
      run.grasped_from_the_side = true;
    run.peak_effort_nm = run.peak_effort_nm.cwiseMax(sim.effort().head(6).cwiseAbs());
    run.tight = sim.valve("needle_valve").isTight();
  }
  run.turned_rad = sim.valve("needle_valve").angle() - start_rad;
  run.damage_events = sim.damageEvents();
  run.ended_s = sim.now();
  return run;
}
}  // namespace

TEST(SideGraspTwist, TurnsTheValveFromTheSideWithEveryJointUnderItsSafeLimit)
{
  const SideGraspRun run = runSideGrasp(6.0, 40.0);
  EXPECT_TRUE(run.grasped_from_the_side);
  EXPECT_GT(run.turned_rad, 1.0);  // more than a grasp's worth of the wrist's head-on twist
  EXPECT_EQ(run.damage_events, 0);
  for (int j = 0; j < 6; ++j)
    EXPECT_LT(run.peak_effort_nm[j], kSafeLimitNm[j]) << "joint" << j + 1;
}

TEST(SideGraspTwist, SeatsTheValveWithEveryJointUnderItsSafeLimitAndLittleOnTheWrist)
{
  // 0.3 rad from closed, within the seat's last 30°. Until the seating torque is reached the
  // efforts stay under the standard limits; the wrist roll stays under the low-torque
  // strategy's 3 N·m, the limit the head-on twist cannot seat the valve within.
  const SideGraspRun run = runSideGrasp(0.3, 40.0);
  ASSERT_TRUE(run.grasped_from_the_side);
  ASSERT_TRUE(run.tight) << "at " << run.ended_s << " s: "
                         << "turned " << run.turned_rad << " rad; peak efforts " << run.peak_effort_nm.transpose();
  EXPECT_EQ(run.damage_events, 0);
  for (int j = 0; j < 6; ++j)
    EXPECT_LT(run.peak_effort_nm[j], kSafeLimitNm[j]) << "joint" << j + 1;
  EXPECT_LT(run.peak_effort_nm[5], 3.0);
  std::cout << "seated at " << run.ended_s << " s after turning " << run.turned_rad << " rad; peak efforts (N·m) "
            << run.peak_effort_nm.transpose() << "\n";
}
