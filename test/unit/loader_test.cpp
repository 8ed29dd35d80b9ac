// XML loading: the v4 format, includes, models, write-back, and every rejection path with
// the file, line and message it gives.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "adaptive_bt/core/builtin_nodes.h"
#include "trace_helpers.h"

using namespace abt_test;
using ::testing::HasSubstr;
using ::testing::Not;

namespace
{
std::string loadError(const std::string& xml, const std::string& file = "tree.xml")
{
  NodeFactory f;
  registerTestLeaves(f, nullptr);
  try
  {
    f.createTreeFromText(xml, nullptr, file);
  }
  catch (const LoadError& ex)
  {
    return ex.what();
  }
  return "NO ERROR";
}

std::string tmpDir()
{
  const auto dir = std::filesystem::temp_directory_path() / ("abt_loader_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

void writeFile(const std::string& path, const std::string& text)
{
  std::ofstream(path) << text;
}
}  // namespace

TEST(LoaderErrors, MalformedXmlGivesFileAndLine)
{
  const std::string msg =
      loadError("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Sequence>\n</BehaviorTree></root>");
  EXPECT_THAT(msg, HasSubstr("tree.xml:"));
  EXPECT_THAT(msg, HasSubstr("malformed XML"));
}

TEST(LoaderErrors, WrongRootAndFormat)
{
  EXPECT_THAT(loadError("<tree/>"),
              HasSubstr("tree.xml:1: the document root is <tree>; expected <root BTCPP_format=\"4\">"));
  EXPECT_THAT(loadError(R"(<root BTCPP_format="3"><BehaviorTree ID="M"><AlwaysSuccess/></BehaviorTree></root>)"),
              HasSubstr("BTCPP_format=\"3\" is not supported"));
  EXPECT_THAT(loadError(R"(<root><Foo/></root>)"), HasSubstr("unexpected element <Foo> under <root>"));
}

TEST(LoaderErrors, UnknownIdListsCloseMatches)
{
  const std::string msg = loadError(R"(<root BTCPP_format="4">
<BehaviorTree ID="Main">
  <Sequnce><AlwaysSuccess/></Sequnce>
</BehaviorTree></root>)");
  EXPECT_THAT(msg, HasSubstr("tree.xml:3: unknown node ID 'Sequnce'; did you mean: Sequence"));
}

TEST(LoaderErrors, UndeclaredPortListsTheDeclaredOnes)
{
  const std::string msg = loadError(wrapMain(R"(<Repeat num_cycle="3"><AlwaysSuccess/></Repeat>)"));
  EXPECT_THAT(msg, HasSubstr("node 'Repeat' has no port named 'num_cycle'; its ports are: num_cycles"));
  EXPECT_THAT(loadError(wrapMain(R"(<AlwaysSuccess foo="1"/>)")), HasSubstr("it declares no ports"));
}

TEST(LoaderErrors, WrongChildCounts)
{
  EXPECT_THAT(loadError(wrapMain("<Inverter><AlwaysSuccess/><AlwaysSuccess/></Inverter>")),
              HasSubstr("Decorator node 'Inverter' must have exactly 1 child, found 2"));
  EXPECT_THAT(loadError(wrapMain("<Sequence/>")),
              HasSubstr("Control node 'Sequence' must have at least 1 children, found 0"));
  EXPECT_THAT(loadError(wrapMain("<AlwaysSuccess><AlwaysSuccess/></AlwaysSuccess>")),
              HasSubstr("Action node 'AlwaysSuccess' must have exactly 0 children, found 1"));
  EXPECT_THAT(loadError(wrapMain("<IfThenElse><AlwaysSuccess/></IfThenElse>")),
              HasSubstr("'IfThenElse' must have 2 to 3 children, found 1"));
  EXPECT_THAT(loadError(wrapMain(R"(<Switch2 variable="x"><AlwaysSuccess/><AlwaysSuccess/></Switch2>)")),
              HasSubstr("'Switch2' must have exactly 3 children, found 2"));
  EXPECT_THAT(loadError(R"(<root><BehaviorTree ID="M"><AlwaysSuccess/><AlwaysSuccess/></BehaviorTree></root>)"),
              HasSubstr("<BehaviorTree ID=\"M\"> must have exactly one child node, found 2"));
}

TEST(LoaderErrors, RecursiveAndUnknownSubtrees)
{
  const std::string msg = loadError(R"(<root BTCPP_format="4" main_tree_to_execute="A">
<BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
<BehaviorTree ID="B"><Sequence><SubTree ID="A"/></Sequence></BehaviorTree>
</root>)");
  EXPECT_THAT(msg, HasSubstr("tree.xml:3: recursive SubTree: A -> B -> A"));
  EXPECT_THAT(loadError(R"(<root main_tree_to_execute="A"><BehaviorTree ID="A"><SubTree ID="Mian"/></BehaviorTree>
      <BehaviorTree ID="Main"><AlwaysSuccess/></BehaviorTree></root>)"),
              HasSubstr("<SubTree ID=\"Mian\">: no <BehaviorTree> with that ID; did you mean: Main?"));
  EXPECT_THAT(loadError(R"(<root><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree>
      <BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree></root>)"),
              HasSubstr("<BehaviorTree ID=\"A\"> is defined twice"));
}

TEST(LoaderErrors, MainTreeMustBeKnownOrUnique)
{
  EXPECT_THAT(
      loadError(R"(<root main_tree_to_execute="X"><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree></root>)"),
      HasSubstr("main_tree_to_execute=\"X\" names no <BehaviorTree>"));
  EXPECT_THAT(loadError(R"(<root><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree>
      <BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree></root>)"),
              HasSubstr("several trees (A, B) and no main_tree_to_execute"));
}

TEST(LoaderErrors, ScriptsAreCheckedAtLoad)
{
  EXPECT_THAT(loadError(wrapMain(R"(<AlwaysSuccess _skipIf="a =="/>)")),
              HasSubstr("attribute _skipIf=\"a ==\": script error"));
  EXPECT_THAT(loadError(wrapMain(R"(<Script code="x := (1 + 2"/>)")),
              HasSubstr("cannot create node 'Script' (Script)"));
  EXPECT_THAT(loadError(wrapMain(R"(<AlwaysSuccess _onsucces="x:=1"/>)")), HasSubstr("unknown attribute '_onsucces'"));
}

TEST(LoaderErrors, LiteralsMustConvertToThePortType)
{
  EXPECT_THAT(loadError(wrapMain(R"(<Repeat num_cycles="three"><AlwaysSuccess/></Repeat>)")),
              HasSubstr("port 'num_cycles' of node 'Repeat': cannot convert 'three' to int"));
  EXPECT_THAT(loadError(wrapMain(R"(<Precondition if="true" else="MAYBE"><AlwaysSuccess/></Precondition>)")),
              HasSubstr("cannot convert 'MAYBE' to NodeStatus"));
}

TEST(LoaderErrors, BlackboardEntryUsedWithTwoTypes)
{
  EXPECT_THAT(
      loadError(wrapMain(R"(<Sequence><Repeat num_cycles="{x}"><AlwaysSuccess/></Repeat>
                                   <RunOnce then_skip="{x}"><AlwaysSuccess/></RunOnce></Sequence>)")),
      HasSubstr("blackboard entry [x] was first declared with type [int] and port 'then_skip' uses it as [bool]"));
}

TEST(LoaderErrors, TestConditionScriptAllowsOnlySuccessAndFailure)
{
  EXPECT_THAT(loadError(wrapMain(R"(<TestCondition name="C" script="S,R"/>)")),
              HasSubstr("'R' is not one of S, F (a condition cannot be RUNNING)"));
}

TEST(LoaderErrors, IncludeProblems)
{
  const std::string dir = tmpDir();
  writeFile(dir + "/a.xml",
            R"(<root><include path="b.xml"/><BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree></root>)");
  writeFile(dir + "/b.xml", R"(<root><include path="a.xml"/></root>)");
  NodeFactory f;
  try
  {
    f.createTreeFromFile(dir + "/a.xml");
    FAIL();
  }
  catch (const LoadError& ex)
  {
    EXPECT_THAT(ex.what(), HasSubstr("recursive <include>"));
  }
  EXPECT_THAT(loadError(R"(<root><include path="does_not_exist.xml"/></root>)", dir + "/x.xml"),
              HasSubstr("does not exist"));
}

TEST(Loader, IncludeIsRelativeToTheIncludingFile)
{
  const std::string dir = tmpDir();
  std::filesystem::create_directories(dir + "/sub");
  writeFile(dir + "/sub/lib.xml",
            R"(<root><BehaviorTree ID="Lib"><TestAction name="L" script="S"/></BehaviorTree></root>)");
  writeFile(dir + "/main.xml", R"(<root BTCPP_format="4" main_tree_to_execute="Main"><include path="sub/lib.xml"/>
      <BehaviorTree ID="Main"><SubTree ID="Lib"/></BehaviorTree></root>)");
  TraceRunner r;
  r.tree = r.factory.createTreeFromFile(dir + "/main.xml");
  EXPECT_EQ(r.run("t"), lines({ "tick 1 -> SUCCESS | L:S" }));
}

TEST(Loader, ExplicitWrapperFormsAndSingleTreeWithoutMain)
{
  TraceRunner r;
  r.load(R"(<root BTCPP_format="4"><BehaviorTree ID="Only">
      <Control ID="Sequence"><Action ID="TestAction" name="A" script="S"/><Condition ID="TestCondition" name="C" script="S"/></Control>
    </BehaviorTree></root>)");
  EXPECT_EQ(r.run("t"), lines({ "tick 1 -> SUCCESS | A:S C:S" }));
}

TEST(Loader, RegisteredTreesAreUsableByCreateTree)
{
  NodeFactory f;
  f.registerBehaviorTreeFromText(R"(<root><BehaviorTree ID="T1"><AlwaysSuccess/></BehaviorTree>
      <BehaviorTree ID="T2"><SubTree ID="T1"/></BehaviorTree></root>)");
  EXPECT_EQ(f.registeredBehaviorTrees(), (std::vector<std::string> { "T1", "T2" }));
  Tree t = f.createTree("T2");
  EXPECT_EQ(t.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_THROW(f.createTree("T3"), LoadError);
}

TEST(Loader, SubtreeModelGivesDefaultPortValues)
{
  TraceRunner r;
  r.load(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><SubTree ID="Sub"/></BehaviorTree>
    <BehaviorTree ID="Sub"><ScriptCondition code="speed == 3"/></BehaviorTree>
    <TreeNodesModel><SubTree ID="Sub"><input_port name="speed" default="3">the speed</input_port></SubTree></TreeNodesModel>
  </root>)");
  EXPECT_EQ(r.tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST(Loader, TreeWrittenBackAsXmlLoadsAndBehavesTheSame)
{
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
    <BehaviorTree ID="Main"><ReactiveSequence><TestCondition name="C" script="S,S,F"/>
      <SubTree ID="Sub" target="{goal}" _autoremap="true"/></ReactiveSequence></BehaviorTree>
    <BehaviorTree ID="Sub"><Sequence><Script code="target := 5"/><TestAction name="A" script="R" _onHalted="h:=1"/></Sequence></BehaviorTree>
  </root>)";
  TraceRunner a, b;
  a.load(xml);
  const std::string written = a.tree.toXml();
  EXPECT_THAT(written, HasSubstr("<SubTree ID=\"Sub\" _autoremap=\"true\" target=\"{goal}\"/>"));
  b.load(written);
  EXPECT_EQ(a.run("t,t,t"), b.run("t,t,t"));
  EXPECT_EQ(b.tree.rootBlackboard()->get<int>("goal"), 5);
}

TEST(Loader, TreeNodesModelExportListsPortsAndReloads)
{
  NodeFactory f;
  registerTestLeaves(f, nullptr);
  const std::string models = f.treeNodesModelXml(true);
  EXPECT_THAT(models, HasSubstr("<Action ID=\"TestAction\">"));
  EXPECT_THAT(models, HasSubstr("<input_port name=\"script\" type=\"std::string\">"));
  EXPECT_THAT(models, HasSubstr("<Decorator ID=\"Repeat\">"));
  EXPECT_THAT(models, HasSubstr("<input_port name=\"else\" type=\"adaptive_bt::NodeStatus\" default=\"FAILURE\">"));
  const std::string without_builtin = f.treeNodesModelXml(false);
  EXPECT_THAT(without_builtin, Not(HasSubstr("ID=\"Repeat\"")));
  // The model is valid XML for a loader (a document with only a TreeNodesModel).
  NodeFactory g;
  EXPECT_NO_THROW(g.registerBehaviorTreeFromText(models));
}

TEST(Loader, ExpanderRewritesMacroElements)
{
  NodeFactory f;
  registerTestLeaves(f, nullptr);
  f.registerExpander("Twice",
                     [](const XmlElement& e, ExpansionContext&)
                     {
                       XmlElement seq;
                       seq.tag = "Sequence";
                       seq.file = e.file;
                       seq.line = e.line;
                       seq.children = { e.children.front(), e.children.front() };
                       return seq;
                     });
  const std::string xml = wrapMain(R"(<Twice><AlwaysSuccess/></Twice>)");
  EXPECT_THAT(f.expandToXml(xml),
              HasSubstr("<Sequence>\n      <AlwaysSuccess/>\n      <AlwaysSuccess/>\n    </Sequence>"));
  EXPECT_EQ(f.createTreeFromText(xml).tickOnce(), NodeStatus::SUCCESS);
}

TEST(Factory, RegistrationErrors)
{
  NodeFactory f;
  EXPECT_THROW(f.registerNodeType<AlwaysSuccessNode>("AlwaysSuccess"), LogicError);
  EXPECT_TRUE(f.isRegistered("Sequence"));
  f.registerSimpleCondition("IsTrue", [](TreeNode&) { return NodeStatus::SUCCESS; });
  EXPECT_EQ(f.manifest("IsTrue")->type, NodeType::CONDITION);
  f.unregisterBuilder("IsTrue");
  EXPECT_FALSE(f.isRegistered("IsTrue"));
}

TEST(Factory, CloseMatches)
{
  EXPECT_EQ(closeMatches("Fallbak", { "Fallback", "ReactiveFallback", "Sequence" }).front(), "Fallback");
  EXPECT_TRUE(closeMatches("Xyzzy", { "Fallback", "Sequence" }).empty());
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}
