#pragma once

#include <memory>
#include <string>

#include "adaptive_bt/motion_planner.h"
#include "adaptive_bt/planning/planning_charge.h"
#include "adaptive_bt/planning/planning_engine.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::lockstep
{
/// MotionPlanner in lockstep: request() plans in-process at once (bounded by iterations, seeded
/// from the scene's seed and the query's number, so a run gives the same plans every time), and
/// the answer waits for the simulated time the plan is charged (PlanningCharge): state() is
/// PLANNING until then, then SUCCEEDED or FAILED. Simulated time does not pass during a tick, so
/// planning inside request() costs the tree nothing it could observe but that charge.
///
/// The collision scene is the simulator's scene (planning::sceneObjects) seen from where the
/// arm's base is at each request. The scene's planner-failure fault makes a plan FAILED when it
/// is active at the request or when the answer is due.
///
/// Threading: tick thread; cancel() takes effect at once.
class SimMotionPlanner : public MotionPlanner
{
public:
  explicit SimMotionPlanner(std::shared_ptr<sim::Simulator> sim, planning::PlanningOptions options = {},
                            planning::PlanningCharge charge = {});

  std::string request(const MotionPlanRequest& request) override;
  State state() const override;
  const MotionPlan& result() const override;
  void cancel() override;

  planning::PlanningEngine& engine() { return *engine_; }

private:
  /// Delivers the pending answer once its charged time has passed.
  void settle() const;

  std::shared_ptr<sim::Simulator> sim_;
  std::shared_ptr<planning::CollisionChecker> checker_;
  std::unique_ptr<planning::PlanningEngine> engine_;
  planning::PlanningCharge charge_;
  uint64_t queries_ = 0;
  bool fault_at_request_ = false;
  double due_s_ = 0.0;
  planning::PlanningOutcome pending_;
  mutable State state_ = State::IDLE;
  mutable MotionPlan result_;
};

}  // namespace adaptive_bt::lockstep
