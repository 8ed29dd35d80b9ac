// The executor with an integrator's plugins (test/test_plugins) loaded by lookup name, and
// executors with bad input loaded into the same manager: each fails at start with one message
// naming what is wrong and where, and the manager and the other nodelets keep running.
#include <gtest/gtest.h>
#include <nodelet/NodeletList.h>
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <future>
#include <optional>
#include <thread>

#include "executor_test_helpers.h"
#include "nodelet_start_checks.h"

namespace
{
using abt_test::waitFor;

using abt_test::privateParam;

/// Loads adaptive_bt/ExecutorNodelet as `name` into the test's manager, with the private
/// parameters `set` writes.
bool loadExecutor(const std::string& name, const std::function<void(ros::NodeHandle&)>& set)
{
  return abt_test::loadNodelet(name, "adaptive_bt/ExecutorNodelet", set);
}

std::unique_ptr<abt_test::FatalMessages> g_fatal;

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

TEST(ExecutorPlugins, AnIntegratorsResourceProviderGivesItsStrategyANewKindOfResource)
{
  // /press_executor loads adaptive_bt_test_plugins/SimulatedForceSensorProvider from its
  // ~resource_providers, which reads ~force_sensor/stiffness_n_per_mm (3 N/mm); the integrator's
  // strategy presses 0.5 mm per tick with the sensor it added and the condition wants 10 N.
  ASSERT_TRUE(waitFor([] { return ros::Time::isValid(); }, 30.0)) << "no /clock: the hardware is not running";
  abt_test::RunTaskClient client("/press_executor/run_task", true);
  ASSERT_TRUE(waitFor([&] { return client.isServerConnected(); }, 60.0))
      << "no RunTask server on /press_executor/run_task; its start said: "
      << g_fatal->find("executor '/press_executor'", 0.1);
  abt_test::RunTaskGoal goal(client);
  goal.send("", {});
  ASSERT_TRUE(goal.waitDone(60.0));
  ASSERT_EQ(goal.state(), actionlib::SimpleClientGoalState::SUCCEEDED) << goal.state().getText();
  const auto result = goal.result();
  ASSERT_EQ(result->tasks.size(), 1u);
  EXPECT_EQ(result->tasks[0].task, "press_task");
  EXPECT_TRUE(result->tasks[0].success) << result->tasks[0].exit_reason;
  EXPECT_EQ(result->tasks[0].counted_attempts, 1);
  // The force came at the depth the configured stiffness gives: 3 N/mm x 3.5 mm = 10.5 N, the
  // first step at or over 10 N. At another stiffness it would come at another depth (3.0 mm at
  // 4 N/mm), or not at all before the strategy gives up at 6 mm (below 1.67 N/mm).
  const auto feedback = goal.feedback();
  ASSERT_FALSE(feedback.empty());
  ASSERT_EQ(feedback.back().tasks.size(), 1u);
  const adaptive_bt::TaskProgress& ended = feedback.back().tasks[0];
  EXPECT_EQ(ended.strategy, "press");
  EXPECT_EQ(ended.ended_outcome, "task_complete");  // the task condition's reason is the end's
  EXPECT_NE(ended.end_reason.find("contact force 10.5 N >= 10.0 N at 3.5 mm"), std::string::npos) << ended.end_reason;
}

TEST(ExecutorPlugins, BadInputFailsAtStartWithItsMessage)
{
  ASSERT_TRUE(waitFor([] { return ros::Time::isValid(); }, 30.0)) << "no /clock: the hardware is not running";
  const std::string good_tree = privateParam("good_tree");
  const std::vector<std::string> good_plugins = { "adaptive_bt_test_plugins/CounterNodes" };
  const std::string press_tree = privateParam("press_tree");
  const std::vector<abt_test::BadStart> cases = {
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
    { "/bad_action_name_executor",
      [&](ros::NodeHandle& p)
      {
        p.setParam("tree", good_tree);
        p.setParam("plugins", good_plugins);
        p.setParam("arm_action", std::string("arm x"));
      },
      "parameter ~arm_action: is 'arm x', not a valid ROS name" },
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
    // An integrator's provider whose parameter is missing, and its strategy without it.
    { "/no_stiffness_executor",
      [&](ros::NodeHandle& p)
      {
        p.setParam("tree", press_tree);
        p.setParam("resource_providers",
                   std::vector<std::string> { "adaptive_bt_test_plugins/SimulatedForceSensorProvider" });
      },
      "parameter ~resource_providers[0]: resource provider 'simulated_force_sensor_provider' "
      "(adaptive_bt_test_plugins/SimulatedForceSensorProvider) failed: parameter "
      "/no_stiffness_executor/simulated_force_sensor_provider/stiffness_n_per_mm is not set; expected the "
      "contact's stiffness in N/mm, a number above 0" },
    { "/no_provider_executor", [&](ros::NodeHandle& p) { p.setParam("tree", press_tree); },
      "needs a resource of type adaptive_bt_test_plugins::SimulatedForceSensor, which this host does not provide" },
  };
  abt_test::expectStartsFail(*g_fatal, "adaptive_bt/ExecutorNodelet", "executor", cases, false);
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
  return abt_test::runStartTests(argc, argv, "executor_plugins_rostest", g_fatal);
}
