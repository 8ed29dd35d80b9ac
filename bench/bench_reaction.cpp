// bench_reaction: the reaction latency of the stop path (issue 9 §2, docs/performance.md).
//
// Measures, per injected crossing, the time from the publication of the joint-state message
// whose reading completes a safety condition's debounce (the sensor's side: the transport and
// the executor's callback queue included) to the stop taking effect in the hardware nodelet
// (the trajectory executor's stopTrajectory() has returned); and, as a breakdown, from that
// message's arrival in the executor's joint-state callback. The tree is in the
// loop: an adaptive task whose strategy is a long arm motion, guarded by EffortLimitCondition;
// each crossing fires the condition, the strategy is halted in that tick, the executor sends
// the direct stop (arm/stop) and the arm action's cancel, and the next attempt re-arms the
// motion. The hardware nodelet (the simulator) and the executor run in one manager hosted here
// (nodelet::Loader), or with --separate-process the executor runs as the standalone node
// (TCPROS both ways).
//
// The joint states the executor reads come from this program (`/bench/joint_states`, the
// executor's ~joint_states_topic), at the hardware's sensor period: effort below the limit,
// then, from a random phase on, above it until the stop has come back. The stop names the
// reading it answered, which must be at least the `debounce_samples`-th one over the limit (it
// is later when the executor's queue dropped a reading: counted as fired late). Every end stamps
// on CLOCK_MONOTONIC: this program when it publishes a reading over the limit, the executor when
// the reading arrives (carried in the ArmStop message), the hardware when the stop took effect
// (in its ArmStopApplied answer); nothing is logged on the path and the figures are collected
// from those stamps.
//
//   bench_reaction [--crossings N] [--separate-process] [--seed S] [--debounce N]
//                  [--real-time-factor R] [--port P] [--thread-priority 0-99] [--busy-cpus]
//
// --thread-priority P runs the executor's tick thread and the hardware's arm thread at
// SCHED_FIFO P (~tick_thread_priority, ~arm_thread_priority; needs CAP_SYS_NICE, else they warn
// and keep the default scheduling); 0, the default, leaves both to the default scheduler.
// --busy-cpus runs one SCHED_IDLE spinner per core for the whole bench, so no core ever goes
// idle: a stand-in for a kernel booted with idle=poll (on these VMs a wake-up of an idle vCPU,
// which halts, is what makes the tail; docs/performance.md). SCHED_IDLE runs only when nothing
// else wants the core, so the spinners take no time from the path.
//
// It starts its own rosmaster on a free port (so a running roscore is not disturbed) and needs
// the package on ROS_PACKAGE_PATH and the devel space on CMAKE_PREFIX_PATH (`make bench-reaction`
// and the ctest entry run it through catkin's env_cached.sh). Exit status 0 when every crossing
// was answered by a stop of the motion that the reading completing the debounce caused.
#include <actionlib/client/simple_action_client.h>
#include <fcntl.h>
#include <nodelet/loader.h>
#include <ros/ros.h>
#include <sched.h>
#include <sensor_msgs/JointState.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "adaptive_bt/ArmStopApplied.h"
#include "adaptive_bt/ExecuteJointTrajectoryAction.h"
#include "adaptive_bt/RunTaskAction.h"

namespace
{
using Clock = std::chrono::steady_clock;

uint64_t monotonicNs()
{
  // steady_clock is CLOCK_MONOTONIC on Linux, as the executor's and the hardware's stamps.
  return uint64_t(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
          .count());
}

/// A reading over the limit: its header stamp, and when it was published (CLOCK_MONOTONIC ns).
struct OverReading
{
  ros::Time stamp;
  uint64_t published_ns = 0;
};

struct Options
{
  int crossings = 10000;
  bool separate_process = false;
  uint64_t seed = 1;
  int debounce_samples = 2;
  double real_time_factor = 1.0;
  int port = 0;             // 0: chosen from the process id
  int thread_priority = 0;  // SCHED_FIFO for the tick and arm threads; 0: default scheduling
  bool busy_cpus = false;   // keep every core out of idle with SCHED_IDLE spinners
};

const double kSensorPeriodS = 0.002;    // the hardware's control period: 500 Hz of ROS time
const double kEffortLimitNm = 10.0;     // the strategy's safe limit on joint1
const double kOverLimitNm = 20.0;       // a crossing's reading
const double kStopTimeoutS = 2.0;       // wall seconds for a crossing's stop to come back
const double kReArmTimeoutS = 5.0;      // wall seconds for the next attempt's motion to run
const int kSettlePeriods = 10;          // sensor periods below the limit between crossings
const double kMotionDurationS = 1.0e5;  // the long motion: joint1 creeps 0.3 rad over it
const double kMotionOffsetRad = 0.3;

[[noreturn]] void fail(const std::string& what)
{
  std::fprintf(stderr, "bench_reaction: %s\n", what.c_str());
  std::fflush(stderr);
  // The children die with us (PR_SET_PDEATHSIG); ROS's own threads are not unwound.
  std::_Exit(1);
}

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto value = [&](const char* name) -> std::string
    {
      if (i + 1 >= argc)
        fail(std::string(name) + " needs a value");
      return argv[++i];
    };
    try
    {
      if (a == "--crossings")
        o.crossings = std::stoi(value("--crossings"));
      else if (a == "--separate-process")
        o.separate_process = true;
      else if (a == "--seed")
        o.seed = std::stoull(value("--seed"));
      else if (a == "--debounce")
        o.debounce_samples = std::stoi(value("--debounce"));
      else if (a == "--real-time-factor")
        o.real_time_factor = std::stod(value("--real-time-factor"));
      else if (a == "--port")
        o.port = std::stoi(value("--port"));
      else if (a == "--thread-priority")
        o.thread_priority = std::stoi(value("--thread-priority"));
      else if (a == "--busy-cpus")
        o.busy_cpus = true;
      else if (a.rfind("__", 0) == 0 || a.find(":=") != std::string::npos)
        continue;  // ROS remapping arguments
      else
        fail("unknown argument '" + a +
             "'; usage: bench_reaction [--crossings N] [--separate-process] [--seed S] [--debounce N] "
             "[--real-time-factor R] [--port P] [--thread-priority 0-99] [--busy-cpus]");
    }
    catch (const std::logic_error&)
    {
      fail("argument " + a + ": '" + argv[i] + "' is not a number");
    }
  }
  if (o.crossings < 1 || o.debounce_samples < 1 || !(o.real_time_factor > 0.0) || o.port < 0 || o.port > 65535 ||
      o.thread_priority < 0 || o.thread_priority > 99)
    fail(
        "need --crossings >= 1, --debounce >= 1, --real-time-factor > 0, 0 <= --port <= 65535 and 0 <= "
        "--thread-priority <= 99");
  if (o.port == 0)
    o.port = 20000 + int(getpid() % 20000);
  return o;
}

/// A child process that dies with this one; its output goes to `log_path`.
pid_t spawn(const std::vector<std::string>& args, const std::string& log_path)
{
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0)
    fail("cannot fork for " + args[0]);
  if (pid == 0)
  {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent)
      _exit(1);
    const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0)
    {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    std::vector<char*> argv;
    for (const auto& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

/// A child that spins at SCHED_IDLE until this process dies (--busy-cpus).
pid_t spawnIdleSpinner()
{
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0)
    fail("cannot fork a spinner for --busy-cpus");
  if (pid == 0)
  {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent)
      _exit(1);
    sched_param none {};
    if (sched_setscheduler(0, SCHED_IDLE, &none) != 0)
      _exit(2);
    for (volatile uint64_t spins = 0;; spins = spins + 1)
    {
    }
  }
  return pid;
}

void stop(pid_t pid)
{
  if (pid <= 0)
    return;
  kill(pid, SIGINT);
  for (int i = 0; i < 50; ++i)
  {
    if (waitpid(pid, nullptr, WNOHANG) == pid)
      return;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

double percentile(std::vector<double> sorted, double p)
{
  const size_t index = size_t(std::ceil(p * double(sorted.size()))) - 1;
  return sorted[std::min(index, sorted.size() - 1)];
}

std::string loadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

/// The test tree: one adaptive task, a long motion as its only strategy, EffortLimitCondition
/// with `debounce` readings, re-attempted without counting (regrasp) so it re-arms for ever.
std::string writeTree(const std::string& dir, const std::vector<double>& target_rad, int debounce)
{
  std::string target;
  for (double q : target_rad)
    target += (target.empty() ? "" : ";") + std::to_string(q);
  const std::string path = dir + "/reaction.xml";
  std::ofstream out(path);
  out << "<root BTCPP_format=\"4\" main_tree_to_execute=\"Reaction\">\n"
      << "  <BehaviorTree ID=\"Reaction\">\n"
      << "    <AdaptiveTask name=\"reaction\" max_attempts=\"1000000\" max_total_attempts=\"100000000\">\n"
      << "      <Selector name=\"selector\" type=\"adaptive_bt/FixedOrderSelector\"/>\n"
      << "      <Strategy name=\"long_motion\" type=\"adaptive_bt/SubtreeStrategy\" tree=\"LongMotion\"\n"
      << "                joints=\"joint1\" effort_limits_nm=\"" << kEffortLimitNm << "\"\n"
      << "                nominal_attempt_duration_s=\"" << kMotionDurationS
      << "\" nominal_progress_per_attempt=\"1\"/>\n"
      << "      <StrategyCondition name=\"effort_limit\" type=\"adaptive_bt/EffortLimitCondition\"\n"
      << "                         stale_after_s=\"1.0\" debounce_samples=\"" << debounce
      << "\" reattempt=\"regrasp\"/>\n"
      << "    </AdaptiveTask>\n"
      << "  </BehaviorTree>\n"
      << "  <BehaviorTree ID=\"LongMotion\">\n"
      << "    <adaptive_bt.MoveArmToJoints positions=\"" << target << "\" duration_s=\"" << kMotionDurationS << "\"/>\n"
      << "  </BehaviorTree>\n"
      << "</root>\n";
  if (!out)
    fail("cannot write the test tree " + path);
  return path;
}

/// What the bench's callbacks (its own spinner thread) hand to the main thread.
struct Shared
{
  std::mutex mutex;
  std::condition_variable cv;
  sensor_msgs::JointState::ConstPtr first_hardware_state;
  std::vector<adaptive_bt::ArmStopApplied::ConstPtr> answers;  // preallocated
  std::string feedback_goal;                                   // the arm goal giving feedback
};

/// The executor's sensor stream: readings at the sensor period. A crossing starts at a random
/// fraction of a period (its phase against the hardware's control loop and the executor's
/// timers) and stays over the limit until the bench ends it, once the stop has come back: a
/// reading the executor's small subscriber queue drops (ticks falling behind) then only delays
/// the firing, and the bench sees which reading fired.
class SensorStream
{
public:
  SensorStream(ros::NodeHandle& nh, const sensor_msgs::JointState& template_state, double period_wall_s, uint64_t seed)
      : template_(template_state),
        period_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_wall_s))),
        rng_(seed)
  {
    pub_ = nh.advertise<sensor_msgs::JointState>("/bench/joint_states", 10);
    joint1_ = size_t(std::find(template_.name.begin(), template_.name.end(), "joint1") - template_.name.begin());
    if (joint1_ >= template_.name.size())
      fail("the hardware's joint states have no joint1");
    template_.effort.assign(template_.name.size(), 0.0);
    template_.velocity.assign(template_.name.size(), 0.0);
    over_stamps_.reserve(4096);
  }
  ~SensorStream()
  {
    running_ = false;
    if (thread_.joinable())
      thread_.join();
  }
  void start()
  {
    thread_ = std::thread([this] { loop(); });
  }

  /// Readings go over the limit from the next one on (after the random phase).
  void startCrossing()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    over_stamps_.clear();
    crossing_ = true;
    phase_pending_ = true;
  }
  /// Readings are below the limit again; returns the stamps of the crossing's readings.
  std::vector<OverReading> endCrossing()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    crossing_ = false;
    return over_stamps_;
  }

private:
  void loop()
  {
    std::uniform_real_distribution<double> phase(0.0, 1.0);
    Clock::time_point next = Clock::now();
    ros::Time last_stamp;
    while (running_ && ros::ok())
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (phase_pending_)
        {
          phase_pending_ = false;
          next += std::chrono::duration_cast<Clock::duration>(period_ * phase(rng_));
        }
      }
      std::this_thread::sleep_until(next);
      next += period_;
      sensor_msgs::JointStatePtr msg(new sensor_msgs::JointState(template_));
      // Strictly increasing stamps: the condition counts a reading once per stamp.
      ros::Time stamp = ros::Time::now();
      if (stamp <= last_stamp)
        stamp = last_stamp + ros::Duration(0, 1000);
      last_stamp = stamp;
      msg->header.stamp = stamp;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (crossing_)
        {
          msg->effort[joint1_] = kOverLimitNm;
          // Stamped before the publish: in one manager the executor's callback can run (and
          // the stop come back) before publish() returns.
          over_stamps_.push_back({ stamp, monotonicNs() });
        }
      }
      pub_.publish(msg);  // never touched again
    }
  }

  sensor_msgs::JointState template_;
  Clock::duration period_;
  std::mt19937_64 rng_;
  ros::Publisher pub_;
  size_t joint1_ = 0;
  std::atomic<bool> running_ { true };
  std::thread thread_;
  std::mutex mutex_;
  bool crossing_ = false;                 // under mutex_
  bool phase_pending_ = false;            // under mutex_
  std::vector<OverReading> over_stamps_;  // under mutex_: the crossing's readings so far
};

template <class Predicate>
bool waitFor(Shared& shared, double timeout_s, Predicate done)
{
  std::unique_lock<std::mutex> lock(shared.mutex);
  return shared.cv.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return done() || !ros::ok(); }) &&
         ros::ok();
}

}  // namespace

int main(int argc, char** argv)
{
  const Options options = parse(argc, argv);
  char dir_template[] = "/tmp/bench_reaction.XXXXXX";
  const char* dir_made = mkdtemp(dir_template);
  if (!dir_made)
    fail("cannot create a directory under /tmp");
  const std::string dir = dir_made;
  const std::string master_uri = "http://127.0.0.1:" + std::to_string(options.port);
  setenv("ROS_MASTER_URI", master_uri.c_str(), 1);
  const pid_t master = spawn({ "rosmaster", "--core", "-p", std::to_string(options.port) }, dir + "/rosmaster.log");
  pid_t executor_process = 0;

  std::vector<pid_t> spinners;
  if (options.busy_cpus)
    for (unsigned k = 0; k < std::max(1u, std::thread::hardware_concurrency()); ++k)
      spinners.push_back(spawnIdleSpinner());

  ros::init(argc, argv, "bench_reaction", ros::init_options::NoSigintHandler);
  const Clock::time_point master_deadline = Clock::now() + std::chrono::seconds(20);
  while (!ros::master::check())
  {
    if (Clock::now() > master_deadline)
      fail("rosmaster on " + master_uri + " did not answer within 20 s (see " + dir + "/rosmaster.log)");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ros::param::set("/use_sim_time", true);
  ros::param::set("/hardware/scene", std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml");
  ros::param::set("/hardware/real_time_factor", options.real_time_factor);
  ros::param::set("/hardware/arm_thread_priority", options.thread_priority);
  ros::param::set("/executor/tick_thread_priority", options.thread_priority);

  ros::NodeHandle nh;
  Shared shared;
  shared.answers.reserve(size_t(options.crossings) + 16);
  ros::Subscriber first_state_sub =
      nh.subscribe<sensor_msgs::JointState>("/joint_states", 1,
                                            [&shared](const sensor_msgs::JointState::ConstPtr& m)
                                            {
                                              std::lock_guard<std::mutex> lock(shared.mutex);
                                              if (!shared.first_hardware_state)
                                                shared.first_hardware_state = m;
                                              shared.cv.notify_all();
                                            });
  ros::Subscriber answers_sub = nh.subscribe<adaptive_bt::ArmStopApplied>(
      "/hardware/arm_stops", 1000,
      [&shared](const adaptive_bt::ArmStopApplied::ConstPtr& m)
      {
        std::lock_guard<std::mutex> lock(shared.mutex);
        shared.answers.push_back(m);
        shared.cv.notify_all();
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::Subscriber feedback_sub = nh.subscribe<adaptive_bt::ExecuteJointTrajectoryActionFeedback>(
      "/arm/execute_trajectory/feedback", 10,
      [&shared](const adaptive_bt::ExecuteJointTrajectoryActionFeedback::ConstPtr& m)
      {
        std::lock_guard<std::mutex> lock(shared.mutex);
        shared.feedback_goal = m->status.goal_id.id;
        shared.cv.notify_all();
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();

  nodelet::Loader manager(false);
  const nodelet::M_string no_remappings;
  const nodelet::V_string no_arguments;
  if (!manager.load("/hardware", "adaptive_bt/HardwareNodelet", no_remappings, no_arguments))
    fail(
        "cannot load adaptive_bt/HardwareNodelet (is the package on ROS_PACKAGE_PATH and its devel space on "
        "CMAKE_PREFIX_PATH?)");
  if (!waitFor(shared, 20.0, [&] { return shared.first_hardware_state != nullptr; }))
    fail("no joint state from the hardware nodelet within 20 s");
  first_state_sub.shutdown();
  sensor_msgs::JointState hardware_state = *shared.first_hardware_state;

  std::vector<double> target(6, 0.0);
  for (size_t j = 0; j < 6; ++j)
  {
    const auto it = std::find(hardware_state.name.begin(), hardware_state.name.end(), "joint" + std::to_string(j + 1));
    if (it == hardware_state.name.end())
      fail("the hardware's joint states have no joint" + std::to_string(j + 1));
    target[j] = hardware_state.position[size_t(it - hardware_state.name.begin())];
  }
  target[0] += kMotionOffsetRad;
  const std::string tree = writeTree(dir, target, options.debounce_samples);
  ros::param::set("/executor/tree", tree);
  ros::param::set("/executor/joint_states_topic", std::string("/bench/joint_states"));

  SensorStream stream(nh, hardware_state, kSensorPeriodS / options.real_time_factor, options.seed);
  stream.start();
  if (options.separate_process)
    executor_process = spawn({ ABT_EXECUTOR_PATH, "__name:=executor" }, dir + "/executor.log");
  else if (!manager.load("/executor", "adaptive_bt/ExecutorNodelet", no_remappings, no_arguments))
    fail("cannot load adaptive_bt/ExecutorNodelet");

  actionlib::SimpleActionClient<adaptive_bt::RunTaskAction> run_task(nh, "/executor/run_task", false);
  if (!run_task.waitForServer(ros::Duration(60.0)))
    fail("the executor's /executor/run_task did not come up within 60 s" +
         (options.separate_process ? " (see " + dir + "/executor.log)" : std::string()));
  adaptive_bt::RunTaskGoal goal;
  goal.tree = "Reaction";
  run_task.sendGoal(goal);

  std::mt19937_64 rng(options.seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_int_distribution<int> whole_periods(0, 3);
  std::vector<double> reaction_us, callback_us;
  // The breakdown of the path, for the directly stopped crossings: the reading's transport and
  // wait for the executor's thread; the tick up to the stop's publication; the stop's transport
  // and wait for a hardware thread; the wait for the hardware's lock (a control step in
  // progress); stopTrajectory() itself.
  std::vector<double> to_callback_us, tick_us, to_hardware_us, lock_wait_us, stop_call_us;
  callback_us.reserve(size_t(options.crossings));
  reaction_us.reserve(size_t(options.crossings));
  int by_direct = 0, by_cancel = 0, unmeasured = 0, late = 0, stopped_otherwise = 0;
  const std::string load_before = loadAverage();
  const Clock::time_point bench_start = Clock::now();
  size_t seen = 0;  // answers looked at
  while (int(reaction_us.size()) < options.crossings)
  {
    const std::string k = std::to_string(reaction_us.size());
    // Readings below the limit for a while, so that every attempt that re-armed while the last
    // crossing was held has seen its condition clear (or fired and been stopped); then a motion
    // runs once the hardware gives fresh feedback.
    std::this_thread::sleep_for(
        std::chrono::duration<double>(kSettlePeriods * kSensorPeriodS / options.real_time_factor));
    {
      std::lock_guard<std::mutex> lock(shared.mutex);
      shared.feedback_goal.clear();
    }
    if (!waitFor(shared, kReArmTimeoutS, [&] { return !shared.feedback_goal.empty(); }))
      fail("crossing " + k + ": no arm motion ran within " + std::to_string(kReArmTimeoutS) + " s (run_task state " +
           run_task.getState().toString() + ")");
    // A random number of sensor periods into the motion; the phase within the period is the
    // stream's.
    std::this_thread::sleep_for(
        std::chrono::duration<double>(whole_periods(rng) * kSensorPeriodS / options.real_time_factor));
    const ros::Time crossing_start = ros::Time::now();
    stream.startCrossing();
    // The answer to this crossing names one of its readings; answers to earlier readings are
    // stops of motions that re-armed while the previous crossing was still held (skipped).
    adaptive_bt::ArmStopApplied::ConstPtr a;
    const bool answered = waitFor(shared, kStopTimeoutS,
                                  [&]
                                  {
                                    for (; seen < shared.answers.size(); ++seen)
                                      if (shared.answers[seen]->stop.reading_stamp >= crossing_start)
                                      {
                                        a = shared.answers[seen++];
                                        return true;
                                      }
                                    return false;
                                  });
    const std::vector<OverReading> over = stream.endCrossing();
    if (!answered)
      fail("crossing " + k + ": no stop came back within " + std::to_string(kStopTimeoutS) + " s after " +
           std::to_string(over.size()) + " readings over the limit (is the hardware subscribed to arm/stop? run_task " +
           run_task.getState().toString() + ")");
    const auto named =
        std::find_if(over.begin(), over.end(), [&](const OverReading& r) { return r.stamp == a->stop.reading_stamp; });
    if (named == over.end())
    {
      // A stop for a reading below the limit: the motion was halted for another reason (on a
      // loaded machine, e.g. a reading that came too late for the condition's staleness
      // check). Not this crossing's reaction: repeated, counted, and at most 1 % of them.
      if (++stopped_otherwise > std::max(1, options.crossings / 100))
        fail("crossing " + k + ": the stop names the reading at " + std::to_string(a->stop.reading_stamp.toSec()) +
             " s, which was not over the limit (" + std::to_string(stopped_otherwise) +
             " such stops, more than 1 % of the crossings)");
      continue;
    }
    const int position = int(named - over.begin()) + 1;
    if (position < options.debounce_samples)
      fail("crossing " + k + ": the condition fired on reading " + std::to_string(position) + " over the limit; its " +
           "debounce needs " + std::to_string(options.debounce_samples));
    if (a->stopped_by == adaptive_bt::ArmStopApplied::NONE)
    {
      ++unmeasured;  // the cancel stopped a motion sent in the stop's ROS-time instant
      continue;
    }
    if (position > options.debounce_samples)
      ++late;  // the executor did not see every reading (its queue dropped one)
    (a->stopped_by == adaptive_bt::ArmStopApplied::DIRECT ? by_direct : by_cancel)++;
    reaction_us.push_back(double(int64_t(a->stopped_ns) - int64_t(named->published_ns)) * 1e-3);
    callback_us.push_back(double(int64_t(a->stopped_ns) - int64_t(a->stop.reading_arrival_ns)) * 1e-3);
    if (a->stopped_by == adaptive_bt::ArmStopApplied::DIRECT && position == options.debounce_samples)
    {
      const auto us = [](uint64_t from, uint64_t to) { return double(int64_t(to) - int64_t(from)) * 1e-3; };
      to_callback_us.push_back(us(named->published_ns, a->stop.reading_arrival_ns));
      tick_us.push_back(us(a->stop.reading_arrival_ns, a->stop.published_ns));
      to_hardware_us.push_back(us(a->stop.published_ns, a->received_ns));
      lock_wait_us.push_back(us(a->received_ns, a->locked_ns));
      stop_call_us.push_back(us(a->locked_ns, a->stopped_ns));
    }
  }
  const double bench_s = std::chrono::duration<double>(Clock::now() - bench_start).count();
  const std::string load_after = loadAverage();
  spinner.stop();

  std::vector<double> sorted = reaction_us;
  std::sort(sorted.begin(), sorted.end());
  const double p50 = percentile(sorted, 0.50), p99 = percentile(sorted, 0.99), max = sorted.back();
  std::printf("configuration %s\n", options.separate_process
                                        ? "separate-process (hardware nodelet in a manager, executor node, TCPROS)"
                                        : "one-manager (hardware and executor nodelets, zero-copy)");
  std::printf("stop_path direct (arm/stop, beside the actionlib cancel)\n");
  std::printf("crossings %d\n", int(reaction_us.size()));
  std::printf("stopped_by_direct %d\n", by_direct);
  std::printf("stopped_by_cancel %d\n", by_cancel);
  std::printf("crossings_fired_late %d\n", late);
  std::printf("crossings_unmeasured %d\n", unmeasured);
  std::printf("crossings_stopped_otherwise %d\n", stopped_otherwise);
  std::printf("reaction_us_p50 %.1f\n", p50);
  std::printf("reaction_us_p99 %.1f\n", p99);
  std::printf("reaction_us_max %.1f\n", max);
  // The breakdown: from the reading's arrival in the executor's callback (the transport of the
  // reading and its wait in the executor's callback queue left out).
  std::vector<double> from_callback = callback_us;
  std::sort(from_callback.begin(), from_callback.end());
  std::printf("callback_to_stop_us_p50 %.1f\n", percentile(from_callback, 0.50));
  std::printf("callback_to_stop_us_p99 %.1f\n", percentile(from_callback, 0.99));
  std::printf("callback_to_stop_us_max %.1f\n", from_callback.back());
  const auto breakdown = [](const char* name, std::vector<double> v)
  {
    if (v.empty())
      return;
    std::sort(v.begin(), v.end());
    std::printf("%s_us_p50 %.1f\n%s_us_p99 %.1f\n%s_us_max %.1f\n", name, percentile(v, 0.50), name,
                percentile(v, 0.99), name, v.back());
  };
  breakdown("reading_to_executor", to_callback_us);
  breakdown("executor_tick_to_stop_publish", tick_us);
  breakdown("stop_to_hardware_callback", to_hardware_us);
  breakdown("hardware_lock_wait", lock_wait_us);
  breakdown("stop_trajectory_call", stop_call_us);
  std::printf("debounce_samples %d\n", options.debounce_samples);
  std::printf("debounce_periods %d\n", options.debounce_samples - 1);
  std::printf("filter_periods 0\n");
  std::printf("sensor_period_ms %.1f\n", kSensorPeriodS * 1e3);
  std::printf("real_time_factor %.2f\n", options.real_time_factor);
  std::printf("thread_priority %d\n", options.thread_priority);
  std::printf("busy_cpus %s\n", options.busy_cpus ? "yes (one SCHED_IDLE spinner per core)" : "no");
  std::printf(
      "also_running hardware control loop (simulator, joint_states, /clock, tf 100 Hz), executor timers "
      "(heartbeat 20 Hz, min-rate tick 50 Hz, status 10 Hz), per attempt: selection, SQLite :memory: commit, "
      "events, tree state, feedback\n");
  std::printf("wall_s %.1f\n", bench_s);
  std::printf("loadavg_before %s\n", load_before.c_str());
  std::printf("loadavg_after %s\n", load_after.c_str());
  std::fflush(stdout);

  bool sane = p50 > 0.0 && p50 <= p99 && p99 <= max && int(reaction_us.size()) == options.crossings;
  if (!sane)
    std::fprintf(stderr, "bench_reaction: the figures are not sane (p50 %.1f, p99 %.1f, max %.1f µs)\n", p50, p99, max);
  run_task.cancelGoal();
  stop(executor_process);
  for (pid_t spinner : spinners)
  {
    kill(spinner, SIGKILL);
    waitpid(spinner, nullptr, 0);
  }
  if (sane)
  {
    // Its logs matter only when something failed (fail() leaves the directory for them).
    stop(master);
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
  std::_Exit(sane ? 0 : 1);  // the manager's threads are left to the process's end; the master dies with us
}
