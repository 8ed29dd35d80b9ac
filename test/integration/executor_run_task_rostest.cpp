// The real run through the launch files (launch/needle_valve_tighten.launch): the simulated
// hardware, perception, planning and the executor in one manager. The wrist strategies find
// the valve with perception, plan the approach and the grasp, twist and regrasp, through
// RunTask; the test checks the feedback, the result, perception's and the planner's answers,
// the regrasps, the status topics, the attempts in the experience store, no damage event in
// the simulator, bt_monitor attached to the running executor, and the goal's report
// (attempts.md, timeline.png) in the folder the result names.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/UInt32.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "adaptive_bt/GripperCommandActionResult.h"
#include "adaptive_bt/PerceiveDeviceActionResult.h"
#include "adaptive_bt/PlanMotionActionResult.h"
#include "adaptive_bt/RuntimeEvent.h"
#include "adaptive_bt/TaskStatus.h"
#include "adaptive_bt/TreeState.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "executor_test_helpers.h"

namespace
{
using abt_test::privateParam;
using abt_test::waitFor;
using GoalStatus = actionlib_msgs::GoalStatus;
/// What `command` printed (stdout and stderr) and its exit status.
std::pair<std::string, int> runCommand(const std::string& command)
{
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe)
    return { "cannot run " + command, -1 };
  char buffer[4096];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0)
    output.append(buffer, n);
  const int status = pclose(pipe);
  return { output, WIFEXITED(status) ? WEXITSTATUS(status) : -1 };
}

std::string readFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(ExecutorRunTask, TightensTheValveWithAttemptsRecordedAndNoDamage)
{
  ros::NodeHandle nh;
  abt_test::LatestMessage<std_msgs::UInt32> damage(nh, "/hardware/damage_events");
  abt_test::LatestMessage<adaptive_bt::RuntimeEvent> events(nh, "/executor/events");
  abt_test::LatestMessage<adaptive_bt::TaskStatus> status(nh, "/executor/status");
  abt_test::LatestMessage<adaptive_bt::TreeState> tree_state(nh, "/executor/tree_state");
  // Subscribed before the executor is ready (it waits for perception and planning), so the
  // first answers, which come right after the goal, are not missed.
  abt_test::LatestMessage<adaptive_bt::PerceiveDeviceActionResult> perceived(nh, "/perceive_device/result");
  abt_test::LatestMessage<adaptive_bt::PlanMotionActionResult> plans(nh, "/plan_motion/result");
  abt_test::LatestMessage<adaptive_bt::GripperCommandActionResult> grips(nh, "/gripper/command/result");
  abt_test::RunTaskClient client("/executor/run_task", true);
  ASSERT_TRUE(waitFor([&] { return client.isServerConnected(); }, 60.0)) << "no RunTask server";
  // This node shares one connection per topic among its subscribers: once this one has its
  // publisher, so has `perceived`.
  const boost::function<void(const adaptive_bt::PerceiveDeviceActionResult::ConstPtr&)> ignore =
      [](const adaptive_bt::PerceiveDeviceActionResult::ConstPtr&) {};
  ros::Subscriber probe = nh.subscribe<adaptive_bt::PerceiveDeviceActionResult>("/perceive_device/result", 1, ignore);
  ASSERT_TRUE(waitFor([&] { return probe.getNumPublishers() > 0; }, 10.0)) << "no /perceive_device/result publisher";

  abt_test::RunTaskGoal goal(client);
  goal.send("", {});

  // bt_monitor attached to the running executor shows the tree and the attempt under way.
  ASSERT_TRUE(waitFor([&] { return status.count() > 0; }, 60.0)) << "no /executor/status while the goal runs";
  const auto [view, monitor_status] = runCommand(std::string(ABT_BT_MONITOR) + " /executor --once --timeout 30");
  std::cout << "bt_monitor --once:\n" << view;  // what an operator sees, for the test's log
  EXPECT_EQ(monitor_status, 0) << view;
  EXPECT_NE(view.find("bt_monitor /executor  tree Main"), std::string::npos) << view;
  EXPECT_NE(view.find("\ntree:\n  tighten  RUNNING\n"), std::string::npos) << view;  // the task, the root
  EXPECT_NE(view.find("task tighten  attempt "), std::string::npos) << view;
  EXPECT_NE(view.find("\nattempts:\n"), std::string::npos) << view;

  ASSERT_TRUE(goal.waitDone(240.0)) << "no result within 240 s";
  if (goal.state() != actionlib::SimpleClientGoalState::SUCCEEDED)
    for (const auto& e : events.history())
      std::cerr << e.json << "\n";  // what the runtime did, for the failure's reader
  ASSERT_EQ(goal.state(), actionlib::SimpleClientGoalState::SUCCEEDED) << goal.state().getText();
  const auto result = goal.result();
  ASSERT_TRUE(result);
  EXPECT_TRUE(result->success);
  EXPECT_EQ(result->exit_reason, "");
  EXPECT_EQ(result->tree, "Main");
  ASSERT_EQ(result->tasks.size(), 1u);
  EXPECT_EQ(result->tasks[0].task, "tighten");
  EXPECT_TRUE(result->tasks[0].success);
  EXPECT_GE(result->tasks[0].counted_attempts, 1);
  EXPECT_GE(result->tasks[0].attempts, result->tasks[0].counted_attempts);
  EXPECT_TRUE(result->plugin_errors.empty());

  // Feedback named both strategies as they ran, with the selector's explanation.
  EXPECT_TRUE(goal.sawStrategy("fast"));
  EXPECT_TRUE(goal.sawStrategy("strong"));
  bool explained = false;
  for (const auto& f : goal.feedback())
    for (const auto& t : f.tasks)
      explained = explained || (!t.strategy.empty() && !t.explanation.empty());
  EXPECT_TRUE(explained);

  // No damage event in the whole run (the latched count, from the simulator itself).
  ASSERT_TRUE(waitFor([&] { return damage.count() > 0; }, 5.0)) << "no /hardware/damage_events";
  EXPECT_EQ(damage.last().data, 0u);

  // Perception found the valve in the wrist camera's image, and the planner's plans (the
  // approach, the grasp, the wind-backs of the regrasps) brought the arm there.
  int found = 0;
  for (const auto& p : perceived.history())
    found += p.status.status == GoalStatus::SUCCEEDED && p.result.observation.found &&
             p.result.observation.device == "needle_valve";
  EXPECT_GE(found, 1) << perceived.count() << " perception answers, none found the valve";
  // The strategy plans the approach with the bar both ways round and takes the better one, so
  // one of those may be out of reach; what counts is that plans came and the arm moved on them.
  int planned = 0;
  std::string refused;
  for (const auto& p : plans.history())
  {
    planned += p.status.status == GoalStatus::SUCCEEDED && !p.result.points.empty();
    if (p.status.status != GoalStatus::SUCCEEDED)
      refused += "\n  " + p.result.message;
  }
  EXPECT_GE(planned, 2) << "expected at least the approach and the grasp; refused:" << refused;
  // The first grasp and at least one regrasp held the bar (the gripper's own results): the
  // regrasp closes on the handle under ROS, not on nothing.
  int held = 0;
  for (const auto& g : grips.history())
    held += g.status.status == GoalStatus::SUCCEEDED && g.result.grasped;
  EXPECT_GE(held, 2) << grips.count() << " gripper results";

  // The runtime events, the status with the headroom against the active limit, the tree state.
  bool attempt_ended = false, task_ended = false;
  for (const auto& e : events.history())
  {
    attempt_ended = attempt_ended || e.type == "attempt_ended";
    task_ended = task_ended || (e.type == "task_ended" && e.success);
    EXPECT_FALSE(e.json.empty());
  }
  EXPECT_TRUE(attempt_ended);
  EXPECT_TRUE(task_ended);
  // The strategies cannot tell the robot from the lockstep one: the wrist strategy's grasp and
  // regrasps (perceive, plan, close; open, wind back, close, is something held?) succeed as
  // they do in lockstep (build/bin/sim_demo runs the same tree), where no attempt fails.
  for (const auto& e : events.history())
    EXPECT_FALSE(e.type == "attempt_ended" && e.outcome == "strategy_failed") << e.json;
  bool headroom = false;
  for (const auto& s : status.history())
    for (const auto& h : s.headroom)
      headroom = headroom || (h.joint == "joint6" && h.limit_nm > 0.0 && h.ratio >= 0.0);
  EXPECT_TRUE(headroom) << status.count() << " status messages, none with joint6's headroom";
  bool tree_paths = false;
  for (const auto& t : tree_state.history())
  {
    ASSERT_EQ(t.paths.size(), t.statuses.size());
    for (const auto& p : t.paths)
      tree_paths = tree_paths || p.rfind("Main/", 0) == 0;
  }
  EXPECT_TRUE(tree_paths);

  // The report, written in the background: the folder appears once it is complete.
  const std::string report_dir = result->report_dir;
  ASSERT_FALSE(report_dir.empty()) << "the result names no report";
  EXPECT_EQ(report_dir.rfind(std::string(std::getenv("ROS_HOME")) + "/reports/", 0), 0u)
      << report_dir << ": not under the default $ROS_HOME/reports";
  ASSERT_TRUE(waitFor([&] { return std::filesystem::exists(report_dir); }, 60.0)) << report_dir << " never appeared";
  const std::string table = readFile(report_dir + "/attempts.md");
  EXPECT_NE(table.find("## Task `tighten`"), std::string::npos) << table;
  EXPECT_NE(table.find("**succeeded**"), std::string::npos) << table;
  EXPECT_NE(table.find("| fast | "), std::string::npos) << table;
  EXPECT_NE(table.find("| strong | task_complete | "), std::string::npos) << table;
  EXPECT_NE(table.find("| " + std::to_string(result->tasks[0].attempts) + " | "), std::string::npos) << table;
  const std::string png = readFile(report_dir + "/timeline.png");
  ASSERT_GT(png.size(), 10000u) << readFile(report_dir + "/plot.log");
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::filesystem::remove_all(report_dir);

  // Every attempt is in the store, read back from its rows.
  adaptive_bt::SqliteExperienceStore::Options read_only;
  read_only.read_only = true;
  adaptive_bt::SqliteExperienceStore store(privateParam("experience"), read_only);
  const auto counts = store.counts();
  EXPECT_EQ(counts.trials, 1u);
  EXPECT_EQ(counts.attempts, uint64_t(result->tasks[0].attempts));
  EXPECT_GT(counts.samples, counts.attempts);
  // The file is this run's alone (an anonymous name): leave nothing behind.
  for (const char* suffix : { "", "-wal", "-shm" })
    std::remove((privateParam("experience") + suffix).c_str());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "executor_run_task_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
