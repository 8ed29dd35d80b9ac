// An integrator's strategy that needs the integrator's own resource (SimulatedForceSensor,
// from SimulatedForceSensorProvider): it presses the tool into the contact step by step.
#include <memory>
#include <pluginlib/class_list_macros.hpp>
#include <string>

#include "adaptive_bt/strategy.h"
#include "simulated_force_sensor.h"

namespace adaptive_bt_test_plugins
{
/// Presses `step_mm` deeper on every tick, from the surface, and fails at `max_depth_mm`;
/// the task condition (ForceReachedCondition) ends the attempt once the force is reached.
/// Parameters: step_mm (default 0.5), max_depth_mm (default 10).
class PressStrategy : public adaptive_bt::Strategy
{
public:
  std::string subtreeXml() const override
  {
    return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"" + subtreeId() + "\"><" + nodeId("Press") +
           "/></BehaviorTree></root>";
  }

protected:
  void onConfigure(const adaptive_bt::ParameterMap& params, const adaptive_bt::ResourceRegistry& resources) override
  {
    sensor_ = resources.getShared<SimulatedForceSensor>(describe());
    step_mm_ = params.get<double>("step_mm", 0.5);
    max_depth_mm_ = params.get<double>("max_depth_mm", 10.0);
    if (!(step_mm_ > 0.0) || !(max_depth_mm_ > step_mm_))
      throw adaptive_bt::RuntimeError(describe() + ": need 0 < step_mm < max_depth_mm; step_mm is " +
                                      std::to_string(step_mm_) + ", max_depth_mm " + std::to_string(max_depth_mm_));
  }

  void onRegisterNodes(adaptive_bt::NodeFactory& factory) override
  {
    factory.registerBuilder(adaptive_bt::makeManifest<PressNode>(nodeId("Press")),
                            [this](const std::string& name, const adaptive_bt::NodeConfig& config)
                            { return std::make_unique<PressNode>(name, config, *this); });
  }

private:
  class PressNode : public adaptive_bt::StatefulActionNode
  {
  public:
    PressNode(const std::string& name, const adaptive_bt::NodeConfig& config, PressStrategy& strategy)
        : StatefulActionNode(name, config), strategy_(strategy)
    {
    }
    static adaptive_bt::PortsList providedPorts() { return {}; }

  protected:
    adaptive_bt::NodeStatus onStart() override
    {
      strategy_.sensor_->pressTo(0.0);
      return adaptive_bt::NodeStatus::RUNNING;
    }
    adaptive_bt::NodeStatus onRunning() override
    {
      SimulatedForceSensor& sensor = *strategy_.sensor_;
      const double next_mm = sensor.depthMm() + strategy_.step_mm_;
      if (next_mm > strategy_.max_depth_mm_)
      {
        strategy_.noteFailure("pressed to the maximum depth " + std::to_string(strategy_.max_depth_mm_) + " mm at " +
                              std::to_string(sensor.forceN()) + " N");
        return adaptive_bt::NodeStatus::FAILURE;
      }
      sensor.pressTo(next_mm);
      return adaptive_bt::NodeStatus::RUNNING;
    }
    void onHalted() override { strategy_.sensor_->pressTo(0.0); }

  private:
    PressStrategy& strategy_;
  };

  std::shared_ptr<SimulatedForceSensor> sensor_;
  double step_mm_ = 0.5;
  double max_depth_mm_ = 10.0;
};

}  // namespace adaptive_bt_test_plugins

PLUGINLIB_EXPORT_CLASS(adaptive_bt_test_plugins::PressStrategy, adaptive_bt::Strategy)
