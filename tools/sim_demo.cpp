// sim_demo: an adaptive task on the simulated robot, in lockstep (no ROS master needed).
//
//   sim_demo [--scene FILE] [--tree FILE] [--seed N] [--experience DB] [--trials N] [--quiet]
//
// The robot approaches the valve and grasps its hub head-on (the host does this setup once
// per trial), then the tree runs: one root tick per 2 ms control step of the simulator.
// Prints the adaptive runtime's events as they happen and a summary per trial. Exit status:
// 0 every trial succeeded, 1 a trial failed, 2 bad arguments or a file that does not load.

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/builtin_plugins.h"
#include "adaptive_bt/core/clock.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/lockstep/sim_resources.h"
#include "adaptive_bt/sim/scene.h"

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
      out += " (" + r.reason + "), " + formatRounded(r.duration_s, 3) + " s, " +
             (e.attempt.counted_decided ? (e.attempt.counted ? "counted" : "not counted") : "counted if repeated");
      return out;
    }
    case RuntimeEvent::Type::TASK_ENDED:
      return out + "task '" + e.task + "' " + (e.success ? "succeeded" : "failed: " + e.reason) + " after " +
             std::to_string(e.counted_attempts) + " counted attempt(s)";
  }
  return out;
}

bool graspHub(sim::Simulator& sim, const std::string& valve)
{
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = sim.armBaseWorld().inverse() * sim.valveSpec(valve).hub_world;
  const auto ik = sim.arm().inverseKinematics(target, sim.q());
  if (!ik.converged || !sim.startTrajectory({ { ik.q, 3.0 } }).empty())
    return false;
  sim.stepFor(3.2);
  sim.commandGripper(true, 10.0);
  sim.stepFor(0.8);
  return sim.graspKind() == sim::Simulator::GraspKind::VALVE_HEAD_ON;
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

  bool all_ok = true;
  for (long trial = 0; trial < trials; ++trial)
  {
    sim::SceneConfig trial_scene = scene;
    trial_scene.seed = scene.seed + uint64_t(trial);
    auto sim = std::make_shared<sim::Simulator>(trial_scene);
    std::cout << "== trial " << trial + 1 << " of " << trials << ": " << valve << ", "
              << formatRounded(sim->valve(valve).rotationToClosed(), 3)
              << " rad from closed (unknown to the robot), seed " << trial_scene.seed << "\n";
    if (!graspHub(*sim, valve))
    {
      std::cerr << "sim_demo: the arm could not reach and grasp the hub of " << valve << "\n";
      return 2;
    }

    auto resources = std::make_shared<ResourceRegistry>();
    resources->add<JointStateSource>(std::make_shared<lockstep::SimJointStateSource>(sim));
    resources->add<DeviceStateSource>(std::make_shared<lockstep::SimDeviceStateSource>(sim, valve));
    resources->add<ArmMotion>(std::make_shared<lockstep::SimArmMotion>(sim));
    resources->add<GripperControl>(std::make_shared<lockstep::SimGripper>(sim));
    resources->add<GripperControl>(std::make_shared<lockstep::SimGripper>(sim));
    auto catalog = std::make_shared<PluginCatalog>();
    addBuiltinPlugins(*catalog);
    AdaptiveRuntime runtime(resources, catalog, store);
    RuntimeOptions options;
    options.run = "sim_demo";
    options.device_instance = valve;
    options.seed = trial_scene.seed;
    options.trial_index = int(trial);
    runtime.setOptions(options);
    runtime.setEventSink(
        [quiet](const RuntimeEvent& e)
        {
          if (!quiet)
            std::cout << describe(e) << "\n";
        });
    NodeFactory factory;
    runtime.install(factory);
    factory.setClock(std::make_shared<lockstep::SimClock>(sim));
    Tree tree;
    try
    {
      tree = factory.createTreeFromFile(tree_path);
    }
    catch (const std::exception& e)
    {
      std::cerr << "sim_demo: " << e.what() << "\n";
      return 2;
    }

    const double start_s = sim->now();
    const auto wall_start = std::chrono::steady_clock::now();
    NodeStatus status = NodeStatus::RUNNING;
    const double limit_s = 600.0;
    while (status == NodeStatus::RUNNING && sim->now() - start_s < limit_s)
    {
      sim->step();
      status = tree.tickOnce();
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const double sim_s = sim->now() - start_s;
    std::string tried;
    int counted = 0;
    double ratio = 0.0;
    for (const auto& name : runtime.taskNames())
      if (const TaskReport* r = runtime.report(name))
      {
        counted += r->counted_attempts;
        ratio = std::max(ratio, r->max_effort_ratio);
        for (const auto& a : r->attempts)
          tried += (tried.empty() ? "" : ", ") + a.record.strategy;
      }
    const bool ok = status == NodeStatus::SUCCESS;
    all_ok = all_ok && ok;
    std::cout << "-- "
              << (ok                              ? "SUCCESS"
                  : status == NodeStatus::RUNNING ? "TIMED OUT"
                                                  : "FAILURE")
              << " in " << formatRounded(sim_s, 4) << " s simulated (" << formatRounded(wall_s * 1000.0, 3)
              << " ms wall, " << formatRounded(sim_s / std::max(wall_s, 1e-9), 3) << "x real time); attempts: " << tried
              << "; counted " << counted << "; largest effort / safe limit " << formatRounded(ratio, 3)
              << "; damage events " << sim->damageEvents() << "; valve seating torque reached "
              << formatRounded(sim->valve(valve).maxSeatingTorqueNm(), 3) << " N·m ("
              << (sim->valve(valve).isTight() ? "tight" : "not tight") << ")\n";
  }
  return all_ok ? 0 : 1;
}
