#include "adaptive_bt/lockstep/sim_motion_planner.h"

#include "adaptive_bt/planning/planner_failure_fault.h"
#include "adaptive_bt/planning/robot_geometry.h"
#include "adaptive_bt/planning/scene_geometry.h"

namespace adaptive_bt::lockstep
{

SimMotionPlanner::SimMotionPlanner(std::shared_ptr<sim::Simulator> sim, planning::PlanningOptions options,
                                   planning::PlanningCharge charge)
    : sim_(std::move(sim)), charge_(charge)
{
  checker_ = std::make_shared<planning::CollisionChecker>(
      sim_->arm(), planning::z1OnQuadrupedGeometry(sim_->config().base.arm_mount_m),
      planning::sceneObjects(sim_->config()));
  engine_ = std::make_unique<planning::PlanningEngine>(checker_, options);
}

std::string SimMotionPlanner::request(const MotionPlanRequest& request)
{
  if (auto why = engine_->validate(request); !why.empty())
    return why;
  checker_->setArmBaseWorld(sim_->armBaseWorld());
  // One seed per query: the scene's, and how many queries came before.
  const uint64_t seed = sim_->config().seed * 1000003ull + queries_++;
  pending_ = engine_->plan(request, sim_->q(), seed);
  pending_.plan.planning_time_s = charge_.chargeS(pending_.work);
  fault_at_request_ = sim_->plannerFailure();
  due_s_ = sim_->now() + pending_.plan.planning_time_s;
  state_ = State::PLANNING;
  return "";
}

void SimMotionPlanner::settle() const
{
  if (state_ != State::PLANNING || sim_->now() + 1e-12 < due_s_)
    return;
  result_ = pending_.plan;
  if (fault_at_request_ || sim_->plannerFailure())
  {
    result_ = planning::failedByPlannerFault(pending_.plan);
    state_ = State::FAILED;
    return;
  }
  switch (pending_.status)
  {
    case planning::PlanningOutcome::Status::SUCCEEDED:
      state_ = State::SUCCEEDED;
      break;
    case planning::PlanningOutcome::Status::FAILED:
      state_ = State::FAILED;
      break;
    case planning::PlanningOutcome::Status::CANCELED:
      state_ = State::CANCELED;
      break;
  }
}

MotionPlanner::State SimMotionPlanner::state() const
{
  settle();
  return state_;
}

const MotionPlan& SimMotionPlanner::result() const
{
  settle();
  return result_;
}

void SimMotionPlanner::cancel()
{
  settle();
  if (state_ != State::PLANNING)
    return;
  state_ = State::CANCELED;
  result_ = MotionPlan();
  result_.message = "canceled";
}

}  // namespace adaptive_bt::lockstep
