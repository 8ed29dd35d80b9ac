// bt_monitor: a live terminal view of a running executor, usable over SSH.
//
//   bt_monitor [EXECUTOR] [--once] [--lines] [--timeout S]
//
// EXECUTOR is the executor's name or namespace (default /executor): the monitor reads its
// ~tree_state (node states, indented by path), ~status (task, attempt, strategy, explanation,
// headroom per joint against the active limit) and ~events (the attempt log). On a terminal it
// redraws in place (cursor home, each line cleared to its end, the rest of the screen cleared:
// no flicker), sized to the terminal; Ctrl-C exits with the cursor and the screen restored.
// Not on a terminal, or with --lines, it prints one line per change instead. --once waits (up
// to --timeout S, default 10 wall seconds) for the tree state and a status of a task, prints
// the whole view once and exits. Exit status: 0 fine, 1 --once got nothing in time, 2 bad
// arguments.

#include <ros/ros.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "adaptive_bt/RuntimeEvent.h"
#include "adaptive_bt/TaskStatus.h"
#include "adaptive_bt/TreeState.h"
#include "monitor/monitor_view.h"

using adaptive_bt::monitor::MonitorAttempt;
using adaptive_bt::monitor::MonitorHeadroom;
using adaptive_bt::monitor::MonitorNode;
using adaptive_bt::monitor::MonitorState;
using adaptive_bt::monitor::MonitorTask;

namespace
{
const char* const kUsage =
    "usage: bt_monitor [EXECUTOR] [--once] [--lines] [--timeout S]\n"
    "A live view of the executor EXECUTOR (default /executor): node states, the current attempt,\n"
    "headroom bars per joint against the active limit, and the attempt log. Ctrl-C exits.\n"
    "--once: print the view once (after the tree state and a task's status arrived) and exit;\n"
    "--lines: one line per change instead of redrawing (the default when not on a terminal).\n";

volatile std::sig_atomic_t g_stop = 0;
volatile std::sig_atomic_t g_resized = 0;

void onSignal(int)
{
  g_stop = 1;
}

void onResize(int)
{
  g_resized = 1;
}

const char* statusName(uint8_t status)
{
  switch (status)
  {
    case adaptive_bt::TreeState::IDLE:
      return "IDLE";
    case adaptive_bt::TreeState::RUNNING:
      return "RUNNING";
    case adaptive_bt::TreeState::SUCCESS:
      return "SUCCESS";
    case adaptive_bt::TreeState::FAILURE:
      return "FAILURE";
    case adaptive_bt::TreeState::SKIPPED:
      return "SKIPPED";
    default:
      return "?";
  }
}

/// The text after `"key":` in the event's JSON line (the first occurrence: attempt_ended has
/// one duration and one counted), up to the next ',' or '}'.
std::string jsonField(const std::string& json, const std::string& key)
{
  const std::string needle = "\"" + key + "\":";
  const size_t at = json.find(needle);
  if (at == std::string::npos)
    return {};
  const size_t begin = at + needle.size();
  return json.substr(begin, json.find_first_of(",}", begin) - begin);
}

/// Collects what the executor's topics say into a MonitorState, on the spinning thread.
class MonitorSubscriber
{
public:
  MonitorSubscriber(ros::NodeHandle& nh, const std::string& executor, bool print_lines) : print_lines_(print_lines)
  {
    state_.executor = executor;
    tree_sub_ = nh.subscribe(executor + "/tree_state", 5, &MonitorSubscriber::treeStateCb, this);
    status_sub_ = nh.subscribe(executor + "/status", 50, &MonitorSubscriber::statusCb, this);
    events_sub_ = nh.subscribe(executor + "/events", 200, &MonitorSubscriber::eventCb, this);
  }

  const MonitorState& state() const { return state_; }
  bool changed() const { return changed_; }
  void clearChanged() { changed_ = false; }
  /// --once has what it needs: the tree and a task's status.
  bool complete() const { return state_.has_tree_state && state_.has_status && !state_.tasks.empty(); }

private:
  void treeStateCb(const adaptive_bt::TreeState::ConstPtr& m)
  {
    state_.has_tree_state = true;
    state_.tree = m->tree;
    state_.goal_id = m->goal_id;
    state_.nodes.clear();
    for (size_t i = 0; i < m->paths.size() && i < m->statuses.size(); ++i)
      state_.nodes.push_back({ m->paths[i], statusName(m->statuses[i]) });
    // An empty tree state: the goal ended (no status follows it). Its tasks stay on screen,
    // as they ended.
    if (m->paths.empty())
      for (MonitorTask& t : state_.tasks)
        t.running = false;
    changed_ = true;
  }

  void statusCb(const adaptive_bt::TaskStatus::ConstPtr& m)
  {
    state_.has_status = true;
    if (m->goal_id != state_.goal_id && !m->goal_id.empty())
    {
      state_.goal_id = m->goal_id;
      state_.tasks.clear();  // a new goal: its tasks replace the old ones
    }
    if (!m->tree.empty())
      state_.tree = m->tree;
    MonitorTask t;
    t.task = m->progress.task;
    t.running = m->progress.running;
    t.attempt = m->progress.attempt;
    t.counted_attempts = m->progress.counted_attempts;
    t.strategy = m->progress.strategy;
    t.explanation = m->progress.explanation;
    t.ended_by = m->progress.ended_by;
    t.ended_outcome = m->progress.ended_outcome;
    for (const auto& h : m->headroom)
      t.headroom.push_back({ h.joint, h.effort_nm, h.limit_nm });
    MonitorTask* slot = nullptr;
    for (MonitorTask& existing : state_.tasks)
      if (existing.task == t.task)
        slot = &existing;
    if (print_lines_ && (!slot || slot->attempt != t.attempt || slot->strategy != t.strategy))
      std::printf("[%s] attempt %d: %s — %s\n", t.task.c_str(), t.attempt,
                  t.strategy.empty() ? "(no strategy)" : t.strategy.c_str(), t.explanation.c_str());
    if (slot)
      *slot = std::move(t);
    else
      state_.tasks.push_back(std::move(t));
    changed_ = true;
  }

  void eventCb(const adaptive_bt::RuntimeEvent::ConstPtr& m)
  {
    if (m->type == "attempt_ended")
    {
      MonitorAttempt a;
      a.task = m->task;
      a.attempt = m->attempt + 1;
      a.strategy = m->strategy;
      a.outcome = m->outcome;
      a.ended_by = m->ended_by;
      a.duration_s = std::atof(jsonField(m->json, "duration_s").c_str());
      const std::string counted = jsonField(m->json, "counted");
      a.counted = counted == "true" ? "yes" : counted == "false" ? "no" : "undecided";
      if (print_lines_)
        std::printf("[%s] attempt %d ended: %s %s%s%s, %.2f s, counted %s\n", a.task.c_str(), a.attempt,
                    a.strategy.c_str(), a.outcome.c_str(), a.ended_by.empty() ? "" : " by ", a.ended_by.c_str(),
                    a.duration_s, a.counted.c_str());
      state_.attempts.push_back(std::move(a));
      if (state_.attempts.size() > MonitorState::kMaxAttempts)
        state_.attempts.pop_front();
    }
    else if (m->type == "task_ended")
      state_.last_event = "task " + m->task + (m->success ? " succeeded" : " failed") + " after " +
                          std::to_string(m->counted_attempts) + " counted attempt(s)" +
                          (m->reason.empty() ? "" : ": " + m->reason);
    else if (m->type == "plugin_error")
      state_.last_event = "plugin error in " + m->plugin + ": " + m->reason;
    else if (m->type == "stop_requested")
      state_.last_event = "stop requested for " + m->task + ": " + m->reason;
    else
      return;
    if (print_lines_ && m->type != "attempt_ended")
      std::printf("%s\n", state_.last_event.c_str());
    changed_ = true;
  }

  MonitorState state_;
  bool print_lines_;
  bool changed_ = true;
  ros::Subscriber tree_sub_, status_sub_, events_sub_;
};

void terminalSize(int& width, int& height)
{
  winsize ws {};
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 && ws.ws_row > 0)
  {
    width = ws.ws_col;
    height = ws.ws_row;
  }
}

/// Redraws in place: cursor home, each line then "clear to end of line", then "clear to the
/// end of the screen" — nothing is blanked first, so nothing flickers.
void redraw(const MonitorState& state)
{
  int width = 80, height = 24;
  terminalSize(width, height);
  std::string frame = "\x1b[H";
  // The last row stays empty: writing it would scroll the screen.
  for (const std::string& line : adaptive_bt::monitor::renderMonitor(state, width, height - 1))
    frame += line + "\x1b[K\n";  // the terminal turns \n into \r\n
  frame += "\x1b[J";
  std::fwrite(frame.data(), 1, frame.size(), stdout);
  std::fflush(stdout);
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "bt_monitor", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
  std::string executor = "/executor";
  bool once = false, lines = false, executor_given = false;
  double timeout_s = 10.0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--once")
      once = true;
    else if (a == "--lines")
      lines = true;
    else if (a == "--timeout" && i + 1 < argc)
      timeout_s = std::atof(argv[++i]);
    else if (a == "-h" || a == "--help")
    {
      std::printf("%s", kUsage);
      return 0;
    }
    else if (!a.empty() && a[0] != '-' && !executor_given)
    {
      executor = a;
      executor_given = true;
    }
    else
    {
      std::fprintf(stderr, "bt_monitor: unexpected argument '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (!(timeout_s > 0.0))
  {
    std::fprintf(stderr, "bt_monitor: --timeout must be a number of seconds above 0\n");
    return 2;
  }
  if (executor.size() > 1 && executor.back() == '/')
    executor.pop_back();
  const bool tty = isatty(STDOUT_FILENO) != 0;
  const bool redraw_in_place = tty && !once && !lines;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGWINCH, onResize);  // redraw at the new size
  ros::NodeHandle nh;
  MonitorSubscriber monitor(nh, executor, !once && !redraw_in_place);
  if (redraw_in_place)
    std::fputs("\x1b[?1049h\x1b[?25l", stdout);  // the alternate screen, cursor hidden
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  ros::WallRate rate(20.0);
  int status = 0;
  while (!g_stop && ros::ok())
  {
    ros::spinOnce();
    if (once)
    {
      if (monitor.complete())
        break;
      if (ros::WallTime::now() > deadline)
      {
        std::fprintf(stderr,
                     "bt_monitor: nothing from %s/tree_state and %s/status within %.1f s (is the executor "
                     "running a goal, and ROS_MASTER_URI the executor's master?)\n",
                     executor.c_str(), executor.c_str(), timeout_s);
        status = 1;
        break;
      }
    }
    else if (redraw_in_place && (monitor.changed() || g_resized))
    {
      monitor.clearChanged();
      g_resized = 0;
      redraw(monitor.state());
    }
    rate.sleep();
  }
  if (redraw_in_place)
  {
    std::fputs("\x1b[?25h\x1b[?1049l", stdout);  // cursor shown, the normal screen back
    std::fflush(stdout);
  }
  if (once && status == 0)
  {
    int width = 100, height = 0;
    if (tty)
      terminalSize(width, height);
    for (const std::string& line : adaptive_bt::monitor::renderMonitor(monitor.state(), width, 0))
      std::printf("%s\n", line.c_str());
  }
  ros::shutdown();
  return status;
}
