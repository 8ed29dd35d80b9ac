// Blackboard scoping: SubTree remapping, _autoremap, '@' root keys, literal remaps, types.
#include <gtest/gtest.h>

#include "trace_helpers.h"

using namespace abt_test;

namespace
{
const char* kScopes = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="outer := 1; @global := 2; mapped := 3"/>
      <SubTree ID="Plain" inner="{mapped}" literal="hello" same="{=}"/>
      <SubTree ID="Auto" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Plain">
    <Sequence>
      <ForceSuccess><TestHasKey name="outer_hidden" key="outer"/></ForceSuccess>
      <TestHasKey name="global_via_at" key="@global"/>
      <TestHasKey name="inner_remapped" key="inner"/>
      <TestHasKey name="literal_set" key="literal"/>
      <ScriptCondition code="inner == 3 &amp;&amp; literal == 'hello' &amp;&amp; @global == 2"/>
      <Script code="inner := 30; local := 1"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Auto">
    <Sequence>
      <TestHasKey name="outer_auto" key="outer"/>
      <ForceSuccess><TestHasKey name="private_not_auto" key="_private"/></ForceSuccess>
      <Script code="fresh := 7"/>
    </Sequence>
  </BehaviorTree>
</root>)";
}  // namespace

TEST(BlackboardScopes, RemapAutoremapRootKeysAndLiterals)
{
  TraceRunner r;
  r.tree = r.factory.createTreeFromText(kScopes);
  r.tree.rootBlackboard()->set("_private", 1);
  EXPECT_EQ(r.run("t"), lines({ "tick 1 -> SUCCESS | outer_hidden:F global_via_at:S inner_remapped:S literal_set:S "
                                "outer_auto:S private_not_auto:F" }));
  const auto& root = *r.tree.rootBlackboard();
  EXPECT_EQ(root.get<int>("mapped"), 30);      // written through the remapping
  EXPECT_EQ(root.getEntry("local"), nullptr);  // a subtree's own key stays in its scope
  EXPECT_EQ(root.get<int>("fresh"), 7);        // autoremap creates in the parent
}

TEST(Blackboard, TypedEntriesConvertTextAndRejectOtherTypes)
{
  auto bb = Blackboard::create();
  bb->createEntry("n", TypeInfo::create<int>());
  bb->set("n", std::string("42"));
  EXPECT_EQ(bb->get<int>("n"), 42);
  bb->set("n", 7.0);
  EXPECT_EQ(bb->get<int>("n"), 7);
  EXPECT_THROW(bb->set("n", std::string("abc")), RuntimeError);
  struct Pose
  {
    double x;
  };
  EXPECT_THROW(bb->set("n", Pose { 1.0 }), LogicError);
  EXPECT_THROW(bb->createEntry("n", TypeInfo::create<double>()), LogicError);
}

TEST(Blackboard, CustomTypesAreStoredByValue)
{
  struct Pose
  {
    double x, y;
  };
  auto bb = Blackboard::create();
  bb->set("p", Pose { 1.5, 2.5 });
  const Pose p = bb->get<Pose>("p");
  EXPECT_DOUBLE_EQ(p.y, 2.5);
  EXPECT_THROW(bb->get<int>("p"), RuntimeError);
  EXPECT_THROW(bb->get<int>("missing"), RuntimeError);
}

TEST(Blackboard, SequenceIdCountsWrites)
{
  auto bb = Blackboard::create();
  bb->set("a", 1);
  bb->set("a", 2);
  EXPECT_EQ(bb->getEntry("a")->sequence_id, 2u);
}
