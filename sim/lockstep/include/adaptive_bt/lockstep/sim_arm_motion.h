#pragma once

#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/robot_resources.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::lockstep
{
/// The simulator's trajectory executor as ArmMotion: start() hands the waypoints to the
/// executor (its rejection reason comes back as the error), status() reads its state and
/// progress, cancel() stops the arm where it is.
class SimArmMotion : public ArmMotion
{
public:
  explicit SimArmMotion(std::shared_ptr<sim::Simulator> sim);
  const std::vector<std::string>& jointNames() const override { return names_; }
  std::vector<double> currentPositions() const override;
  std::pair<double, double> jointLimits(size_t index) const override;
  std::string start(const std::vector<std::vector<double>>& positions,
                    const std::vector<double>& times_from_start_s) override;
  MotionStatus status() const override;
  void cancel() override;

private:
  std::shared_ptr<sim::Simulator> sim_;
  std::vector<std::string> names_;
};

}  // namespace adaptive_bt::lockstep
