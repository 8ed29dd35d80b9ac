#pragma once

#include <functional>
#include <memory>
#include <string>

#include "adaptive_bt/motion_planner.h"

namespace adaptive_bt::lockstep
{
/// A MotionPlanner that tells `report` one line about each answer (its kind, waypoints, path
/// length, duration and what planning cost, or why it failed) the first time a caller sees it,
/// and otherwise passes everything to `inner`. For tools that show what the robot did
/// (sim_demo). Threading: the tick thread, like `inner`.
class ReportingMotionPlanner : public MotionPlanner
{
public:
  ReportingMotionPlanner(std::shared_ptr<MotionPlanner> inner, std::function<void(const std::string&)> report);

  std::string request(const MotionPlanRequest& request) override;
  State state() const override;
  const MotionPlan& result() const override;
  void cancel() override { inner_->cancel(); }

private:
  void reportOnce() const;

  std::shared_ptr<MotionPlanner> inner_;
  std::function<void(const std::string&)> report_;
  MotionPlanRequest::Kind kind_ = MotionPlanRequest::Kind::TO_JOINTS;
  double speed_factor_ = 1.0;
  mutable bool reported_ = true;
};

}  // namespace adaptive_bt::lockstep
