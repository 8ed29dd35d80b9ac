#pragma once

#include <memory>
#include <string>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/experience/experience_store.h"
#include "adaptive_bt/plugin_catalog.h"
#include "adaptive_bt/resource_registry.h"
#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::lockstep
{
class SimDevicePerception;

struct LockstepHostOptions
{
  /// The device DeviceStateSource reports: "" picks the scene's first valve, else its first
  /// e-stop; a scene with neither gets no DeviceStateSource.
  std::string device;
  /// Where attempts are recorded; null records nothing.
  std::shared_ptr<ExperienceStore> store;
  /// Scope of the records and what the selector may see.
  RuntimeOptions runtime;
};

/// The simulator behind the robot interfaces, in one process and in lockstep (ARCHITECTURE §5):
/// it builds the simulator from a scene, the lockstep resources (SimJointStateSource,
/// SimDeviceStateSource, SimArmMotion, SimGripper, SimBaseMotion, SimDevicePerception,
/// SimMotionPlanner, an EffortSnapshots board), an adaptive
/// runtime over them, and a factory whose trees run on simulated time (SimClock). Each step()
/// advances the simulator by one control period (2 ms for the Z1) and gives the tree one root
/// tick (tickOnce()), so a run is deterministic for a scene and seed and needs no ROS master.
///
/// Plugins come from `catalog`: the shipped ones in-process (addShippedPlugins()) or through
/// pluginlib (PluginLoader::installInto()); the host never names a plugin class.
///
/// Threading: one thread builds and steps it.
class LockstepHost
{
public:
  LockstepHost(sim::SceneConfig scene, std::shared_ptr<const PluginCatalog> catalog, LockstepHostOptions options = {});
  ~LockstepHost();
  LockstepHost(const LockstepHost&) = delete;
  LockstepHost& operator=(const LockstepHost&) = delete;

  sim::Simulator& simulator() { return *sim_; }
  const std::shared_ptr<sim::Simulator>& sharedSimulator() const { return sim_; }
  /// Add resources of your own here before loading a tree (plugins take theirs at load).
  ResourceRegistry& resources() { return *resources_; }
  AdaptiveRuntime& runtime() { return *runtime_; }
  NodeFactory& factory() { return *factory_; }
  /// The device DeviceStateSource reports ("" when none).
  const std::string& device() const { return device_; }
  /// The DevicePerception resource (the wrist camera and the detectors).
  SimDevicePerception& perception() { return *perception_; }

  /// Loads a tree file with the runtime installed; throws LoadError as NodeFactory does.
  Tree loadTree(const std::string& path);

  /// One control period: the simulator steps, perception takes a requested image when its
  /// frame has come, then the tree gets one root tick (tickOnce()).
  NodeStatus step(Tree& tree);

  struct RunResult
  {
    NodeStatus status = NodeStatus::IDLE;  ///< RUNNING: the time limit was reached
    double simulated_s = 0.0;
    double wall_s = 0.0;
    uint64_t ticks = 0;
  };
  /// step() until the root is no longer RUNNING or `limit_s` of simulated time have passed.
  RunResult run(Tree& tree, double limit_s);

  /// Scripted set-up, until strategies approach devices by themselves: moves the tool to the
  /// hub of `valve` in `move_time_s` (inverse kinematics of the hub's position), closes the
  /// gripper and lets it settle. True when the gripper holds the hub head-on.
  bool graspValveHubHeadOn(const std::string& valve, double move_time_s = 3.0);

private:
  std::shared_ptr<sim::Simulator> sim_;
  std::shared_ptr<ResourceRegistry> resources_;
  std::shared_ptr<SimDevicePerception> perception_;
  std::string device_;
  std::unique_ptr<AdaptiveRuntime> runtime_;
  std::unique_ptr<NodeFactory> factory_;
};

}  // namespace adaptive_bt::lockstep
