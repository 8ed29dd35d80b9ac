// An integrator's task condition on the integrator's own resource (SimulatedForceSensor).
#include <cstdio>
#include <memory>
#include <pluginlib/class_list_macros.hpp>
#include <string>

#include "adaptive_bt/condition.h"
#include "simulated_force_sensor.h"

namespace adaptive_bt_test_plugins
{
/// A task condition satisfied once the sensor reads at least `target_n` (default 10 N). Its
/// reason names the force and the depth it was reached at, e.g. "contact force 10.5 N >=
/// 10.0 N at 3.5 mm".
class ForceReachedCondition : public adaptive_bt::Condition
{
public:
  adaptive_bt::ConditionKind kind() const override { return adaptive_bt::ConditionKind::TASK; }

protected:
  void onConfigure(const adaptive_bt::ParameterMap& params, const adaptive_bt::ResourceRegistry& resources) override
  {
    sensor_ = resources.getShared<SimulatedForceSensor>(describe());
    target_n_ = params.get<double>("target_n", 10.0);
    if (!(target_n_ > 0.0))
      throw adaptive_bt::RuntimeError(describe() + ": target_n is " + std::to_string(target_n_) +
                                      "; expected a force above 0 N");
  }

  adaptive_bt::ConditionResult onCheck(const adaptive_bt::ConditionContext&) override
  {
    const double force_n = sensor_->forceN();
    if (force_n < target_n_)
      return { false, "" };
    char reason[128];
    std::snprintf(reason, sizeof(reason), "contact force %.1f N >= %.1f N at %.1f mm", force_n, target_n_,
                  sensor_->depthMm());
    return { true, reason };
  }

private:
  std::shared_ptr<SimulatedForceSensor> sensor_;
  double target_n_ = 10.0;
};

}  // namespace adaptive_bt_test_plugins

PLUGINLIB_EXPORT_CLASS(adaptive_bt_test_plugins::ForceReachedCondition, adaptive_bt::Condition)
