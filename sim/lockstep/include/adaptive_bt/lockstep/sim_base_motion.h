#pragma once

#include <memory>
#include <string>

#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::lockstep
{
/// The simulator's compliant base as BaseMotion: start() walks it to a planar pose (the base
/// keeps its height), status() is RUNNING until it arrives, cancel() stops it where it is.
class SimBaseMotion : public BaseMotion
{
public:
  explicit SimBaseMotion(std::shared_ptr<sim::Simulator> sim);
  std::string start(double x_m, double y_m, double yaw_rad) override;
  MotionStatus status() const override;
  void cancel() override;

private:
  std::shared_ptr<sim::Simulator> sim_;
  MotionStatus::State state_ = MotionStatus::State::IDLE;
  double started_s_ = 0.0;
  double duration_s_ = 0.0;
};

}  // namespace adaptive_bt::lockstep
