// The stages of loading an <AdaptiveTask>, each on its own: parse (element -> spec), validate
// (against what exists), expand (a pure function, checked against golden files), and
// instantiating all or nothing through the runtime.
//
// Regenerate the golden files after an intended change of the expansion with
//   ABT_UPDATE_GOLDEN=1 build/devel/lib/adaptive_bt/adaptive_task_spec_test
// and review the diff.

#include "adaptive_bt/runtime/adaptive_task_spec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/runtime/adaptive_task_expansion.h"
#include "adaptive_bt/runtime/adaptive_task_validation.h"
#include "adaptive_bt/shipped_plugins.h"

using namespace adaptive_bt;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

namespace
{
XmlElement taskElement(const std::string& xml)
{
  return parseXml(xml, "task.xml");
}

const char* const kFullTask = R"(<AdaptiveTask name="tighten" max_attempts="3" max_total_attempts="30"
    state_window="-0.3;0.3" state_bin_width="0.02">
  <Selector name="selector" type="adaptive_bt/CostMinimizingSelector"/>
  <Estimator name="rotation" type="adaptive_bt/ValveRotationEstimator" mode="tighten"/>
  <Strategy name="low" type="pkg/Twist" speed="1"/>
  <Strategy name="high" type="pkg/Twist" speed="0.2"/>
  <TaskCondition name="tight" type="pkg/Tight"/>
  <StrategyCondition name="effort" type="adaptive_bt/EffortLimitCondition"/>
  <Setup><View/></Setup>
  <Exit><Retract/></Exit>
  <Recovery><Sequence><Open/><Retract/></Sequence></Recovery>
</AdaptiveTask>)";

/// A directory of instances and types, for validation without a runtime.
class FakeDirectory : public PluginDirectory
{
public:
  std::map<std::pair<PluginKind, std::string>, Instance> instances;
  std::vector<std::string> types = { "adaptive_bt/CostMinimizingSelector", "adaptive_bt/ValveRotationEstimator",
                                     "adaptive_bt/EffortLimitCondition", "pkg/Twist", "pkg/Tight" };
  std::map<std::string, AdaptiveTaskSpec> tasks;

  std::optional<Instance> findInstance(PluginKind kind, const std::string& name) const override
  {
    auto it = instances.find({ kind, name });
    return it == instances.end() ? std::nullopt : std::optional<Instance>(it->second);
  }
  std::vector<std::string> instanceNames(PluginKind kind) const override
  {
    std::vector<std::string> out;
    for (const auto& kv : instances)
      if (kv.first.first == kind)
        out.push_back(kv.first.second);
    return out;
  }
  std::vector<std::string> knownTypes(PluginKind) const override { return types; }
  const AdaptiveTaskSpec* findTask(const std::string& name) const override
  {
    auto it = tasks.find(name);
    return it == tasks.end() ? nullptr : &it->second;
  }
};

std::vector<std::string> messages(const std::vector<SpecProblem>& problems)
{
  std::vector<std::string> out;
  for (const auto& p : problems)
    out.push_back(p.where.str() + ": " + p.message);
  return out;
}

std::string readFile(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Compares `actual` with the golden file, or rewrites it when ABT_UPDATE_GOLDEN is set.
void expectGolden(const std::string& name, const std::string& actual)
{
  const std::string path = std::string(ABT_TEST_DATA_DIR) + "/golden/" + name;
  if (std::getenv("ABT_UPDATE_GOLDEN"))
  {
    std::ofstream(path) << actual;
    return;
  }
  const std::string expected = readFile(path);
  ASSERT_FALSE(expected.empty()) << "missing golden file " << path << " (run with ABT_UPDATE_GOLDEN=1)";
  EXPECT_EQ(actual, expected) << "the expansion differs from " << path;
}

}  // namespace

//----------------------------------------------------------------------------- 1. parse

TEST(AdaptiveTaskSpec, ParseReadsEveryAttributeAndChild)
{
  const ParsedAdaptiveTask parsed = parseAdaptiveTask(taskElement(kFullTask));
  ASSERT_TRUE(parsed.problems.empty()) << messages(parsed.problems).front();
  const AdaptiveTaskSpec& s = parsed.spec;
  EXPECT_EQ(s.name, "tighten");
  EXPECT_EQ(s.max_attempts, 3);
  EXPECT_EQ(s.max_total_attempts, 30);
  EXPECT_EQ(s.effectiveMaxTotalAttempts(), 30);
  EXPECT_DOUBLE_EQ(s.state_window_lo, -0.3);
  EXPECT_DOUBLE_EQ(s.state_window_hi, 0.3);
  EXPECT_DOUBLE_EQ(s.state_bin_width, 0.02);
  EXPECT_DOUBLE_EQ(s.sensor_timeout_s, 2.0);  // the default
  ASSERT_TRUE(s.selector && s.estimator);
  EXPECT_EQ(*s.selector->type, "adaptive_bt/CostMinimizingSelector");
  EXPECT_EQ(s.estimator->params.at("mode"), "tighten");
  ASSERT_EQ(s.strategies.size(), 2u);
  EXPECT_EQ(s.strategies[1].name, "high");
  EXPECT_EQ(s.strategies[1].params.at("speed"), "0.2");
  EXPECT_EQ(s.strategies[1].where.line, 6);
  EXPECT_EQ(s.task_conditions.front().name, "tight");
  EXPECT_EQ(s.strategy_conditions.front().kind, PluginKind::CONDITION);
  ASSERT_TRUE(s.setup && s.exit && s.recovery);
  EXPECT_EQ(s.setup->tag, "View");
  EXPECT_EQ(s.recovery->tag, "Sequence");
  EXPECT_EQ(s.where.str(), "task.xml:1");
}

TEST(AdaptiveTaskSpec, DefaultsAndAttributeReferences)
{
  const ParsedAdaptiveTask parsed = parseAdaptiveTask(
      taskElement(R"(<AdaptiveTask name="t" selector="shared"><Strategy name="a" type="x"/></AdaptiveTask>)"));
  ASSERT_TRUE(parsed.problems.empty());
  EXPECT_EQ(parsed.spec.max_attempts, 5);
  EXPECT_EQ(parsed.spec.effectiveMaxTotalAttempts(), 100);
  ASSERT_TRUE(parsed.spec.selector);
  EXPECT_TRUE(parsed.spec.selector->from_attribute);
  EXPECT_FALSE(parsed.spec.selector->type);
  EXPECT_FALSE(parsed.spec.estimator);
}

TEST(AdaptiveTaskSpec, ParseCollectsEveryProblemWithItsLine)
{
  const ParsedAdaptiveTask parsed = parseAdaptiveTask(taskElement(R"(<AdaptiveTask name="t" max_attempts="five"
      retries="2">
    <Strategy type="x"/>
    <Setup><A/><B/></Setup>
    <Stup/>
    <Selector name="s" type="x"><Nested/></Selector>
  </AdaptiveTask>)"));
  EXPECT_THAT(messages(parsed.problems),
              ElementsAre(HasSubstr("task.xml:1: <AdaptiveTask>: unknown attribute 'retries'"),
                          HasSubstr("task.xml:1: <AdaptiveTask name=\"t\">: max_attempts=\"five\""),
                          HasSubstr("task.xml:3: <Strategy> needs a name attribute"),
                          HasSubstr("task.xml:4: <Setup> must hold exactly one node (use a Sequence for several), "
                                    "found 2"),
                          HasSubstr("task.xml:5: <AdaptiveTask> cannot contain <Stup>"),
                          HasSubstr("task.xml:6: <Selector> takes attributes (its parameters), not child elements")));
}

TEST(AdaptiveTaskSpec, ThrowIfProblemsNamesTheFirstAndListsTheRest)
{
  EXPECT_NO_THROW(throwIfProblems({}, "t"));
  try
  {
    throwIfProblems({ { { "a.xml", 3 }, "first" }, { { "a.xml", 7 }, "second" }, { { "a.xml", 9 }, "third" } }, "t");
    FAIL();
  }
  catch (const LoadError& e)
  {
    EXPECT_EQ(e.file(), "a.xml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(std::string(e.what()),
              "a.xml:3: first\n  and 2 more problems in <AdaptiveTask name=\"t\">:\n"
              "  a.xml:7: second\n  a.xml:9: third");
  }
}

//-------------------------------------------------------------------------- 2. validate

TEST(AdaptiveTaskValidation, AWellFormedTaskHasNoProblems)
{
  FakeDirectory dir;
  EXPECT_TRUE(validateAdaptiveTask(parseAdaptiveTask(taskElement(kFullTask)).spec, dir).empty());
}

TEST(AdaptiveTaskValidation, ReportsEveryProblemAtOnce)
{
  FakeDirectory dir;
  dir.instances[{ PluginKind::CONDITION, "effort" }] = { "adaptive_bt/EffortLimitCondition", {} };
  dir.instances[{ PluginKind::STRATEGY, "low" }] = { "pkg/Twist", { { "speed", "2" } } };
  const auto spec = parseAdaptiveTask(taskElement(R"(<AdaptiveTask name="t" max_attempts="0" state_bin_width="0"
      sensor_timeout_s="-1" state_window="1;-1">
    <Strategy name="low" type="pkg/Twist" speed="1"/>
    <Strategy name="low" type="pkg/Twist"/>
    <Strategy name="mystery"/>
    <Strategy name="odd" type="pkg/Twst"/>
    <TaskCondition name="effort" type="pkg/Tight"/>
  </AdaptiveTask>)"))
                        .spec;
  EXPECT_THAT(
      messages(validateAdaptiveTask(spec, dir)),
      ElementsAre(HasSubstr("max_attempts must be at least 1, found 0"),
                  HasSubstr("sensor_timeout_s must be a number >= 0 (seconds), found -1"),
                  HasSubstr("state_bin_width must be a positive number, found 0"),
                  HasSubstr("state_window must be 's_L;s_U' with s_L <= s_U, found 1;-1"),
                  HasSubstr("names no selector"), HasSubstr("task.xml:4: strategy 'low' is listed twice"),
                  HasSubstr("task.xml:3: strategy 'low' already exists with other parameters (speed=2)"),
                  // With a type and no parameters the element means the defaults, not speed=2.
                  HasSubstr("task.xml:4: strategy 'low' already exists with other parameters (speed=2)"),
                  HasSubstr("task.xml:5: <Strategy name=\"mystery\"> names no existing strategy instance and has no "
                            "type attribute"),
                  HasSubstr("task.xml:6: no adaptive_bt::Strategy plugin named 'pkg/Twst'; known: "),
                  HasSubstr("task.xml:7: condition 'effort' already exists with type adaptive_bt/EffortLimitCondition, "
                            "not pkg/Tight")));
}

TEST(AdaptiveTaskValidation, AReloadIsFineARedefinitionIsNot)
{
  FakeDirectory dir;
  const auto spec = parseAdaptiveTask(taskElement(kFullTask)).spec;
  dir.tasks["tighten"] = spec;
  EXPECT_TRUE(validateAdaptiveTask(spec, dir).empty());
  std::string other = kFullTask;
  other.replace(other.find("max_attempts=\"3\""), 16, "max_attempts=\"4\"");
  EXPECT_THAT(messages(validateAdaptiveTask(parseAdaptiveTask(taskElement(other)).spec, dir)),
              ElementsAre(HasSubstr("adaptive task 'tighten' is already defined differently (at task.xml:1)")));
}

TEST(AdaptiveTaskValidation, AnAttributeReferenceMustExist)
{
  FakeDirectory dir;
  dir.instances[{ PluginKind::SELECTOR, "other" }] = { "adaptive_bt/CostMinimizingSelector", {} };
  const auto spec =
      parseAdaptiveTask(taskElement(R"(<AdaptiveTask name="t" selector="shared"><Strategy name="a" type="pkg/Twist"/>
      </AdaptiveTask>)"))
          .spec;
  EXPECT_THAT(messages(validateAdaptiveTask(spec, dir)),
              ElementsAre(HasSubstr("selector 'shared' (selector=\"shared\" of the task) does not exist; existing "
                                    "selector instances: other")));
}

//---------------------------------------------------------------------------- 4. expand

TEST(AdaptiveTaskExpansion, FullTaskMatchesItsGoldenFile)
{
  const auto spec = parseAdaptiveTask(taskElement(kFullTask)).spec;
  StrategyExpansion low { "low", "Strategy.low", { "low.pose_limit" }, {} };
  StrategyExpansion high { "high", "Strategy.high", {}, { parseXml("<CheckCondition condition=\"shared\"/>", "x") } };
  XmlElement root;
  root.tag = "root";
  root.attributes = { { "BTCPP_format", "4" } };
  XmlElement tree;
  tree.tag = "BehaviorTree";
  tree.attributes = { { "ID", "Main" } };
  tree.children.push_back(expandAdaptiveTask(spec, { low, high }));
  root.children.push_back(tree);
  expectGolden("adaptive_task_full.xml", writeXml(root));
}

TEST(AdaptiveTaskExpansion, WithoutTaskConditionsTheGuardedStrategyIsTheMonitor)
{
  const auto spec =
      parseAdaptiveTask(
          taskElement(R"(<AdaptiveTask name="place"><Selector name="s" type="x"/><Strategy name="put" type="y"/>
          </AdaptiveTask>)"))
          .spec;
  expectGolden("adaptive_task_minimal.xml", writeXml(expandAdaptiveTask(spec, { { "put", "PutDown", {}, {} } })));
}

TEST(AdaptiveTaskExpansion, IsAPureFunctionOfItsInput)
{
  const auto spec = parseAdaptiveTask(taskElement(kFullTask)).spec;
  const std::vector<StrategyExpansion> strategies = { { "low", "L", {}, {} }, { "high", "H", {}, {} } };
  EXPECT_EQ(writeXml(expandAdaptiveTask(spec, strategies)), writeXml(expandAdaptiveTask(spec, strategies)));
  const XmlElement loop = expandAdaptiveTask(spec, strategies);
  EXPECT_EQ(loop.line, 1);
  EXPECT_EQ(loop.fileName(), "task.xml");
  EXPECT_EQ(*loop.attribute("max_attempts"), "3");
}

//--------------------------------------------------------- 3. instantiate, all or nothing

namespace
{
/// A strategy that registers a node type; its `fail` parameter makes initialization throw.
class NodeStrategy : public Strategy
{
public:
  std::string subtreeXml() const override
  {
    return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"" + subtreeId() + "\"><" + nodeId("Act") +
           "/></BehaviorTree></root>";
  }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry&) override
  {
    if (params.get<bool>("fail", false))
      throw RuntimeError(describe() + ": asked to fail");
  }
  void onRegisterNodes(NodeFactory& factory) override
  {
    factory.registerSimpleAction(nodeId("Act"), [](TreeNode&) { return NodeStatus::SUCCESS; });
  }
};

std::string taskDocument(const std::string& second_strategy_params)
{
  return R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><AdaptiveTask name="t">
      <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
      <Strategy name="first" type="test/NodeStrategy"/>
      <Strategy name="second" type="test/NodeStrategy" )" +
         second_strategy_params + R"(/>
      </AdaptiveTask></BehaviorTree></root>)";
}

/// The shipped plugins and NodeStrategy, a runtime installed into a factory.
struct NodeStrategyRig
{
  std::shared_ptr<PluginCatalog> catalog = makeCatalog();
  AdaptiveRuntime runtime { nullptr, catalog, nullptr };
  NodeFactory factory;
  NodeStrategyRig() { runtime.install(factory); }
  static std::shared_ptr<PluginCatalog> makeCatalog()
  {
    auto c = std::make_shared<PluginCatalog>();
    addShippedPlugins(*c);
    c->add<Strategy, NodeStrategy>("test/NodeStrategy");
    return c;
  }
};

}  // namespace

TEST(AdaptiveTaskInstantiation, AFailedLoadLeavesNothingSoACorrectedReloadWorks)
{
  NodeStrategyRig rig;
  AdaptiveRuntime& runtime = rig.runtime;
  NodeFactory& factory = rig.factory;

  try
  {
    factory.createTreeFromText(taskDocument("fail=\"true\""), nullptr, "task.xml");
    FAIL() << "loaded a strategy that refuses to initialize";
  }
  catch (const LoadError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("task.xml:4: strategy 'second' (test/NodeStrategy): asked to fail"));
  }
  // Nothing of the failed load is left: no instance, no node type, no task.
  EXPECT_FALSE(factory.isRegistered("first.Act"));
  EXPECT_TRUE(runtime.taskNames().empty());

  Tree tree = factory.createTreeFromText(taskDocument(""), nullptr, "task.xml");
  EXPECT_TRUE(factory.isRegistered("first.Act"));
  EXPECT_TRUE(factory.isRegistered("second.Act"));
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_THAT(runtime.taskNames(), ElementsAre("t"));
}

TEST(AdaptiveTaskInstantiation, ATaskOfADocumentThatFailsLaterIsTakenBack)
{
  NodeStrategyRig rig;
  AdaptiveRuntime& runtime = rig.runtime;
  NodeFactory& factory = rig.factory;
  // The task itself is fine; the element after it is not, so the document fails after the
  // task's expander returned.
  auto document = [](const std::string& first_params, const std::string& after_task)
  {
    return R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><Sequence><AdaptiveTask name="t">
      <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
      <Strategy name="first" type="test/NodeStrategy" )" +
           first_params + R"(/>
      </AdaptiveTask>)" +
           after_task + R"(</Sequence></BehaviorTree></root>)";
  };
  EXPECT_THROW(factory.createTreeFromText(document("", "<NoSuchNode/>"), nullptr, "task.xml"), LoadError);
  EXPECT_TRUE(runtime.taskNames().empty()) << "the failed document's task is still defined";
  EXPECT_FALSE(factory.isRegistered("first.Act")) << "its strategy's node type is still registered";

  // Corrected, and with another parameter for the strategy: a redefinition would be refused
  // ("already exists with other parameters") had the failed load left its instance behind.
  Tree tree = factory.createTreeFromText(document("fail=\"false\"", "<AlwaysSuccess/>"), nullptr, "task.xml");
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_THAT(runtime.taskNames(), ElementsAre("t"));

  // A failed reload of a task that is defined keeps the definition it had.
  EXPECT_THROW(factory.createTreeFromText(document("fail=\"false\"", "<NoSuchNode/>"), nullptr, "task.xml"), LoadError);
  EXPECT_THAT(runtime.taskNames(), ElementsAre("t"));
  EXPECT_TRUE(factory.isRegistered("first.Act"));
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
}

TEST(AdaptiveTaskInstantiation, EveryPluginProblemOfATaskIsReportedTogether)
{
  NodeStrategyRig rig;
  NodeFactory& factory = rig.factory;
  const std::string xml = R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><AdaptiveTask name="t">
      <Selector name="sel" type="adaptive_bt/FixedOrderSelector" ordr="a"/>
      <Strategy name="a" type="test/NodeStrategy" fail="true"/>
      <TaskCondition name="limit" type="adaptive_bt/EffortLimitCondition"/>
      </AdaptiveTask></BehaviorTree></root>)";
  try
  {
    factory.createTreeFromText(xml, nullptr, "task.xml");
    FAIL();
  }
  catch (const LoadError& e)
  {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("task.xml:2: selector 'sel' (adaptive_bt/FixedOrderSelector): unknown parameter "
                                "'ordr'"));
    EXPECT_THAT(what, HasSubstr("task.xml:3: strategy 'a' (test/NodeStrategy): asked to fail"));
    EXPECT_THAT(what, HasSubstr("task.xml:4: condition 'limit' (adaptive_bt/EffortLimitCondition) needs a resource of "
                                "type adaptive_bt::JointStateSource"));
  }
}
