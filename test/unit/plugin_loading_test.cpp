// A node library from a separately built package, loaded by lookup name through pluginlib.
// ctest sets ROS_PACKAGE_PATH and CMAKE_PREFIX_PATH to the test package and its build.
#include <gtest/gtest.h>

#include "../unit/test_plugin_env.h"
#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/plugin_loader.h"

[[maybe_unused]] static const bool kTestPluginEnv = abt_test::setUpTestPluginEnvironment();

using namespace adaptive_bt;

TEST(PluginLoading, NodeLibraryFromAnotherPackage)
{
  PluginLoader loader;
  NodeFactory factory;
  const auto declared = loader.declaredNodeLibraries();
  EXPECT_NE(std::find(declared.begin(), declared.end(), "adaptive_bt_test_plugins/CounterNodes"), declared.end());
  EXPECT_NE(std::find(declared.begin(), declared.end(), "adaptive_bt/TestLeavesLibrary"), declared.end());

  loader.loadNodeLibrary("adaptive_bt_test_plugins/CounterNodes", factory);
  ASSERT_TRUE(factory.isRegistered("adaptive_bt_test_plugins.Increment"));
  Tree tree = factory.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence>
        <Repeat num_cycles="4"><adaptive_bt_test_plugins.Increment key="{n}"/></Repeat>
        <adaptive_bt_test_plugins.IsAtLeast key="{n}" value="4"/>
      </Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n"), 4);
}

TEST(PluginLoading, OwnNodeLibraryByLookupName)
{
  PluginLoader loader;
  NodeFactory factory;
  loader.loadNodeLibrary("adaptive_bt/TestLeavesLibrary", factory);
  Tree tree = factory.createTreeFromText(
      R"(<root><BehaviorTree ID="M"><TestAction name="A" script="R,S"/></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST(PluginLoading, UnknownLibraryListsTheDeclaredOnes)
{
  PluginLoader loader;
  NodeFactory factory;
  try
  {
    loader.loadNodeLibrary("adaptive_bt_test_plugins/Nope", factory);
    FAIL();
  }
  catch (const RuntimeError& ex)
  {
    const std::string msg = ex.what();
    EXPECT_NE(msg.find("cannot load node library 'adaptive_bt_test_plugins/Nope'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("adaptive_bt_test_plugins/CounterNodes"), std::string::npos) << msg;
  }
}

TEST(PluginLoading, TreesKeepTheLibraryAliveAfterTheLoaderIsGone)
{
  Tree tree;
  {
    NodeFactory factory;
    {
      PluginLoader loader;
      loader.loadNodeLibrary("adaptive_bt_test_plugins/CounterNodes", factory);
    }
    tree = factory.createTreeFromText(R"(<root><BehaviorTree ID="M">
        <adaptive_bt_test_plugins.Increment key="{n}"/></BehaviorTree></root>)");
  }
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n"), 1);
}

// Adaptive-BT plugins by lookup name: ours and an integrator's, through pluginlib only (the
// catalog has no in-process classes here).
TEST(PluginLoading, AdaptiveTaskFromPluginlibPlugins)
{
  PluginLoader loader;
  auto catalog = std::make_shared<PluginCatalog>();
  loader.installInto(*catalog);
  EXPECT_NE(catalog->create<StrategySelector>("adaptive_bt/CostMinimizingSelector", "adaptive_bt::StrategySelector"),
            nullptr);
  const auto strategies = catalog->names<Strategy>("adaptive_bt::Strategy");
  EXPECT_NE(std::find(strategies.begin(), strategies.end(), "adaptive_bt_test_plugins/CountingStrategy"),
            strategies.end());

  AdaptiveRuntime runtime(nullptr, catalog, nullptr);
  NodeFactory factory;
  runtime.install(factory);
  Tree tree = factory.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <AdaptiveTask name="count" max_attempts="2">
        <Selector name="sel" type="adaptive_bt/FixedOrderSelector"/>
        <Strategy name="counter" type="adaptive_bt_test_plugins/CountingStrategy" ticks="3"/>
        <TaskCondition name="enough" type="adaptive_bt_test_plugins/AfterNChecksCondition" after="2"/>
      </AdaptiveTask></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  ASSERT_NE(runtime.report("count"), nullptr);
  EXPECT_TRUE(runtime.report("count")->success);
  EXPECT_EQ(runtime.report("count")->attempts.front().record.reason, "checked 2 times");

  try
  {
    catalog->create<Strategy>("adaptive_bt_test_plugins/Nope", "adaptive_bt::Strategy");
    FAIL();
  }
  catch (const RuntimeError& e)
  {
    EXPECT_NE(std::string(e.what()).find("known: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("adaptive_bt_test_plugins/CountingStrategy"), std::string::npos) << e.what();
  }
}
