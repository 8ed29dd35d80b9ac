// The lockstep MotionPlanner: plans in-process, answers after the charged simulated time,
// obeys the planner-failure fault and cancels at once; the LockstepHost provides it.

#include "adaptive_bt/lockstep/sim_motion_planner.h"

#include <gtest/gtest.h>

#include "adaptive_bt/lockstep/lockstep_host.h"
#include "adaptive_bt/lockstep/sim_arm_motion.h"
#include "adaptive_bt/motion_requests.h"
#include "adaptive_bt/sim/scene.h"

using namespace adaptive_bt;

namespace
{
std::shared_ptr<sim::Simulator> simulator(const std::string& name = "needle_valve")
{
  return std::make_shared<sim::Simulator>(
      sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/" + name + ".yaml"));
}

/// 10 cm in front of the needle valve's hub, facing it (the valve's axis is world −x).
MotionPlanRequest preGrasp(const sim::Simulator& sim)
{
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
  grasp.translation() = sim.armBaseWorld().inverse() * sim.valveSpec("needle_valve").hub_world;
  return motion_requests::toToolPose(motion_requests::preGraspPose(grasp, 0.10), 0.5);
}

}  // namespace

TEST(SimMotionPlanner, AnswersOnlyAfterTheChargedSimulatedTime)
{
  auto sim = simulator();
  lockstep::SimMotionPlanner planner(sim);
  EXPECT_EQ(planner.state(), MotionPlanner::State::IDLE);
  const double t0 = sim->now();
  ASSERT_EQ(planner.request(preGrasp(*sim)), "");
  EXPECT_EQ(sim->now(), t0) << "planning must not step the simulator";
  int planning_steps = 0;
  while (planner.state() == MotionPlanner::State::PLANNING)
  {
    sim->step();
    ++planning_steps;
    ASSERT_LT(planning_steps, 100000);
  }
  ASSERT_EQ(planner.state(), MotionPlanner::State::SUCCEEDED) << planner.result().message;
  const MotionPlan& plan = planner.result();
  // The charge is the documented function of the work: here ≥ its fixed part.
  EXPECT_GE(plan.planning_time_s, planning::PlanningCharge().fixed_s);
  EXPECT_NEAR(sim->now() - t0, plan.planning_time_s, sim->dt() + 1e-9);
  EXPECT_FALSE(plan.positions.empty());
}

TEST(SimMotionPlanner, ThePlanBringsTheArmToThePreGraspPose)
{
  auto sim = simulator();
  lockstep::SimMotionPlanner planner(sim);
  lockstep::SimArmMotion arm(sim);
  const auto request = preGrasp(*sim);
  ASSERT_EQ(planner.request(request), "");
  while (planner.state() == MotionPlanner::State::PLANNING)
    sim->step();
  ASSERT_EQ(planner.state(), MotionPlanner::State::SUCCEEDED) << planner.result().message;
  ASSERT_EQ(arm.start(planner.result().positions, planner.result().times_from_start_s), "");
  sim->stepFor(planner.result().duration_s + 1.0);
  EXPECT_EQ(arm.status().state, MotionStatus::State::SUCCEEDED) << arm.status().message;
  // The servo settles within a few mm of the plan (the base's compliance moves the rest).
  const Eigen::Vector3d reached = sim->arm().toolPose(sim->q()).translation();
  EXPECT_LT((reached - request.goal_tool_pose.translation()).norm(), 0.005);
}

TEST(SimMotionPlanner, TheSameSceneGivesTheSamePlans)
{
  std::vector<std::vector<double>> first;
  for (int run = 0; run < 2; ++run)
  {
    auto sim = simulator();
    lockstep::SimMotionPlanner planner(sim);
    ASSERT_EQ(planner.request(preGrasp(*sim)), "");
    while (planner.state() == MotionPlanner::State::PLANNING)
      sim->step();
    if (run == 0)
      first = planner.result().positions;
    else
      EXPECT_EQ(planner.result().positions, first);
  }
}

TEST(SimMotionPlanner, ThePlannerFailureFaultFailsThePlan)
{
  auto sim = simulator();
  sim::Fault fault;
  fault.type = sim::Fault::Type::PLANNER_FAILURE;
  fault.start_s = 0.0;
  fault.duration_s = 10.0;
  sim->injectFault(fault);
  sim->step();
  lockstep::SimMotionPlanner planner(sim);
  ASSERT_EQ(planner.request(preGrasp(*sim)), "");
  while (planner.state() == MotionPlanner::State::PLANNING)
    sim->step();
  EXPECT_EQ(planner.state(), MotionPlanner::State::FAILED);
  EXPECT_NE(planner.result().message.find("planner-failure fault"), std::string::npos) << planner.result().message;
  EXPECT_TRUE(planner.result().positions.empty());
}

TEST(SimMotionPlanner, CancelIsImmediateAndARequestAfterItPlansAgain)
{
  auto sim = simulator();
  lockstep::SimMotionPlanner planner(sim);
  ASSERT_EQ(planner.request(preGrasp(*sim)), "");
  ASSERT_EQ(planner.state(), MotionPlanner::State::PLANNING);
  planner.cancel();
  EXPECT_EQ(planner.state(), MotionPlanner::State::CANCELED);
  sim->stepFor(1.0);
  EXPECT_EQ(planner.state(), MotionPlanner::State::CANCELED) << "a canceled plan must not be delivered later";
  ASSERT_EQ(planner.request(preGrasp(*sim)), "");
  while (planner.state() == MotionPlanner::State::PLANNING)
    sim->step();
  EXPECT_EQ(planner.state(), MotionPlanner::State::SUCCEEDED) << planner.result().message;
}

TEST(SimMotionPlanner, AMalformedRequestIsRefusedAtOnce)
{
  auto sim = simulator();
  lockstep::SimMotionPlanner planner(sim);
  MotionPlanRequest r;
  r.goal_q = { 1.0 };
  EXPECT_NE(planner.request(r).find("goal_q has 1 joint positions"), std::string::npos);
  EXPECT_EQ(planner.state(), MotionPlanner::State::IDLE);
}

TEST(SimMotionPlanner, TheLockstepHostProvidesIt)
{
  lockstep::LockstepHost host(sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml"),
                              std::make_shared<PluginCatalog>());
  MotionPlanner* planner = host.resources().find<MotionPlanner>();
  ASSERT_NE(planner, nullptr);
  ASSERT_EQ(planner->request(preGrasp(host.simulator())), "");
  while (planner->state() == MotionPlanner::State::PLANNING)
    host.simulator().step();
  EXPECT_EQ(planner->state(), MotionPlanner::State::SUCCEEDED) << planner->result().message;
}
