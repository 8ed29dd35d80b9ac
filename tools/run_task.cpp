// run_task: sends a RunTask goal to the executor and prints its feedback as it arrives.
//
//   run_task TREE [key=value ...] [--cancel[=S]] [--action NAME] [--server-timeout S]
//
// TREE is a <BehaviorTree> ID of the executor's document ("" or "main": its main tree); the
// key=value parameters go to the tree's root blackboard (known_state:TASK=VALUE gives a task a
// known initial state). Ctrl-C cancels the goal and waits for its result: the executor stops
// the strategy and runs the recovery first. --cancel cancels it S seconds (wall) after it was
// accepted (default 0), to try the stop with recovery. Exit status: 0 the goal succeeded (with
// --cancel: it was preempted after its recovery); 1 it failed, was rejected or preempted; 2 bad
// arguments, no executor, or the executor gone for 5 s while the goal ran; 130 cancelled by
// Ctrl-C. The last line is SUCCESS, FAILURE or
// PREEMPTED, with the goal's report folder when the executor writes one:
// "SUCCESS (report: DIR)".

#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "adaptive_bt/RunTaskAction.h"

namespace
{
const char* const kUsage =
    "usage: run_task TREE [key=value ...] [--cancel[=S]] [--action NAME] [--server-timeout S]\n"
    "Sends a RunTask goal to the executor (default action /executor/run_task), prints the\n"
    "feedback as it arrives, exits 0 on success. TREE \"\" or main: the document's main tree.\n"
    "Ctrl-C cancels the goal and waits for the result (the recovery runs first).\n";

volatile std::sig_atomic_t g_interrupts = 0;

void onSigint(int)
{
  g_interrupts = g_interrupts + 1;
}

/// Prints what changed in a task's progress since the last feedback (the attempt that ended,
/// then the one that started: a tick often does both).
class ProgressPrinter
{
public:
  void print(const adaptive_bt::RunTaskFeedback& feedback)
  {
    for (const auto& t : feedback.tasks)
    {
      adaptive_bt::TaskProgress& last = last_[t.task];
      if (t.started && !last.started)
        std::printf("[%s] started\n", t.task.c_str());
      if (t.ended_attempt != last.ended_attempt && t.ended_attempt > 0)
        std::printf("[%s] attempt %d ended: %s%s%s (%s)\n", t.task.c_str(), t.ended_attempt, t.ended_outcome.c_str(),
                    t.ended_by.empty() ? "" : " by ", t.ended_by.c_str(), t.end_reason.c_str());
      if (t.attempt != last.attempt || t.strategy != last.strategy)
      {
        if (!t.strategy.empty())
          std::printf("[%s] attempt %d: %s (counted so far %d) — %s\n", t.task.c_str(), t.attempt, t.strategy.c_str(),
                      t.counted_attempts, t.explanation.c_str());
      }
      if (!t.stop_reason.empty() && t.stop_reason != last.stop_reason)
        std::printf("[%s] stopping (%s): the strategy halts, the recovery runs\n", t.task.c_str(),
                    t.stop_reason.c_str());
      if (t.strategy.empty() && !t.explanation.empty() && t.explanation != last.explanation)
        std::printf("[%s] no strategy: %s\n", t.task.c_str(), t.explanation.c_str());
      if (last.running && !t.running && t.started)
        std::printf("[%s] ended after %d counted attempt(s)\n", t.task.c_str(), t.counted_attempts);
      last = t;
    }
    std::fflush(stdout);
  }

private:
  std::map<std::string, adaptive_bt::TaskProgress> last_;
};

}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "run_task", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
  std::string action = "/executor/run_task";
  double server_timeout_s = 30.0;
  double cancel_after_s = -1.0;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    try
    {
      if (a == "-h" || a == "--help")
      {
        std::printf("%s", kUsage);
        return 0;
      }
      if (a == "--cancel")
        cancel_after_s = 0.0;
      else if (a.rfind("--cancel=", 0) == 0)
      {
        cancel_after_s = std::stod(a.substr(9));
        if (!(cancel_after_s >= 0.0))
          throw std::invalid_argument("negative");
      }
      else if (a == "--action" && i + 1 < argc)
        action = argv[++i];
      else if (a == "--server-timeout" && i + 1 < argc)
        server_timeout_s = std::stod(argv[++i]);
      else if (a.rfind("--", 0) == 0)
      {
        std::fprintf(stderr, "run_task: unknown option '%s'\n%s", a.c_str(), kUsage);
        return 2;
      }
      else
        positional.push_back(a);
    }
    catch (const std::exception&)
    {
      std::fprintf(stderr, "run_task: %s needs a number of seconds\n", a.c_str());
      return 2;
    }
  }
  if (positional.empty())
  {
    std::fprintf(stderr, "run_task: name the tree to run\n%s", kUsage);
    return 2;
  }
  adaptive_bt::RunTaskGoal goal;
  goal.tree = positional[0] == "main" ? std::string() : positional[0];
  goal.params.assign(positional.begin() + 1, positional.end());
  for (const auto& p : goal.params)
    if (p.find('=') == std::string::npos)
    {
      std::fprintf(stderr, "run_task: '%s' is not key=value\n%s", p.c_str(), kUsage);
      return 2;
    }
  std::signal(SIGINT, onSigint);

  actionlib::SimpleActionClient<adaptive_bt::RunTaskAction> client(action, true);
  const ros::WallTime wait_until = ros::WallTime::now() + ros::WallDuration(server_timeout_s);
  while (!client.isServerConnected() && ros::WallTime::now() < wait_until && !g_interrupts && ros::ok())
    ros::WallDuration(0.05).sleep();
  if (!client.isServerConnected())
  {
    std::fprintf(stderr, "run_task: no executor serves %s (waited %.0f s; ROS_MASTER_URI=%s)\n", action.c_str(),
                 server_timeout_s, ros::master::getURI().c_str());
    return 2;
  }

  ProgressPrinter printer;
  std::printf("run_task: goal: tree %s%s\n", goal.tree.empty() ? "(main)" : goal.tree.c_str(),
              goal.params.empty() ? "" : (", " + std::to_string(goal.params.size()) + " parameter(s)").c_str());
  std::fflush(stdout);
  // Written by the client's spin thread, read here.
  std::atomic<double> active_at_s { -1.0 };
  client.sendGoal(
      goal, actionlib::SimpleActionClient<adaptive_bt::RunTaskAction>::SimpleDoneCallback(),
      [&] { active_at_s = ros::WallTime::now().toSec(); },
      [&](const adaptive_bt::RunTaskFeedbackConstPtr& feedback) { printer.print(*feedback); });

  bool cancelled = false;
  // An executor that died (or a lost connection) would leave the goal pending for ever.
  constexpr double kServerLostAfterS = 5.0;
  ros::WallTime server_seen = ros::WallTime::now();
  while (ros::ok())
  {
    const actionlib::SimpleClientGoalState state = client.getState();
    if (state.isDone())
      break;
    if (client.isServerConnected())
      server_seen = ros::WallTime::now();
    else if ((ros::WallTime::now() - server_seen).toSec() > kServerLostAfterS)
    {
      std::fprintf(stderr,
                   "run_task: the executor's %s went away %.0f s ago with the goal %s; its outcome is unknown\n",
                   action.c_str(), kServerLostAfterS, state.toString().c_str());
      return 2;
    }
    const double started_s = active_at_s;
    const bool timed_cancel =
        cancel_after_s >= 0.0 && started_s >= 0.0 && ros::WallTime::now().toSec() - started_s >= cancel_after_s;
    if (!cancelled && (g_interrupts > 0 || timed_cancel))
    {
      std::printf(
          "run_task: cancelling; the executor stops the strategy and runs the recovery "
          "(Ctrl-C again to leave without waiting)\n");
      std::fflush(stdout);
      client.cancelGoal();
      cancelled = true;
    }
    if (g_interrupts > 1)
    {
      std::fprintf(stderr, "run_task: left without waiting for the result\n");
      return 130;
    }
    ros::WallDuration(0.02).sleep();
  }
  const actionlib::SimpleClientGoalState state = client.getState();
  const adaptive_bt::RunTaskResultConstPtr result = client.getResult();
  if (result)
  {
    for (const auto& t : result->tasks)
      std::printf("[%s] %s, %d counted attempt(s) of %d%s%s\n", t.task.c_str(),
                  t.success ? "succeeded" : (t.stopped ? "stopped" : "failed"), t.counted_attempts, t.attempts,
                  t.exit_reason.empty() ? "" : ": ", t.exit_reason.c_str());
    for (const auto& e : result->plugin_errors)
      std::printf("plugin error: %s\n", e.c_str());
  }
  const std::string reason = result && !result->exit_reason.empty() ? result->exit_reason : state.getText();
  // The last line is the summary (make run shows it): the outcome word first, then the report.
  const std::string report = result && !result->report_dir.empty() ? " (report: " + result->report_dir + ")" : "";
  if (state == actionlib::SimpleClientGoalState::SUCCEEDED)
  {
    std::printf("SUCCESS%s\n", report.c_str());
    return 0;
  }
  std::printf("%s%s%s%s\n", state == actionlib::SimpleClientGoalState::PREEMPTED ? "PREEMPTED" : "FAILURE",
              state == actionlib::SimpleClientGoalState::REJECTED ? " (rejected)" : "", report.c_str(),
              reason.empty() ? "" : (": " + reason).c_str());
  if (state == actionlib::SimpleClientGoalState::PREEMPTED && g_interrupts > 0)
    return 130;
  if (state == actionlib::SimpleClientGoalState::PREEMPTED && cancel_after_s >= 0.0)
    return 0;
  return 1;
}
