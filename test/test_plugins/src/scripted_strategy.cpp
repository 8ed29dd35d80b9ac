// An integrator's strategy and condition, built against adaptive_bt's headers only.
#include <pluginlib/class_list_macros.hpp>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/strategy.h"

namespace adaptive_bt_test_plugins
{
/// A strategy whose subtree counts its ticks and succeeds after `ticks` of them.
class CountingStrategy : public adaptive_bt::Strategy
{
public:
  std::string subtreeXml() const override
  {
    return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"" + subtreeId() + "\"><" + nodeId("Count") +
           "/></BehaviorTree></root>";
  }

  class CountNode : public adaptive_bt::StatefulActionNode
  {
  public:
    CountNode(const std::string& name, const adaptive_bt::NodeConfig& config, int ticks)
        : StatefulActionNode(name, config), ticks_(ticks)
    {
    }
    static adaptive_bt::PortsList providedPorts() { return {}; }

  protected:
    adaptive_bt::NodeStatus onStart() override
    {
      n_ = 0;
      return adaptive_bt::NodeStatus::RUNNING;
    }
    adaptive_bt::NodeStatus onRunning() override
    {
      return ++n_ >= ticks_ ? adaptive_bt::NodeStatus::SUCCESS : adaptive_bt::NodeStatus::RUNNING;
    }
    void onHalted() override {}

  private:
    int ticks_;
    int n_ = 0;
  };

protected:
  void onConfigure(const adaptive_bt::ParameterMap& params, const adaptive_bt::ResourceRegistry&) override
  {
    ticks_ = params.get<int>("ticks", 3);
  }
  void onRegisterNodes(adaptive_bt::NodeFactory& factory) override
  {
    const int ticks = ticks_;
    factory.registerBuilder(adaptive_bt::makeManifest<CountNode>(nodeId("Count")),
                            [ticks](const std::string& name, const adaptive_bt::NodeConfig& config)
                            { return std::make_unique<CountNode>(name, config, ticks); });
  }

private:
  int ticks_ = 3;
};

/// A task condition that is satisfied from its `after`-th check on.
class AfterNChecksCondition : public adaptive_bt::Condition
{
public:
  adaptive_bt::ConditionKind kind() const override { return adaptive_bt::ConditionKind::TASK; }

protected:
  void onConfigure(const adaptive_bt::ParameterMap& params, const adaptive_bt::ResourceRegistry&) override
  {
    after_ = params.get<int>("after", 2);
  }
  adaptive_bt::ConditionResult onCheck(const adaptive_bt::ConditionContext&) override
  {
    const bool done = ++checks_ >= after_;
    return { done, done ? "checked " + std::to_string(checks_) + " times" : "" };
  }

private:
  int after_ = 2;
  int checks_ = 0;
};

}  // namespace adaptive_bt_test_plugins

PLUGINLIB_EXPORT_CLASS(adaptive_bt_test_plugins::CountingStrategy, adaptive_bt::Strategy)
PLUGINLIB_EXPORT_CLASS(adaptive_bt_test_plugins::AfterNChecksCondition, adaptive_bt::Condition)
