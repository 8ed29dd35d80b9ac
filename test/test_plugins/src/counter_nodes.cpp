// A node library of an integrator's package: two nodes around a counter on the blackboard.
#include <adaptive_bt/node_library.h>

#include <pluginlib/class_list_macros.hpp>

namespace adaptive_bt_test_plugins
{
using namespace adaptive_bt;

class Increment : public SyncActionNode
{
public:
  using SyncActionNode::SyncActionNode;
  static PortsList providedPorts() { return { BidirectionalPort<int>("key", "the counter") }; }

protected:
  NodeStatus tick() override
  {
    const int value = getInput<int>("key").value_or(0);
    return setOutput("key", value + 1) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
};

class IsAtLeast : public ConditionNode
{
public:
  using ConditionNode::ConditionNode;
  static PortsList providedPorts()
  {
    return { InputPort<int>("key", "the counter"), InputPort<int>("value", "threshold") };
  }

protected:
  NodeStatus tick() override
  {
    return getInput<int>("key").value() >= getInput<int>("value").value() ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
};

class CounterNodes : public NodeLibrary
{
protected:
  void onRegisterNodes(NodeFactory& factory) override
  {
    factory.registerNodeType<Increment>("adaptive_bt_test_plugins.Increment", "adds one to a counter");
    factory.registerNodeType<IsAtLeast>("adaptive_bt_test_plugins.IsAtLeast", "counter >= value");
  }
};
}  // namespace adaptive_bt_test_plugins

PLUGINLIB_EXPORT_CLASS(adaptive_bt_test_plugins::CounterNodes, adaptive_bt::NodeLibrary)
