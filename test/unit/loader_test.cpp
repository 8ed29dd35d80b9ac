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

// Malformed XML is explained in plain words (which element, which line), never as a parser's
// internal error code. Each message is stated whole.
TEST(MalformedXml, UnclosedElementIsNamedWithTheLineItOpensOn)
{
  EXPECT_EQ(loadError("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Sequence>\n</BehaviorTree></root>"),
            "tree.xml:3: malformed XML: element <Sequence> opened at line 3 is never closed: </BehaviorTree> at "
            "line 4 closes <BehaviorTree> (opened at line 2) first");
  EXPECT_EQ(loadError("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n  <AlwaysSuccess/>\n</BehaviorTree>\n"),
            "tree.xml:1: malformed XML: element <root> opened at line 1 is never closed; the document ends before "
            "its </root>");
}

TEST(MalformedXml, MismatchedClosingTag)
{
  EXPECT_EQ(loadError("<root>\n<BehaviorTree ID=\"Main\">\n<Sequence>\n  <AlwaysSuccess/>\n</Fallback>\n"
                      "</BehaviorTree></root>"),
            "tree.xml:5: malformed XML: the closing tag </Fallback> at line 5 does not match the open element "
            "<Sequence> (opened at line 3)");
  EXPECT_EQ(loadError("<root>\n<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n</root>\n</extra>"),
            "tree.xml:4: malformed XML: the closing tag </extra> at line 4 has no matching opening tag");
}

TEST(MalformedXml, BadAttributeSyntax)
{
  EXPECT_EQ(loadError("<root>\n<BehaviorTree ID=\"Main\" name>\n<AlwaysSuccess/></BehaviorTree></root>"),
            "tree.xml:2: malformed XML: attribute 'name' of <BehaviorTree> at line 2 has no value; expected "
            "name=\"...\"");
  EXPECT_EQ(
      loadError("<root>\n<BehaviorTree ID=\"Main\">\n<AlwaysSuccess name=\"a\" name=\"b\"/></BehaviorTree></root>"),
      "tree.xml:3: malformed XML: attribute 'name' of <AlwaysSuccess> at line 3 is given twice");
  EXPECT_EQ(loadError("<root>\n<BehaviorTree ID=\"Main\">\n<AlwaysSuccess =\"b\"/></BehaviorTree></root>"),
            "tree.xml:3: malformed XML: unexpected '=' in the start tag <AlwaysSuccess> at line 3; expected an "
            "attribute (name=\"value\"), '>' or '/>'");
  EXPECT_EQ(loadError("<root>\n<BehaviorTree ID=\"Main\">\n<AlwaysSuccess\n</BehaviorTree></root>"),
            "tree.xml:3: malformed XML: the start tag <AlwaysSuccess> at line 3 is never closed: '<' at line 4 comes "
            "before its '>' or '/>'");
  EXPECT_EQ(loadError("<root>\n<BehaviorTree ID=\"Main\">\n< AlwaysSuccess/></BehaviorTree></root>"),
            "tree.xml:3: malformed XML: '<' at line 3 is followed by a space; an element name must follow '<' "
            "directly (write &lt; for a literal '<' in text)");
}

TEST(MalformedXml, MissingQuotes)
{
  EXPECT_EQ(loadError("<root>\n<BehaviorTree ID=Main>\n<AlwaysSuccess/></BehaviorTree></root>"),
            "tree.xml:2: malformed XML: the value of attribute 'ID' of <BehaviorTree> at line 2 is not in quotes; "
            "expected ID=\"Main\"");
  EXPECT_EQ(loadError("<root>\n<BehaviorTree ID=\"Main>\n<AlwaysSuccess/></BehaviorTree></root>"),
            "tree.xml:2: malformed XML: the value of attribute 'ID' of <BehaviorTree> at line 2 has no closing \" "
            "(the document ends first)");
  // The missing quote takes markup into the value, and the error shows further on.
  EXPECT_EQ(loadError("<root>\n<BehaviorTree ID=\"Main>\n<AlwaysSuccess name=\"a\"/></BehaviorTree></root>"),
            "tree.xml:3: malformed XML: attribute 'a' of <BehaviorTree> at line 3 has no value; expected a=\"...\"; "
            "the value of attribute 'ID' opened at line 2 runs across lines and contains '<': is its closing quote "
            "missing?");
}

TEST(MalformedXml, AnythingButCommentsAfterTheRoot)
{
  const std::string tree =
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n</root>\n";
  EXPECT_EQ(loadError(tree + "<!-- a comment may follow -->\ntrailing text"),
            "tree.xml:5: malformed XML: text 'trailing text' at line 5 comes after the root element (opened at line "
            "1, closed at line 3); a document has exactly one root element and only comments may follow it");
  EXPECT_EQ(loadError(tree + "<BehaviorTree ID=\"Lost\"><AlwaysSuccess/></BehaviorTree>"),
            "tree.xml:4: malformed XML: element <BehaviorTree> at line 4 comes after the root element (opened at "
            "line 1, closed at line 3); a document has exactly one root element and only comments may follow it");
  EXPECT_EQ(loadError("stray <root/>"),
            "tree.xml:1: malformed XML: text 'stray <root/>' at line 1 comes before the root element; a document "
            "starts with its root element, e.g. <root BTCPP_format=\"4\">");
  EXPECT_EQ(loadError(tree + "<!-- fine -->\n"), "NO ERROR");
}

TEST(MalformedXml, EmptyDocument)
{
  const std::string expected =
      "tree.xml:1: malformed XML: the document is empty (no element); expected <root BTCPP_format=\"4\">";
  EXPECT_EQ(loadError(""), expected);
  EXPECT_EQ(loadError("  \n\t\n"), expected);
  EXPECT_EQ(loadError("<?xml version=\"1.0\"?>\n<!-- only a comment -->\n"), expected);
}

TEST(MalformedXml, BadCharacterReferences)
{
  const std::string advice = "; write &#DDDD; or &#xHHHH; (or &amp; for a literal '&')";
  const std::pair<const char*, std::string> cases[] = {
    { "\n<Script code=\"x := &#xZZ;\"/>",
      "tree.xml:2: malformed XML: bad character reference '&#xZZ;' at line 2: expected hexadecimal digits and then "
      "';'" },
    { "<Script code=\"x := &#65\"/>",
      "tree.xml:1: malformed XML: bad character reference '&#65' at line 1: expected decimal digits and then ';'" },
    { "<Script code=\"x := &#0;\"/>",
      "tree.xml:1: malformed XML: bad character reference '&#0;' at line 1: it names no character allowed in XML" },
    { "<Script code=\"x := &#99999999999;\"/>",
      "tree.xml:1: malformed XML: bad character reference '&#99999999999;' at line 1: it names no character allowed "
      "in XML" },
  };
  for (const auto& [body, expected] : cases)
    EXPECT_EQ(loadError(wrapMain(body)), expected + advice);
}

TEST(MalformedXml, UnclosedCommentAndCData)
{
  EXPECT_EQ(loadError("<root>\n<!-- never closed\n<BehaviorTree ID=\"Main\"/></root>"),
            "tree.xml:2: malformed XML: the comment opened at line 2 is never closed; expected '-->'");
  EXPECT_EQ(loadError("<root>\n<BehaviorTree ID=\"Main\"><![CDATA[ x < y </BehaviorTree></root>"),
            "tree.xml:2: malformed XML: the CDATA section opened at line 2 is never closed; expected ']]>'");
}

TEST(MalformedXml, TooDeep)
{
  std::string body;
  for (int i = 0; i < 120; ++i)
    body += "<Inverter>\n";
  EXPECT_EQ(loadError(wrapMain(body)),
            "tree.xml:99: malformed XML: elements are nested more than 100 deep at line 99; no behavior tree is "
            "that deep");
}

// What BehaviorTree.CPP (through tinyxml2) reads in attribute values, read the same here, so a
// tree written for it loads unchanged: raw '<', '>' and '&' in scripts, entities, references.
TEST(XmlValues, ScriptsWithRawOperatorsReadAsInBtCpp)
{
  TraceRunner r;
  r.load(wrapMain(R"(<Sequence>
    <Script code="a := 1; b := 2"/>
    <Script code="c := (a < b && b > a) ? 'yes' : 'no'; d := (a &lt; b &amp;&amp; true) ? 'yes' : 'no'"/>
    <Script code="f := a
      + b"/>
  </Sequence>)"));
  r.run("t");
  const auto& bb = *r.tree.rootBlackboard();
  EXPECT_EQ(bb.get<std::string>("c"), "yes");
  EXPECT_EQ(bb.get<std::string>("d"), "yes");
  EXPECT_EQ(bb.get<double>("f"), 3.0);
}

TEST(XmlValues, EntitiesAndCharacterReferences)
{
  const XmlElement e =
      parseXml(R"(<a v="&lt;&gt;&amp;&quot;&apos; &#65;&#x42;&#xe9;&#x1F600; &unknown; & &amp" w='"'/>)", "f.xml");
  EXPECT_EQ(*e.attribute("v"), "<>&\"' AB\xC3\xA9\xF0\x9F\x98\x80 &unknown; & &amp");
  EXPECT_EQ(*e.attribute("w"), "\"");
}

TEST(XmlValues, ByteOrderMarkDeclarationCommentsAndCrLf)
{
  NodeFactory f;
  const Tree tree = f.createTreeFromText(
      "\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n<!-- c -->\r\n<!DOCTYPE root>\r\n"
      "<root BTCPP_format=\"4\">\r\n<BehaviorTree ID=\"Main\">\r\n<Script name=\"s\" code=\"x := 1\r\n\"/>\r\n"
      "</BehaviorTree>\r\n</root>\r\n");
  ASSERT_EQ(tree.nodes().size(), 1u);
  EXPECT_EQ(tree.nodes()[0]->config().line, 6);
  EXPECT_EQ(*findRemap(tree.nodes()[0]->config().input_ports, "code"), "x := 1\n");
}

TEST(XmlValues, TextIsCollapsedAndKeptOnlyWithoutChildElements)
{
  const XmlElement e = parseXml(
      "<a>\n  <b>  two \n\t words  </b><c><!-- first -->text</c><d>x<e/></d><f><![CDATA[ keep  <this> ]]></f></a>",
      "f.xml");
  ASSERT_EQ(e.children.size(), 4u);
  EXPECT_EQ(e.text, "");
  EXPECT_EQ(e.children[0].text, "two words");
  EXPECT_EQ(e.children[1].text, "text");  // comments are skipped, as tinyxml2's GetText() does
  EXPECT_EQ(e.children[2].text, "");      // has a child element
  EXPECT_EQ(e.children[3].text, " keep  <this> ");
  EXPECT_EQ(e.children[0].line, 2);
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
