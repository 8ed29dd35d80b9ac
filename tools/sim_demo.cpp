// sim_demo: an adaptive task on the simulated robot, in lockstep (no ROS master needed).
//
//   sim_demo [--task TASK [--baseline] | --tree FILE] [--scene FILE] [--seed N] [--experience DB]
//            [--trials N] [--quiet]
//
// --task runs one of the paper's tasks (docs/tasks.md): trees/tasks/TASK_adaptive.xml, or
// TASK_baseline.xml with --baseline, on config/scenes/TASK.yaml unless --scene names another.
// The tree runs from the scene's start, one root tick per 2 ms control step of the simulator:
// the strategy's setup finds the valve's handle with the wrist camera, plans the approach and
// the grasp, and grasps it, then twists. Prints what the robot perceived and planned
// ("robot:" lines), the adaptive runtime's events as they happen, and a summary per trial
// (--quiet: the summary only). Exit status:
// 0 every trial succeeded, 1 a trial failed, 2 bad arguments or a file that does not load.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/lockstep/lockstep_host.h"
#include "adaptive_bt/sim/scene.h"
#ifdef ADAPTIVE_BT_WITH_PLUGINS
#include "adaptive_bt/plugin_loader.h"
#else
#include "adaptive_bt/shipped_plugins.h"
#endif

#ifndef ABT_SOURCE_DIR
#define ABT_SOURCE_DIR "."
#endif

using namespace adaptive_bt;

namespace
{
const char* const kUsage =
    "usage: sim_demo [--task TASK [--baseline] | --tree FILE] [--scene FILE] [--seed N] [--experience DB]\n"
    "                [--trials N] [--quiet]\n"
    "Runs an adaptive task on the simulated Z1 in lockstep: one of the paper's tasks (--task; its\n"
    "adaptive tree, or the paper's baseline with --baseline, on the task's default scene), a tree\n"
    "of one's own (--tree), or by default tightening the needle valve with two head-on wrist\n"
    "strategies (trees/tasks/needle_valve_tighten_wrist.xml).\n"
    "TASK: needle_valve_tighten, needle_valve_loosen, walk_and_manipulate, globe_valve_tighten,\n"
    "      estop_press, estop_release, groceries_packing\n";

// ARCHITECTURE §7's task names, in the paper's order.
const std::vector<std::string> kTasks = { "needle_valve_tighten", "needle_valve_loosen", "walk_and_manipulate",
                                          "globe_valve_tighten",  "estop_press",         "estop_release",
                                          "groceries_packing" };

bool readable(const std::string& path)
{
  return std::ifstream(path).good();
}

/// What the simulator says of the scene's devices and items at the end: its truth, for the
/// summary (the robot never reads it).
std::string deviceSummary(sim::Simulator& sim)
{
  std::string out;
  for (const auto& v : sim.config().valves)
  {
    sim::Valve& valve = sim.valve(v.params.name);
    out += "; " + v.params.name + " seating torque reached " + formatRounded(valve.maxSeatingTorqueNm(), 3) + " N·m (" +
           (valve.isTight() ? "tight" : "not tight") + "), " + formatRounded(valve.rotationToClosed(), 3) +
           " rad from closed";
  }
  for (const auto& e : sim.config().estops)
    out += "; " + e.params.name + (sim.estop(e.params.name).isLatched() ? " latched" : " released");
  for (const auto& i : sim.config().items)
  {
    const sim::GroceryItem& item = sim.item(i.params.name);
    out += "; " + i.params.name + (item.damaged ? " damaged" : item.dropped ? " dropped" : " intact");
  }
  return out;
}

std::string describe(const RuntimeEvent& e)
{
  char t[32];
  std::snprintf(t, sizeof(t), "[%7.3f s] ", e.time_s);
  std::string out = t;
  switch (e.type)
  {
    case RuntimeEvent::Type::TASK_STARTED:
      return out + "task '" + e.task + "' started";
    case RuntimeEvent::Type::STRATEGY_SELECTED:
    {
      out += "attempt " + std::to_string(e.attempt_index + 1) + ": " + e.selection.strategy + " — ";
      for (const auto& a : e.selection.assessments)
        out += a.strategy +
               (a.feasible ? " t_est " + formatRounded(a.t_est_s, 3) + " s"
                           : " infeasible (" + a.limiting_joint + " " + formatRounded(a.effort_nm, 3) + " > " +
                                 formatRounded(a.limit_nm, 3) + " N·m)") +
               "; ";
      return out;
    }
    case RuntimeEvent::Type::SELECTION_FAILED:
      return out + "no strategy: " + e.selection.reason;
    case RuntimeEvent::Type::ATTEMPT_ENDED:
    {
      const auto& r = e.attempt.record;
      out += "attempt " + std::to_string(e.attempt_index + 1) + " ended: " + toStr(r.outcome);
      if (!r.ended_by.empty())
        out += " by " + r.ended_by;
      out += " (" + r.reason + "), " + formatRounded(r.duration_s, 3) + " s" +
             (r.setup_duration_s > 0.0 ? " after a " + formatRounded(r.setup_duration_s, 3) + " s approach and grasp"
                                       : std::string()) +
             ", " +
             (e.attempt.counted_decided ? (e.attempt.counted ? "counted" : "not counted") : "counted if repeated");
      return out;
    }
    case RuntimeEvent::Type::TASK_ENDED:
      return out + "task '" + e.task + "' " + (e.success ? "succeeded" : "failed: " + e.reason) + " after " +
             std::to_string(e.counted_attempts) + " counted attempt(s)";
    case RuntimeEvent::Type::PLUGIN_ERROR:
      return out + "plugin error: " + e.plugin + ": " + e.reason;
    case RuntimeEvent::Type::STOP_REQUESTED:
      return out + "stop requested: " + e.reason;
    case RuntimeEvent::Type::NODE_FAILED:
      return out + "node " + e.plugin + " failed: " + e.reason;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv)
{
  std::string scene_path = std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml";
  std::string tree_path = std::string(ABT_SOURCE_DIR) + "/trees/tasks/needle_valve_tighten_wrist.xml";
  std::string experience, task, scene_arg, tree_arg;
  long seed = -1, trials = 1;
  bool quiet = false, baseline = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << "sim_demo: " << a << " needs a value\n" << kUsage;
        std::exit(2);
      }
      return argv[++i];
    };
    try
    {
      if (a == "--scene")
        scene_arg = next();
      else if (a == "--tree")
        tree_arg = next();
      else if (a == "--task")
        task = next();
      else if (a == "--baseline")
        baseline = true;
      else if (a == "--experience")
        experience = next();
      else if (a == "--seed")
        seed = std::stol(next());
      else if (a == "--trials")
        trials = std::stol(next());
      else if (a == "--quiet")
        quiet = true;
      else if (a == "-h" || a == "--help")
      {
        std::cout << kUsage;
        return 0;
      }
      else
      {
        std::cerr << "sim_demo: unknown argument '" << a << "'\n" << kUsage;
        return 2;
      }
    }
    catch (const std::exception&)
    {
      std::cerr << "sim_demo: " << a << " needs a whole number\n";
      return 2;
    }
  }
  if (trials < 1 || seed < -1)
  {
    std::cerr << "sim_demo: --trials must be at least 1 and --seed not negative\n";
    return 2;
  }
  if (!task.empty() && !tree_arg.empty())
  {
    std::cerr << "sim_demo: --task and --tree exclude each other (a task names its own tree)\n";
    return 2;
  }
  if (baseline && task.empty())
  {
    std::cerr << "sim_demo: --baseline needs --task (it picks the task's baseline tree)\n";
    return 2;
  }
  if (!task.empty())
  {
    if (std::find(kTasks.begin(), kTasks.end(), task) == kTasks.end())
    {
      std::cerr << "sim_demo: unknown task '" << task << "'; expected one of:";
      for (const auto& t : kTasks)
        std::cerr << " " << t;
      std::cerr << "\n";
      return 2;
    }
    tree_path = std::string(ABT_SOURCE_DIR) + "/trees/tasks/" + task + (baseline ? "_baseline" : "_adaptive") + ".xml";
    scene_path = std::string(ABT_SOURCE_DIR) + "/config/scenes/" + task + ".yaml";
    for (const std::string* path : { &tree_path, &scene_path })
      if (!readable(*path) && !(path == &scene_path && !scene_arg.empty()))
      {
        std::cerr << "sim_demo: task " << task << " cannot run in this build: " << *path
                  << " does not exist (docs/tasks.md lists what each task needs)\n";
        return 2;
      }
  }
  if (!scene_arg.empty())
    scene_path = scene_arg;
  if (!tree_arg.empty())
    tree_path = tree_arg;

  sim::SceneConfig scene;
  std::shared_ptr<ExperienceStore> store;
  try
  {
    scene = sim::loadScene(scene_path);
    if (scene.valves.empty() && scene.estops.empty() && scene.items.empty())
      throw std::runtime_error(scene_path + ": the scene has no valve, e-stop or item to manipulate");
    store = std::make_shared<SqliteExperienceStore>(experience.empty() ? ":memory:" : experience);
  }
  catch (const std::exception& e)
  {
    std::cerr << "sim_demo: " << e.what() << "\n";
    return 2;
  }
  if (seed >= 0)
    scene.seed = uint64_t(seed);
  // The device the lockstep host measures (a valve's rotation, an e-stop's stroke): the scene's
  // first valve, else its first e-stop.
  const std::string device = !scene.valves.empty()   ? scene.valves.front().params.name
                             : !scene.estops.empty() ? scene.estops.front().params.name
                                                     : std::string();

#ifdef ADAPTIVE_BT_WITH_PLUGINS
  // Our plugins through pluginlib, as an integrator's would be.
  PluginLoader plugins;
  auto catalog = std::make_shared<PluginCatalog>();
  plugins.installInto(*catalog);
#else
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
#endif

  bool all_ok = true;
  for (long trial = 0; trial < trials; ++trial)
  {
    sim::SceneConfig trial_scene = scene;
    trial_scene.seed = scene.seed + uint64_t(trial);
    lockstep::LockstepHostOptions options;
    if (!device.empty())
      options.device = device;
    options.store = store;
    options.runtime.run = task.empty() ? "sim_demo" : "sim_demo " + task + (baseline ? " baseline" : " adaptive");
    options.runtime.device_instance = device.empty() ? "groceries" : device;
    options.runtime.seed = trial_scene.seed;
    options.runtime.trial_index = int(trial);
    if (!quiet)
      options.robot_report = [](const std::string& line) { std::cout << "   robot: " << line << "\n"; };
    lockstep::LockstepHost host(trial_scene, catalog, options);
    sim::Simulator& sim = host.simulator();
    std::cout << "== trial " << trial + 1 << " of " << trials << ": " << (task.empty() ? tree_path : task)
              << (baseline ? " (baseline)" : "") << ", seed " << trial_scene.seed << deviceSummary(sim)
              << " (unknown to the robot)\n";
    host.runtime().setEventSink(
        [quiet](const RuntimeEvent& e)
        {
          if (!quiet)
            std::cout << describe(e) << "\n";
        });
    Tree tree;
    try
    {
      // The generic robot actions (move the arm, open and close the gripper, stop the arm, is
      // grasping) that the tasks' setup and recovery subtrees use.
#ifdef ADAPTIVE_BT_WITH_PLUGINS
      plugins.loadNodeLibrary("adaptive_bt/RobotActionsLibrary", host.factory(), host.resources());
#else
      createShippedNodeLibrary("adaptive_bt/RobotActionsLibrary")
          ->registerNodes(host.factory(), "adaptive_bt/RobotActionsLibrary", host.resources());
#endif
      tree = host.loadTree(tree_path);
    }
    catch (const std::exception& e)
    {
      std::cerr << "sim_demo: " << e.what() << "\n";
      return 2;
    }

    const lockstep::LockstepHost::RunResult run = host.run(tree, 600.0);
    std::string tried, report_commands;
    int counted = 0;
    double ratio = 0.0;
    for (const auto& name : host.runtime().taskNames())
      if (const TaskReport* r = host.runtime().report(name))
      {
        if (!experience.empty())
          report_commands += "   report: build/bin/report " + experience + " --trial " + std::to_string(r->trial_id) +
                             " --out report_" + name + "_trial" + std::to_string(r->trial_id) + "\n";
        counted += r->counted_attempts;
        ratio = std::max(ratio, r->max_effort_ratio);
        for (const auto& a : r->attempts)
          tried += (tried.empty() ? "" : ", ") + a.record.strategy;
      }
    const bool ok = run.status == NodeStatus::SUCCESS;
    all_ok = all_ok && ok;
    std::cout << "-- "
              << (ok                                  ? "SUCCESS"
                  : run.status == NodeStatus::RUNNING ? "TIMED OUT"
                                                      : "FAILURE")
              << " in " << formatRounded(run.simulated_s, 4) << " s simulated ("
              << formatRounded(run.wall_s * 1000.0, 3) << " ms wall, "
              << formatRounded(run.simulated_s / std::max(run.wall_s, 1e-9), 3) << "x real time); attempts: " << tried
              << "; counted " << counted << "; largest effort / safe limit " << formatRounded(ratio, 3)
              << "; damage events " << sim.damageEvents() << deviceSummary(sim) << "\n"
              << report_commands;
  }
  return all_ok ? 0 : 1;
}
