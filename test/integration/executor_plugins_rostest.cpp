// The executor with an integrator's plugins (test/test_plugins) loaded by lookup name, and
// executors with bad input loaded into the same manager: each fails at start with one message
// naming what is wrong and where, and the manager and the other nodelets keep running.
#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <future>
#include <optional>
#include <thread>

#include "executor_test_helpers.h"

namespace
{
using abt_test::waitFor;

using abt_test::privateParam;

/// Loads adaptive_bt/ExecutorNodelet as `name` into the test's manager, with the private
/// parameters `set` writes.
bool loadExecutor(const std::string& name, const std::function<void(ros::NodeHandle&)>& set)
{
  ros::NodeHandle private_ns(name);
  set(private_ns);
  nodelet::NodeletLoad load;
  load.request.name = name;
  load.request.type = "adaptive_bt/ExecutorNodelet";
  return ros::service::call("/manager/load_nodelet", load) && load.response.success;
}

/// The fatal messages on /rosout.
class FatalMessages
{
public:
  explicit FatalMessages(ros::NodeHandle& nh) : log_(nh, "/rosout") {}
  /// The first fatal message containing `text`, or "" when none came within `wall_s`.
  std::string find(const std::string& text, double wall_s) const
  {
    std::string found;
    waitFor(
        [&]
        {
          for (const auto& m : log_.history())
            if (m.level == rosgraph_msgs::Log::FATAL && m.msg.find(text) != std::string::npos)
            {
              found = m.msg;
              return true;
            }
          return false;
        },
        wall_s);
    return found;
  }
  std::vector<std::string> allFatal() const
  {
    std::vector<std::string> out;
    for (const auto& m : log_.history())
      if (m.level == rosgraph_msgs::Log::FATAL)
        out.push_back(m.msg);
    return out;
  }

private:
  abt_test::LatestMessage<rosgraph_msgs::Log> log_;
};

std::unique_ptr<FatalMessages> g_fatal;

struct BadCase
{
  std::string name;
  std::function<void(ros::NodeHandle&)> set;
  std::string expected;  ///< after "executor 'NAME': cannot start: "
};

}  // namespace

/// The manager's loaded nodelets, or nullopt when it does not answer within `wall_s`.
std::optional<std::vector<std::string>> listNodelets(double wall_s)
{
  // A detached thread: when the manager's service thread is blocked the call never returns, and
  // a std::async future would wait for it in its destructor.
  auto answer = std::make_shared<std::promise<std::vector<std::string>>>();
  std::future<std::vector<std::string>> future = answer->get_future();
  std::thread(
      [answer]
      {
        nodelet::NodeletList list;
        if (ros::service::call("/manager/list", list))
          answer->set_value(list.response.nodelets);
      })
      .detach();
  if (future.wait_for(std::chrono::duration<double>(wall_s)) != std::future_status::ready)
    return std::nullopt;
  return future.get();
}

TEST(ExecutorPlugins, TheExecutorLoadsBeforeTheHardwareStartsTheClock)
{
  // Under /use_sim_time nothing publishes /clock yet. The executor's start must not wait for
  // it: the manager loads nodelets one at a time, so a wait would keep the hardware out.
  ASSERT_TRUE(waitFor([] { return ros::service::exists("/manager/list", false); }, 30.0));
  std::optional<std::vector<std::string>> loaded;
  ASSERT_TRUE(waitFor(
      [&]
      {
        loaded = listNodelets(5.0);
        return !loaded || std::find(loaded->begin(), loaded->end(), "/executor") != loaded->end();
      },
      30.0));
  ASSERT_TRUE(loaded) << "the manager does not answer: its loading thread is blocked by the executor";
  nodelet::NodeletLoad load;
  load.request.name = "/hardware";
  load.request.type = "adaptive_bt/HardwareNodelet";
  ASSERT_TRUE(ros::service::call("/manager/load_nodelet", load) && load.response.success);
  abt_test::RunTaskClient client("/executor/run_task", true);
  EXPECT_TRUE(waitFor([&] { return client.isServerConnected(); }, 60.0))
      << "the executor did not become ready once the hardware ran";
}

TEST(ExecutorPlugins, AnIntegratorsStrategyRunsUnderTheExecutorByLookupName)
{
  // (An action client waits for /clock in its constructor.)
  ASSERT_TRUE(waitFor([] { return ros::Time::isValid(); }, 30.0)) << "no /clock: the hardware is not running";
  abt_test::RunTaskClient client("/executor/run_task", true);
  ASSERT_TRUE(waitFor([&] { return client.isServerConnected(); }, 60.0)) << "no RunTask server";
  abt_test::RunTaskGoal goal(client);
  goal.send("", { "count=0", "expected=1" });
  ASSERT_TRUE(goal.waitDone(60.0));
  ASSERT_EQ(goal.state(), actionlib::SimpleClientGoalState::SUCCEEDED) << goal.state().getText();
  const auto result = goal.result();
  ASSERT_EQ(result->tasks.size(), 1u);
  EXPECT_EQ(result->tasks[0].task, "count_task");
  EXPECT_TRUE(result->tasks[0].success);
  EXPECT_EQ(result->tasks[0].counted_attempts, 1);
  EXPECT_TRUE(goal.sawStrategy("counting"));
}

TEST(ExecutorPlugins, BadInputFailsAtStartWithItsMessage)
{
  ASSERT_TRUE(waitFor([] { return ros::Time::isValid(); }, 30.0)) << "no /clock: the hardware is not running";
  const std::string good_tree = privateParam("good_tree");
  const std::vector<std::string> good_plugins = { "adaptive_bt_test_plugins/CounterNodes" };
  const std::vector<BadCase> cases = {
    { "/no_tree_executor", [](ros::NodeHandle&) {}, "parameter ~tree: not set; expected a string" },
    { "/missing_file_executor", [](ros::NodeHandle& p) { p.setParam("tree", "/nonexistent/tree.xml"); },
      "parameter ~tree: the tree does not load: /nonexistent/tree.xml: cannot read the tree file" },
    { "/bad_tree_executor", [](ros::NodeHandle& p) { p.setParam("tree", privateParam("bad_tree")); },
      "parameter ~tree: the tree does not load: " + privateParam("bad_tree") + ":3: unknown node ID 'Sequnce'" },
    { "/unlisted_library_executor", [&](ros::NodeHandle& p) { p.setParam("tree", good_tree); },
      "unknown node ID 'adaptive_bt_test_plugins.Increment'" },
    { "/unknown_plugin_executor",
      [&](ros::NodeHandle& p)
      {
        p.setParam("tree", good_tree);
        p.setParam("plugins", std::vector<std::string> { "adaptive_bt_test_plugins/CounterNodes", "no_pkg/NoNodes" });
      },
      "parameter ~plugins[1]: unknown plugin 'no_pkg/NoNodes'; declared node libraries: " },
    { "/plugins_as_number_executor",
      [&](ros::NodeHandle& p)
      {
        p.setParam("tree", good_tree);
        p.setParam("plugins", 5);
      },
      "parameter ~plugins: is an integer; expected a list of lookup names" },
    { "/unknown_plugin_in_text_executor",
      [&](ros::NodeHandle& p)
      {
        p.setParam("tree", good_tree);
        p.setParam("plugins", "[adaptive_bt_test_plugins/CounterNodes, no_pkg/Other]");
      },
      "parameter ~plugins[1]: unknown plugin 'no_pkg/Other'" },
    { "/bad_rate_executor",
      [&](ros::NodeHandle& p)
      {
        p.setParam("tree", good_tree);
        p.setParam("plugins", good_plugins);
        p.setParam("min_tick_rate_hz", -5.0);
      },
      "parameter ~min_tick_rate_hz: is -5.000000; expected a rate above 0 Hz" },
    { "/misspelt_rate_executor",
      [&](ros::NodeHandle& p)
      {
        p.setParam("tree", good_tree);
        p.setParam("plugins", good_plugins);
        p.setParam("min_tick_rate", 100.0);
      },
      "parameter ~min_tick_rate: not a parameter of the executor (did you mean ~min_tick_rate_hz?); its parameters "
      "are listed in docs/executor.md" },
    { "/misspelt_experience_executor",
      [&](ros::NodeHandle& p)
      {
        p.setParam("tree", good_tree);
        p.setParam("plugins", good_plugins);
        p.setParam("experiance", "/tmp/executor_plugins_rostest.db");
      },
      "parameter ~experiance: not a parameter of the executor (did you mean ~experience?)" },
    { "/unknown_provider_executor",
      [&](ros::NodeHandle& p)
      {
        p.setParam("tree", good_tree);
        p.setParam("plugins", good_plugins);
        p.setParam("resource_providers", std::vector<std::string> { "no_pkg/NoProvider" });
      },
      "parameter ~resource_providers[0]: unknown resource provider 'no_pkg/NoProvider'" },
  };
  for (const BadCase& c : cases)
  {
    ASSERT_TRUE(loadExecutor(c.name, c.set)) << c.name << ": the manager did not load the nodelet";
    const std::string prefix = "executor '" + c.name + "': cannot start: ";
    const std::string message = g_fatal->find(prefix, 20.0);
    ASSERT_FALSE(message.empty()) << c.name << ": no fatal message";
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << " said: " << message;
    // One message per start.
    int count = 0;
    for (const auto& m : g_fatal->allFatal())
      count += m.find(prefix) != std::string::npos;
    EXPECT_EQ(count, 1) << c.name;
  }
  // The unknown plugin's message lists what is declared, the integrator's among them.
  const std::string unknown = g_fatal->find("no_pkg/NoNodes", 1.0);
  EXPECT_NE(unknown.find("adaptive_bt_test_plugins/CounterNodes"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("strategies: "), std::string::npos) << unknown;
}

TEST(ExecutorPlugins, TheManagerAndTheOtherNodeletsStayUp)
{
  ASSERT_TRUE(waitFor([] { return ros::Time::isValid(); }, 30.0)) << "no /clock: the hardware is not running";
  ros::NodeHandle nh;
  abt_test::LatestMessage<sensor_msgs::JointState> joints(nh, "/joint_states");
  ASSERT_TRUE(waitFor([&] { return joints.count() > 10; }, 10.0)) << "the hardware nodelet stopped publishing";
  nodelet::NodeletList list;
  ASSERT_TRUE(ros::service::call("/manager/list", list));
  const auto& names = list.response.nodelets;
  EXPECT_NE(std::find(names.begin(), names.end(), "/hardware"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "/executor"), names.end());
  // A good executor still loads into the manager and serves goals; the first one still runs them.
  ASSERT_TRUE(loadExecutor("/second_executor",
                           [](ros::NodeHandle& p)
                           {
                             p.setParam("tree", privateParam("good_tree"));
                             // As text, the way _plugins:=... arrives from a command line.
                             p.setParam("plugins", "adaptive_bt_test_plugins/CounterNodes");
                           }));
  abt_test::RunTaskClient second("/second_executor/run_task", true);
  EXPECT_TRUE(waitFor([&] { return second.isServerConnected(); }, 30.0));
  abt_test::RunTaskClient first("/executor/run_task", true);
  ASSERT_TRUE(waitFor([&] { return first.isServerConnected(); }, 10.0));
  abt_test::RunTaskGoal goal(first);
  goal.send("", { "count=0", "expected=1" });
  ASSERT_TRUE(goal.waitDone(60.0));
  EXPECT_EQ(goal.state(), actionlib::SimpleClientGoalState::SUCCEEDED) << goal.state().getText();
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "executor_plugins_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::NodeHandle nh;
  g_fatal = std::make_unique<FatalMessages>(nh);
  // The manager's log publisher must be connected before the first bad start logs.
  waitFor([] { return ros::service::exists("/manager/load_nodelet", false); }, 30.0);
  ros::WallDuration(1.0).sleep();
  const int status = RUN_ALL_TESTS();
  g_fatal.reset();
  return status;
}
