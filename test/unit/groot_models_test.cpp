// The Groot2 models (docs/engine.md, "Groot2"): the models of <AdaptiveTask> and its elements
// agree with what the parser and the plugins accept, and a document's model is what it uses.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "adaptive_bt/core/document_models.h"
#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/core/test_leaves.h"
#include "adaptive_bt/lockstep/lockstep_host.h"
#include "adaptive_bt/runtime/adaptive_task_models.h"
#include "adaptive_bt/runtime/adaptive_task_spec.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/strategies/subtree_strategy.h"

using namespace adaptive_bt;
using ::testing::HasSubstr;

namespace
{
const NodeManifest& modelOf(const std::vector<NodeManifest>& models, const std::string& id)
{
  auto it = std::find_if(models.begin(), models.end(), [&](const NodeManifest& m) { return m.registration_id == id; });
  if (it == models.end())
    throw std::runtime_error("no model " + id);
  return *it;
}

const PortInfo* portOf(const NodeManifest& m, const std::string& name)
{
  for (const auto& [port, info] : m.ports)
    if (port == name)
      return &info;
  return nullptr;
}

std::set<std::string> portNames(const NodeManifest& m)
{
  std::set<std::string> names;
  for (const auto& p : m.ports)
    names.insert(p.first);
  return names;
}

/// "a, b, c" after `marker` up to the end of the line, as a set.
std::set<std::string> listAfter(const std::string& text, const std::string& marker)
{
  std::set<std::string> out;
  const size_t at = text.find(marker);
  if (at == std::string::npos)
    return out;
  const std::string list = text.substr(at + marker.size(), text.find('\n', at) - at - marker.size());
  for (StringView piece : splitString(list, ','))
    out.insert(std::string(trim(piece)));
  return out;
}

PluginCatalog shippedCatalog()
{
  PluginCatalog catalog;
  addShippedPlugins(catalog);
  return catalog;
}
}  // namespace

// The model of <AdaptiveTask> declares exactly the attributes the parser accepts (but `name`,
// every node's instance name), read from the parser's own list in its error message.
TEST(AdaptiveTaskModel, DeclaresEveryAttributeTheParserAccepts)
{
  const NodeManifest task = modelOf(adaptiveTaskElementModels(shippedCatalog()), "AdaptiveTask");
  EXPECT_EQ(task.type, NodeType::CONTROL);
  const ParsedAdaptiveTask parsed = parseAdaptiveTask(parseXml(R"(<AdaptiveTask name="t" no_such="1"/>)", "t.xml"));
  ASSERT_FALSE(parsed.problems.empty());
  std::set<std::string> accepted = listAfter(parsed.problems.front().message, "expected ");
  ASSERT_TRUE(accepted.erase("name")) << parsed.problems.front().message;
  EXPECT_EQ(portNames(task), accepted);
  for (const auto& [name, info] : task.ports)
  {
    EXPECT_EQ(info.direction(), PortDirection::INPUT) << name;
    EXPECT_FALSE(info.description().empty()) << name;
  }
  // Defaults are the parser's.
  const AdaptiveTaskSpec defaults;
  EXPECT_EQ(portOf(task, "max_attempts")->defaultValue(), std::to_string(defaults.max_attempts));
  EXPECT_EQ(portOf(task, "state_bin_width")->defaultValue(), parameterText(defaults.state_bin_width));
  EXPECT_EQ(portOf(task, "sensor_timeout_s")->defaultValue(), parameterText(defaults.sensor_timeout_s));
}

// Every child element the parser accepts has a model of the kind Groot2 needs for it.
TEST(AdaptiveTaskModel, ModelsEveryChildElement)
{
  const std::vector<NodeManifest> models = adaptiveTaskElementModels(shippedCatalog());
  const ParsedAdaptiveTask parsed =
      parseAdaptiveTask(parseXml(R"(<AdaptiveTask name="t"><NoSuch/></AdaptiveTask>)", "t.xml"));
  ASSERT_FALSE(parsed.problems.empty());
  std::string message = parsed.problems.front().message;
  std::replace(message.begin(), message.end(), '\n', ' ');
  const size_t expected_at = message.find("expected ");
  ASSERT_NE(expected_at, std::string::npos) << message;
  std::string list = message.substr(expected_at + 9);
  const size_t or_at = list.find(" or ");
  ASSERT_NE(or_at, std::string::npos) << message;
  list.replace(or_at, 4, ", ");
  for (StringView piece : splitString(list, ','))
  {
    const std::string tag(trim(piece));
    SCOPED_TRACE(tag);
    const NodeManifest& m = modelOf(models, tag);
    if (tag == "Setup" || tag == "Exit" || tag == "Recovery")
      EXPECT_EQ(m.type, NodeType::DECORATOR);
    else if (tag == "TaskCondition" || tag == "StrategyCondition")
      EXPECT_EQ(m.type, NodeType::CONDITION);
    else
      EXPECT_EQ(m.type, NodeType::ACTION);
  }
}

// A plugin element's ports: `type`, the base's common parameters, each class's declared ones;
// no `default` attributes (Groot2 would write one class's default into another's element).
TEST(AdaptiveTaskModel, StrategyPortsAreCommonAndDeclaredParameters)
{
  const NodeManifest strategy = modelOf(adaptiveTaskElementModels(shippedCatalog()), "Strategy");
  ASSERT_NE(portOf(strategy, "type"), nullptr);
  for (const PluginParameter& p : Strategy::commonParameters())
    ASSERT_NE(portOf(strategy, p.name), nullptr) << p.name;
  const PortInfo* tree = portOf(strategy, "tree");
  ASSERT_NE(tree, nullptr);
  EXPECT_THAT(tree->description(), HasSubstr("adaptive_bt/SubtreeStrategy: "));
  const PortInfo* twist = portOf(strategy, "twist_rad");
  ASSERT_NE(twist, nullptr);
  EXPECT_EQ(twist->typeName(), "double");
  EXPECT_THAT(twist->description(), HasSubstr("adaptive_bt/JointTwistStrategy: "));
  EXPECT_THAT(twist->description(), HasSubstr("(default 0.5)"));
  for (const auto& [name, info] : strategy.ports)
    EXPECT_FALSE(info.defaultValue()) << name;
}

// Two classes declaring one parameter: one port naming both; of two types: any type.
TEST(AdaptiveTaskModel, ParameterOfTwoClassesIsOnePortNamingBoth)
{
  PluginCatalog catalog;
  catalog.add<Strategy, strategies::SubtreeStrategy>("pkg/One");
  catalog.add<Strategy, strategies::SubtreeStrategy>("pkg/Two");
  catalog.declareParameters("pkg/One", { { "speed", "double", "1", "how fast" } });
  catalog.declareParameters("pkg/Two", { { "speed", "int", "", "a speed level" } });
  const NodeManifest strategy = modelOf(adaptiveTaskElementModels(catalog), "Strategy");
  EXPECT_EQ(
      std::count_if(strategy.ports.begin(), strategy.ports.end(), [](const auto& p) { return p.first == "speed"; }), 1);
  const PortInfo* speed = portOf(strategy, "speed");
  ASSERT_NE(speed, nullptr);
  EXPECT_EQ(speed->typeName(), "AnyTypeAllowed");
  EXPECT_EQ(speed->description(), "pkg/One: how fast (default 1) | pkg/Two: a speed level");
}

// What plugin_description.xml declares for each shipped class is what the class reads: each
// class is initialized with the lockstep host's resources and an extra parameter, whose
// rejection lists the parameters the class read (required ones get a value of their declared
// type first).
TEST(ShippedPluginParameters, DeclaredAreExactlyTheOnesEachClassReads)
{
  const PluginCatalog catalog = shippedCatalog();
  auto host_catalog = std::make_shared<PluginCatalog>(shippedCatalog());
  lockstep::LockstepHost host(sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml"),
                              host_catalog);
  const std::map<std::string, std::string> sample_of_type = {
    { "double", "1" },
    { "int", "1" },
    { "std::string", "joint6" },
    { "std::vector<std::string>", "joint6" },
    { "std::vector<double>", "1" },
  };
  // Required parameters whose values have a form of their own.
  const std::map<std::string, std::string> sample_of_parameter = {
    { "grip_limits_n", "orange:30" },
    { "state", "pressed" },
    { "view_q", "0;0;0;0;0;0" },
    { "place_position_base", "0.3;0;0.2" },
  };
  struct Base
  {
    std::string base_class;
    std::vector<std::string> names;
    std::vector<PluginParameter> common;
    std::function<std::shared_ptr<PluginBase>(const std::string&)> create;
  };
  const std::vector<Base> bases = {
    { "adaptive_bt::Strategy", catalog.names<Strategy>("adaptive_bt::Strategy"), Strategy::commonParameters(),
      [&](const std::string& n) { return catalog.create<Strategy>(n, "adaptive_bt::Strategy"); } },
    { "adaptive_bt::Condition", catalog.names<Condition>("adaptive_bt::Condition"), Condition::commonParameters(),
      [&](const std::string& n) { return catalog.create<Condition>(n, "adaptive_bt::Condition"); } },
    { "adaptive_bt::StrategySelector",
      catalog.names<StrategySelector>("adaptive_bt::StrategySelector"),
      {},
      [&](const std::string& n) { return catalog.create<StrategySelector>(n, "adaptive_bt::StrategySelector"); } },
    { "adaptive_bt::TaskStateEstimator",
      catalog.names<TaskStateEstimator>("adaptive_bt::TaskStateEstimator"),
      {},
      [&](const std::string& n) { return catalog.create<TaskStateEstimator>(n, "adaptive_bt::TaskStateEstimator"); } },
  };
  int checked = 0;
  for (const Base& base : bases)
  {
    for (const std::string& name : base.names)
    {
      SCOPED_TRACE(name);
      const std::vector<PluginParameter>* declared = catalog.declaredParameters(name);
      ASSERT_NE(declared, nullptr) << name << " has no <parameter> declarations in plugin_description.xml";
      std::set<std::string> declared_names;
      for (const PluginParameter& p : *declared)
        declared_names.insert(p.name);
      std::map<std::string, std::string> values = { { "zz_not_a_parameter", "1" } };
      // A continuous strategy needs its range's lower end (a common parameter) to start at all.
      if (name == "adaptive_bt/ItemPlaceStrategy")
        values["parameter_min"] = "0.3";
      std::string message;
      for (int round = 0; round < 8; ++round)
      {
        try
        {
          base.create(name)->initialize("probe", name, ParameterMap(values), host.resources());
          message = "initialize() accepted zz_not_a_parameter";
          break;
        }
        catch (const std::exception& ex)
        {
          message = ex.what();
        }
        if (message.find("required parameter '") == std::string::npos)
          break;
        const std::string key =
            message.substr(message.find("required parameter '") + 20,
                           message.find("' is missing") - message.find("required parameter '") - 20);
        auto p =
            std::find_if(declared->begin(), declared->end(), [&](const PluginParameter& d) { return d.name == key; });
        ASSERT_NE(p, declared->end()) << name << " requires '" << key << "', which it does not declare";
        ASSERT_TRUE(sample_of_type.count(p->type)) << "no sample value for type " << p->type;
        values[key] = sample_of_parameter.count(key) ? sample_of_parameter.at(key) : sample_of_type.at(p->type);
      }
      ASSERT_THAT(message, HasSubstr("unknown parameter 'zz_not_a_parameter'"));
      std::set<std::string> read = listAfter(message, "known parameters: ");
      for (const PluginParameter& c : base.common)
        read.erase(c.name);
      EXPECT_EQ(read, declared_names) << message;
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);  // every shipped strategy, condition, selector and estimator
}

// A document's model: what it uses but built-ins, sorted, subtrees last with their remappings.
TEST(DocumentModel, IsWhatTheDocumentUses)
{
  NodeFactory factory;
  registerTestLeaves(factory, nullptr);
  const char* const xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <TestCondition name="c" script="S"/>
      <SubTree ID="Sub" goal="{goal}" speed="0.5" _autoremap="false"/>
      <TestAction script="S"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><TestAction script="S"/></BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Sub"><input_port name="goal" default="{goal}">where to go</input_port></SubTree>
  </TreeNodesModel>
</root>)";
  const XmlElement model = documentNodesModel(factory, parseXml(xml, "doc.xml"));
  ASSERT_EQ(model.children.size(), 3u);
  EXPECT_EQ(*model.children[0].attribute("ID"), "TestAction");
  EXPECT_EQ(writeXml(model.children[0]), writeXml(factory.nodeModel("TestAction")));
  EXPECT_EQ(*model.children[1].attribute("ID"), "TestCondition");
  const XmlElement& sub = model.children[2];
  EXPECT_EQ(sub.tag, "SubTree");
  ASSERT_EQ(sub.children.size(), 2u);
  // The written port is kept as written; the undeclared literal becomes an input port.
  EXPECT_EQ(sub.children[0].tag, "input_port");
  EXPECT_EQ(sub.children[0].text, "where to go");
  EXPECT_EQ(*sub.children[0].attribute("default"), "{goal}");
  EXPECT_EQ(sub.children[1].tag, "input_port");
  EXPECT_EQ(*sub.children[1].attribute("name"), "speed");
}

TEST(DocumentModel, UnknownElementNamesTheWayOut)
{
  NodeFactory factory;
  try
  {
    documentNodesModel(factory, parseXml(R"(<root BTCPP_format="4"><BehaviorTree ID="M">
<MyNode/></BehaviorTree></root>)",
                                         "doc.xml"));
    FAIL() << "expected a LoadError";
  }
  catch (const LoadError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("doc.xml:2"));
    EXPECT_THAT(e.what(), HasSubstr("<MyNode> is neither a registered node type nor an element model"));
  }
}

// The model replaces the document's own, the rest (comments included) stays; without one it
// goes before </root>; writing twice changes nothing.
TEST(DocumentModel, ReplacesOnlyTheModel)
{
  NodeFactory factory;
  registerTestLeaves(factory, nullptr);
  const std::string head = R"(<root BTCPP_format="4">
  <!-- a comment with <TreeNodesModel> in it -->
  <BehaviorTree ID="Main">
    <TestAction script="S"/>
  </BehaviorTree>
)";
  const std::string with_old = head + R"(
  <TreeNodesModel>
    <Action ID="Gone"/>
  </TreeNodesModel>
</root>
)";
  const XmlElement model = documentNodesModel(factory, parseXml(with_old, "doc.xml"));
  const std::string replaced = withTreeNodesModel(with_old, model, "doc.xml");
  const std::string expected_model = R"(  <TreeNodesModel>
    <Action ID="TestAction">
)";
  EXPECT_EQ(replaced.substr(0, head.size() + 1), head + "\n");
  EXPECT_THAT(replaced, HasSubstr(expected_model));
  EXPECT_THAT(replaced, ::testing::Not(HasSubstr("Gone")));
  EXPECT_EQ(replaced.substr(replaced.size() - 8), "</root>\n");
  EXPECT_EQ(withTreeNodesModel(replaced, model, "doc.xml"), replaced);

  const std::string without = head + "</root>\n";
  const std::string inserted = withTreeNodesModel(without, model, "doc.xml");
  EXPECT_EQ(inserted, replaced);
}

// --models prints the element models with the node types, sorted by ID.
TEST(DocumentModel, FactoryModelsIncludeElementModels)
{
  NodeFactory factory;
  for (NodeManifest& m : adaptiveTaskElementModels(shippedCatalog()))
    factory.registerElementModel(std::move(m));
  const std::string xml = factory.treeNodesModelXml(false);
  EXPECT_THAT(xml, HasSubstr(R"(<Control ID="AdaptiveTask">)"));
  EXPECT_THAT(xml, HasSubstr(R"(<Decorator ID="Recovery">)"));
  EXPECT_LT(xml.find(R"(ID="AdaptiveTask")"), xml.find(R"(ID="Strategy")"));
  EXPECT_THROW(factory.registerSimpleAction("Strategy", [](TreeNode&) { return NodeStatus::SUCCESS; }), LogicError);
}
