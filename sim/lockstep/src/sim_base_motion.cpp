#include "adaptive_bt/lockstep/sim_base_motion.h"

#include <algorithm>
#include <cmath>

namespace adaptive_bt::lockstep
{
SimBaseMotion::SimBaseMotion(std::shared_ptr<sim::Simulator> sim) : sim_(std::move(sim)) {}

std::string SimBaseMotion::start(double x_m, double y_m, double yaw_rad)
{
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(yaw_rad))
    return "the base goal is not a finite pose (x " + std::to_string(x_m) + ", y " + std::to_string(y_m) + ", yaw " +
           std::to_string(yaw_rad) + ")";
  const double z = sim_->base().nominalPose().translation().z();
  duration_s_ =
      sim_->base().walkTo(Eigen::Translation3d(x_m, y_m, z) * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  started_s_ = sim_->now();
  state_ = MotionStatus::State::RUNNING;
  return "";
}

MotionStatus SimBaseMotion::status() const
{
  MotionStatus s;
  s.state = state_;
  if (state_ == MotionStatus::State::RUNNING && !sim_->base().isWalking())
    s.state = MotionStatus::State::SUCCEEDED;
  s.progress = s.state == MotionStatus::State::SUCCEEDED
                   ? 1.0
                   : (duration_s_ > 0.0 ? std::clamp((sim_->now() - started_s_) / duration_s_, 0.0, 0.999) : 0.0);
  return s;
}

void SimBaseMotion::cancel()
{
  if (state_ == MotionStatus::State::RUNNING && sim_->base().isWalking())
  {
    sim_->base().stopWalking();
    state_ = MotionStatus::State::CANCELED;
  }
}

}  // namespace adaptive_bt::lockstep
