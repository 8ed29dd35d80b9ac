#pragma once

// Plugins that misbehave on command, a fake arm and a small harness, for the runtime's tests of
// what happens when a strategy, condition, selector or estimator throws, and of stopping.

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/core/clock.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/shipped_plugins.h"

namespace adaptive_bt::test
{
/// What happened, in order, and the arm's state.
struct Journal
{
  std::vector<std::string> log;
  int tick = 0;
  bool arm_moving = false;
  int arm_cancels = 0;
  void add(const std::string& what) { log.push_back(what + "@" + std::to_string(tick)); }
  bool has(const std::string& prefix) const
  {
    for (const auto& l : log)
      if (l.rfind(prefix, 0) == 0)
        return true;
    return false;
  }
  int tickOf(const std::string& prefix) const
  {
    for (const auto& l : log)
      if (l.rfind(prefix, 0) == 0)
        return std::stoi(l.substr(l.find('@') + 1));
    return -1;
  }
};

/// ArmMotion that only records whether it moves.
class FakeArm : public ArmMotion
{
public:
  explicit FakeArm(std::shared_ptr<Journal> j) : journal_(std::move(j)) {}
  const std::vector<std::string>& jointNames() const override { return names_; }
  std::vector<double> currentPositions() const override { return { 0.0 }; }
  std::pair<double, double> jointLimits(size_t) const override { return { -1.0, 1.0 }; }
  std::string start(const std::vector<std::vector<double>>&, const std::vector<double>&) override
  {
    journal_->arm_moving = true;
    return "";
  }
  MotionStatus status() const override
  {
    MotionStatus s;
    s.state = journal_->arm_moving ? MotionStatus::State::RUNNING : MotionStatus::State::IDLE;
    return s;
  }
  void cancel() override
  {
    journal_->arm_moving = false;
    journal_->arm_cancels++;
  }

private:
  std::shared_ptr<Journal> journal_;
  std::vector<std::string> names_ { "wrist" };
};

/// A strategy that moves the arm for `ticks` ticks and succeeds. On command its node throws on
/// a given tick of a given attempt (`throw_in_attempt`, 1-based; `throw_on_tick`), or its halt
/// throws (`throw_on_halt`, and then it does not stop the arm itself).
class MisbehavingStrategy : public Strategy
{
public:
  explicit MisbehavingStrategy(std::shared_ptr<Journal> j) : journal_(std::move(j)) {}
  std::string subtreeXml() const override
  {
    return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"" + subtreeId() + "\"><" + nodeId("Move") +
           "/></BehaviorTree></root>";
  }
  int attempts = 0;

  class MoveNode : public StatefulActionNode
  {
  public:
    MoveNode(const std::string& name, const NodeConfig& config, MisbehavingStrategy* owner)
        : StatefulActionNode(name, config), owner_(owner)
    {
    }
    static PortsList providedPorts() { return {}; }

  protected:
    NodeStatus onStart() override
    {
      n_ = 0;
      owner_->attempts++;
      owner_->journal_->add("start(" + owner_->name() + ")");
      owner_->arm_->start({ { 0.5 } }, { 1.0 });
      return NodeStatus::RUNNING;
    }
    NodeStatus onRunning() override
    {
      ++n_;
      owner_->journal_->add("run(" + owner_->name() + ")");
      if (owner_->attempts == owner_->throw_in_attempt_ && n_ == owner_->throw_on_tick_)
        throw std::runtime_error("motion planner crashed");
      if (n_ >= owner_->ticks_)
      {
        owner_->journal_->arm_moving = false;  // the motion is complete
        return NodeStatus::SUCCESS;
      }
      return NodeStatus::RUNNING;
    }
    void onHalted() override
    {
      owner_->journal_->add("halt(" + owner_->name() + ")");
      if (owner_->throw_on_halt_)
        throw std::runtime_error("cannot stop");
      owner_->arm_->cancel();
    }

  private:
    MisbehavingStrategy* owner_;
    int n_ = 0;
  };

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override
  {
    arm_ = resources.getShared<ArmMotion>(describe());
    ticks_ = params.get<int>("ticks", 5);
    throw_in_attempt_ = params.get<int>("throw_in_attempt", 0);
    throw_on_tick_ = params.get<int>("throw_on_tick", 2);
    throw_on_halt_ = params.get<bool>("throw_on_halt", false);
  }
  void onRegisterNodes(NodeFactory& factory) override
  {
    MisbehavingStrategy* self = this;
    factory.registerBuilder(makeManifest<MoveNode>(nodeId("Move")), [self](const std::string& n, const NodeConfig& c)
                            { return std::make_unique<MoveNode>(n, c, self); });
  }

private:
  std::shared_ptr<Journal> journal_;
  std::shared_ptr<ArmMotion> arm_;
  int ticks_ = 5;
  int throw_in_attempt_ = 0;
  int throw_on_tick_ = 2;
  bool throw_on_halt_ = false;
};

/// A condition of either kind (`task`), satisfied or not (`satisfied`, for a task condition:
/// done) from its `after`-th check of an attempt on; throws on its `throw_on_check`-th check of
/// attempt `throw_in_attempt` (or every attempt when 0), or in resetForAttempt (`throw_on_reset`).
class MisbehavingCondition : public Condition
{
public:
  explicit MisbehavingCondition(std::shared_ptr<Journal> j) : journal_(std::move(j)) {}
  ConditionKind kind() const override { return task_ ? ConditionKind::TASK : ConditionKind::STRATEGY; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry&) override
  {
    task_ = params.get<bool>("task", false);
    after_ = params.get<int>("after", 1000000);
    throw_on_check_ = params.get<int>("throw_on_check", 0);
    throw_in_attempt_ = params.get<int>("throw_in_attempt", 0);
    throw_on_reset_ = params.get<bool>("throw_on_reset", false);
  }
  void onResetForAttempt() override
  {
    checks_ = 0;
    ++attempt_;
    if (throw_on_reset_ && (throw_in_attempt_ == 0 || attempt_ == throw_in_attempt_))
      throw std::runtime_error("reset failed");
  }
  ConditionResult onCheck(const ConditionContext&) override
  {
    ++checks_;
    if (throw_on_check_ > 0 && checks_ == throw_on_check_ && (throw_in_attempt_ == 0 || attempt_ == throw_in_attempt_))
    {
      journal_->add("throw(" + name() + ")");
      throw std::runtime_error("sensor driver crashed");
    }
    const bool reached = checks_ >= after_;
    return task_ ? ConditionResult { reached, reached ? "done" : "" }
                 : ConditionResult { !reached, reached ? "limit reached" : "" };
  }

private:
  std::shared_ptr<Journal> journal_;
  bool task_ = false;
  int after_ = 1000000;
  int throw_on_check_ = 0;
  int throw_in_attempt_ = 0;
  bool throw_on_reset_ = false;
  int checks_ = 0;
  int attempt_ = 0;
};

/// Picks the first candidate; throws on its `throw_on_call`-th call. Records the states it saw.
class MisbehavingSelector : public StrategySelector
{
public:
  std::vector<TaskState> seen;

protected:
  void onInitialize(const ParameterMap& params, const ResourceRegistry&) override
  {
    throw_on_call_ = params.get<int>("throw_on_call", 0);
  }
  Selection onSelect(const SelectionRequest& request) override
  {
    seen.push_back(request.state);
    if (++calls_ == throw_on_call_)
      throw std::runtime_error("selector database unreachable");
    Selection s;
    s.feasible = true;
    s.strategy = request.candidates.front()->name();
    for (const Strategy* c : request.candidates)
    {
      StrategyAssessment a;
      a.strategy = c->name();
      s.assessments.push_back(a);
    }
    s.reason = "first";
    return s;
  }

private:
  int throw_on_call_ = 0;
  int calls_ = 0;
};

/// A task state that counts up by one per estimate; `fail` = throw | nan makes estimates number
/// `fail_from` to `fail_to` (1-based, inclusive) fail that way.
class MisbehavingEstimator : public TaskStateEstimator
{
protected:
  void onInitialize(const ParameterMap& params, const ResourceRegistry&) override
  {
    fail_ = params.get<std::string>("fail", "");
    fail_from_ = params.get<int>("fail_from", 1);
    fail_to_ = params.get<int>("fail_to", 1000000);
  }
  void onBeginTrial(const std::optional<double>&) override {}
  TaskState onEstimate() const override
  {
    ++calls_;
    if (calls_ >= fail_from_ && calls_ <= fail_to_)
    {
      if (fail_ == "throw")
        throw std::runtime_error("camera unplugged");
      if (fail_ == "nan")
      {
        TaskState s;
        s.value = std::numeric_limits<double>::quiet_NaN();
        s.goal = 10.0;
        return s;
      }
    }
    TaskState s;
    s.value = 0.0;
    s.goal = 10.0;
    return s;
  }

private:
  std::string fail_;
  int fail_from_ = 1;
  int fail_to_ = 1000000;
  mutable int calls_ = 0;
};

/// Ticks a recovery for `ticks` ticks (a retract), logging when it starts and ends.
class RecoverNode : public StatefulActionNode
{
public:
  RecoverNode(const std::string& name, const NodeConfig& config, std::shared_ptr<Journal> j)
      : StatefulActionNode(name, config), journal_(std::move(j))
  {
  }
  static PortsList providedPorts() { return {}; }

protected:
  NodeStatus onStart() override
  {
    journal_->add("recover");
    n_ = 0;
    return NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override
  {
    if (++n_ < 3)
      return NodeStatus::RUNNING;
    journal_->add("recovered");
    return NodeStatus::SUCCESS;
  }
  void onHalted() override { journal_->add("recover_halted"); }

private:
  std::shared_ptr<Journal> journal_;
  int n_ = 0;
};

struct Kit
{
  std::shared_ptr<Journal> journal = std::make_shared<Journal>();
  std::shared_ptr<ResourceRegistry> resources = std::make_shared<ResourceRegistry>();
  std::shared_ptr<PluginCatalog> catalog = std::make_shared<PluginCatalog>();
  std::shared_ptr<SqliteExperienceStore> store = std::make_shared<SqliteExperienceStore>(":memory:");
  std::shared_ptr<ManualClock> clock = std::make_shared<ManualClock>();
  std::unique_ptr<NodeFactory> factory = std::make_unique<NodeFactory>();
  std::unique_ptr<AdaptiveRuntime> runtime;
  std::vector<RuntimeEvent> events;
  std::shared_ptr<MisbehavingSelector> last_selector;

  Kit()
  {
    resources->add<ArmMotion>(std::make_shared<FakeArm>(journal));
    addShippedPlugins(*catalog);
    auto j = journal;
    catalog->addFactory<Strategy>("test/Misbehaving", [j] { return std::make_shared<MisbehavingStrategy>(j); });
    catalog->addFactory<Condition>("test/Misbehaving", [j] { return std::make_shared<MisbehavingCondition>(j); });
    catalog->addFactory<StrategySelector>("test/Misbehaving",
                                          [this]
                                          {
                                            last_selector = std::make_shared<MisbehavingSelector>();
                                            return last_selector;
                                          });
    catalog->add<TaskStateEstimator, MisbehavingEstimator>("test/Misbehaving");
    runtime = std::make_unique<AdaptiveRuntime>(resources, catalog, store);
    runtime->install(*factory);
    runtime->setEventSink(
        [this](const RuntimeEvent& e)
        {
          events.push_back(e);
          if (std::getenv("ABT_TEST_VERBOSE"))
            std::cerr << e.toJson() << "\n";
        });
    factory->setClock(clock);
    factory->registerBuilder(makeManifest<RecoverNode>("Recover"), [j](const std::string& n, const NodeConfig& c)
                             { return std::make_unique<RecoverNode>(n, c, j); });
  }

  Tree load(const std::string& task_body)
  {
    return factory->createTreeFromText(
        R"(<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">)" + task_body +
            "</BehaviorTree></root>",
        nullptr, "task.xml");
  }

  /// One root tick per 10 ms until the root completes.
  NodeStatus run(Tree& tree, int max_ticks = 2000)
  {
    for (int i = 0; i < max_ticks; ++i)
    {
      journal->tick++;
      clock->advance(std::chrono::milliseconds(10));
      const NodeStatus s = tree.tickOnce();
      if (s != NodeStatus::RUNNING)
        return s;
    }
    return NodeStatus::RUNNING;
  }

  std::vector<const RuntimeEvent*> eventsOf(RuntimeEvent::Type type) const
  {
    std::vector<const RuntimeEvent*> out;
    for (const auto& e : events)
      if (e.type == type)
        out.push_back(&e);
    return out;
  }
};

}  // namespace adaptive_bt::test
