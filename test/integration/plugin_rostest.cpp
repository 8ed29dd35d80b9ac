// Under a ROS master (rostest): a node loads a node library by name with the ROS environment
// the launch file provides, and runs a tree that uses it.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "../unit/test_plugin_env.h"
#include "adaptive_bt/plugin_loader.h"

[[maybe_unused]] static const bool kTestPluginEnv = abt_test::setUpTestPluginEnvironment();

using namespace adaptive_bt;

TEST(PluginRostest, LoadsNodeLibraryInsideARosNode)
{
  ros::NodeHandle pnh("~");
  std::string library;
  ASSERT_TRUE(pnh.getParam("library", library));
  PluginLoader loader;
  NodeFactory factory;
  loader.loadNodeLibrary(library, factory);
  Tree tree = factory.createTreeFromText(R"(<root><BehaviorTree ID="M">
      <Repeat num_cycles="2"><adaptive_bt_test_plugins.Increment key="{n}"/></Repeat></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickWhileRunning(std::chrono::milliseconds(0)), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("n"), 2);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "plugin_rostest");
  return RUN_ALL_TESTS();
}
