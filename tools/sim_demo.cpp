// sim_demo: an adaptive task on the simulated robot, in lockstep (no ROS master needed).
//
//   sim_demo [--scene FILE] [--tree FILE] [--seed N] [--experience DB] [--trials N] [--quiet]
//
// The tree runs from the scene's start, one root tick per 2 ms control step of the simulator:
// the strategy's setup finds the valve's handle with the wrist camera, plans the approach and
// the grasp, and grasps it, then twists. Prints what the robot perceived and planned
// ("robot:" lines), the adaptive runtime's events as they happen, and a summary per trial
// (--quiet: the summary only). Exit status:
// 0 every trial succeeded, 1 a trial failed, 2 bad arguments or a file that does not load.

#include <chrono>
#include <cstdio>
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
    "usage: sim_demo [--scene FILE] [--tree FILE] [--seed N] [--experience DB] [--trials N] [--quiet]\n"
    "Runs an adaptive task on the simulated Z1 in lockstep (default: tightening the needle valve\n"
    "with two head-on wrist strategies, trees/tasks/needle_valve_tighten_wrist.xml).\n";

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
  std::string experience;
  long seed = -1, trials = 1;
  bool quiet = false;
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
        scene_path = next();
      else if (a == "--tree")
        tree_path = next();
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

  sim::SceneConfig scene;
  std::shared_ptr<ExperienceStore> store;
  try
  {
    scene = sim::loadScene(scene_path);
    if (scene.valves.empty())
      throw std::runtime_error(scene_path + ": the demo needs a scene with a valve");
    store = std::make_shared<SqliteExperienceStore>(experience.empty() ? ":memory:" : experience);
  }
  catch (const std::exception& e)
  {
    std::cerr << "sim_demo: " << e.what() << "\n";
    return 2;
  }
  if (seed >= 0)
    scene.seed = uint64_t(seed);
  const std::string valve = scene.valves.front().params.name;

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
    options.device = valve;
    options.store = store;
    options.runtime.run = "sim_demo";
    options.runtime.device_instance = valve;
    options.runtime.seed = trial_scene.seed;
    options.runtime.trial_index = int(trial);
    if (!quiet)
      options.robot_report = [](const std::string& line) { std::cout << "   robot: " << line << "\n"; };
    lockstep::LockstepHost host(trial_scene, catalog, options);
    sim::Simulator& sim = host.simulator();
    std::cout << "== trial " << trial + 1 << " of " << trials << ": " << valve << ", "
              << formatRounded(sim.valve(valve).rotationToClosed(), 3)
              << " rad from closed (unknown to the robot), seed " << trial_scene.seed << "\n";
    host.runtime().setEventSink(
        [quiet](const RuntimeEvent& e)
        {
          if (!quiet)
            std::cout << describe(e) << "\n";
        });
    Tree tree;
    try
    {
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
              << "; damage events " << sim.damageEvents() << "; valve seating torque reached "
              << formatRounded(sim.valve(valve).maxSeatingTorqueNm(), 3) << " N·m ("
              << (sim.valve(valve).isTight() ? "tight" : "not tight") << ")\n"
              << report_commands;
  }
  return all_ok ? 0 : 1;
}
