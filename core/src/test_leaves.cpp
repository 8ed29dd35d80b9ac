#include "adaptive_bt/core/test_leaves.h"

#include "adaptive_bt/core/factory.h"

namespace adaptive_bt
{
std::string TestEventRecorder::take()
{
  if (events_.empty())
    return "-";
  std::string out;
  for (const auto& e : events_)
  {
    if (!out.empty())
      out += ' ';
    out += e;
  }
  events_.clear();
  return out;
}

namespace
{
std::vector<NodeStatus> parseScript(const TreeNode& node, bool allow_running)
{
  auto text = node.getInput<std::string>("script");
  if (!text)
    throw RuntimeError("the port [script] is required, e.g. script=\"R,S\"");
  std::vector<NodeStatus> out;
  for (StringView piece : splitString(text.value(), ','))
  {
    const StringView p = trim(piece);
    if (p == "S")
      out.push_back(NodeStatus::SUCCESS);
    else if (p == "F")
      out.push_back(NodeStatus::FAILURE);
    else if (p == "R" && allow_running)
      out.push_back(NodeStatus::RUNNING);
    else
      throw RuntimeError("script=\"" + text.value() + "\": '" + std::string(p) + "' is not one of " +
                         (allow_running ? "S, F, R" : "S, F (a condition cannot be RUNNING)"));
  }
  return out;
}

char letter(NodeStatus s)
{
  return s == NodeStatus::SUCCESS ? 'S' : s == NodeStatus::FAILURE ? 'F' : 'R';
}

class TestActionNode : public ActionNodeBase
{
public:
  TestActionNode(const std::string& name, const NodeConfig& config, TestEventRecorder* recorder)
      : ActionNodeBase(name, config), script_(parseScript(*this, true)), recorder_(recorder)
  {
  }
  static PortsList providedPorts()
  {
    return { InputPort<std::string>("script", "statuses returned tick by tick: S, F, R") };
  }

protected:
  NodeStatus tick() override
  {
    const NodeStatus s = script_[std::min(count_, script_.size() - 1)];
    ++count_;
    if (recorder_)
      recorder_->add(name() + ":" + letter(s));
    return s;
  }
  void halt() override
  {
    if (status() == NodeStatus::RUNNING && recorder_)
      recorder_->add("halt(" + name() + ")");
    resetStatus();
  }

private:
  std::vector<NodeStatus> script_;
  size_t count_ = 0;
  TestEventRecorder* recorder_;
};

class TestConditionNode : public ConditionNode
{
public:
  TestConditionNode(const std::string& name, const NodeConfig& config, TestEventRecorder* recorder)
      : ConditionNode(name, config), script_(parseScript(*this, false)), recorder_(recorder)
  {
  }
  static PortsList providedPorts()
  {
    return { InputPort<std::string>("script", "statuses returned tick by tick: S, F") };
  }

protected:
  NodeStatus tick() override
  {
    const NodeStatus s = script_[std::min(count_, script_.size() - 1)];
    ++count_;
    if (recorder_)
      recorder_->add(name() + ":" + letter(s));
    return s;
  }

private:
  std::vector<NodeStatus> script_;
  size_t count_ = 0;
  TestEventRecorder* recorder_;
};

class TestHasKeyNode : public ConditionNode
{
public:
  TestHasKeyNode(const std::string& name, const NodeConfig& config, TestEventRecorder* recorder)
      : ConditionNode(name, config), recorder_(recorder)
  {
    auto key = getInput<std::string>("key");
    if (!key || key.value().empty())
      throw RuntimeError("the port [key] is required");
    key_ = key.value();
  }
  static PortsList providedPorts() { return { InputPort<std::string>("key", "blackboard key to look up") }; }

protected:
  NodeStatus tick() override
  {
    const NodeStatus s = config().blackboard->getEntry(key_) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
    if (recorder_)
      recorder_->add(name() + ":" + letter(s));
    return s;
  }

private:
  std::string key_;
  TestEventRecorder* recorder_;
};
}  // namespace

void registerTestLeaves(NodeFactory& factory, TestEventRecorder* recorder)
{
  factory.registerBuilder(makeManifest<TestActionNode>("TestAction", "scripted action for tests"),
                          [recorder](const std::string& name, const NodeConfig& cfg)
                          { return std::make_unique<TestActionNode>(name, cfg, recorder); });
  factory.registerBuilder(makeManifest<TestConditionNode>("TestCondition", "scripted condition for tests"),
                          [recorder](const std::string& name, const NodeConfig& cfg)
                          { return std::make_unique<TestConditionNode>(name, cfg, recorder); });
  factory.registerBuilder(makeManifest<TestHasKeyNode>("TestHasKey", "SUCCESS when a blackboard key resolves"),
                          [recorder](const std::string& name, const NodeConfig& cfg)
                          { return std::make_unique<TestHasKeyNode>(name, cfg, recorder); });
}

}  // namespace adaptive_bt
