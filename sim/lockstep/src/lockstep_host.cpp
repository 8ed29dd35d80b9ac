#include "adaptive_bt/lockstep/lockstep_host.h"

#include <chrono>

#include "adaptive_bt/lockstep/reporting_device_perception.h"
#include "adaptive_bt/lockstep/reporting_motion_planner.h"
#include "adaptive_bt/lockstep/sim_arm_motion.h"
#include "adaptive_bt/lockstep/sim_base_motion.h"
#include "adaptive_bt/lockstep/sim_clock.h"
#include "adaptive_bt/lockstep/sim_device_perception.h"
#include "adaptive_bt/lockstep/sim_device_state_source.h"
#include "adaptive_bt/lockstep/sim_gripper.h"
#include "adaptive_bt/lockstep/sim_joint_state_source.h"
#include "adaptive_bt/lockstep/sim_motion_planner.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::lockstep
{
LockstepHost::LockstepHost(sim::SceneConfig scene, std::shared_ptr<const PluginCatalog> catalog,
                           LockstepHostOptions options)
    : sim_(std::make_shared<sim::Simulator>(std::move(scene))), resources_(std::make_shared<ResourceRegistry>())
{
  device_ = options.device;
  if (device_.empty())
  {
    if (!sim_->config().valves.empty())
      device_ = sim_->config().valves.front().params.name;
    else if (!sim_->config().estops.empty())
      device_ = sim_->config().estops.front().params.name;
  }
  resources_->add<JointStateSource>(std::make_shared<SimJointStateSource>(sim_));
  if (!device_.empty())
    resources_->add<DeviceStateSource>(std::make_shared<SimDeviceStateSource>(sim_, device_));
  resources_->add<ArmMotion>(std::make_shared<SimArmMotion>(sim_));
  resources_->add<GripperControl>(std::make_shared<SimGripper>(sim_));
  resources_->add<BaseMotion>(std::make_shared<SimBaseMotion>(sim_));
  std::shared_ptr<MotionPlanner> planner = std::make_shared<SimMotionPlanner>(sim_);
  resources_->add<EffortSnapshots>(std::make_shared<EffortSnapshots>());
  perception_ = std::make_shared<SimDevicePerception>(sim_);
  std::shared_ptr<DevicePerception> perception = perception_;
  if (options.robot_report)
  {
    planner = std::make_shared<ReportingMotionPlanner>(planner, options.robot_report);
    perception = std::make_shared<ReportingDevicePerception>(perception, options.robot_report);
  }
  resources_->add<MotionPlanner>(planner);
  resources_->add<DevicePerception>(perception);

  runtime_ = std::make_unique<AdaptiveRuntime>(resources_, std::move(catalog), std::move(options.store));
  runtime_->setOptions(options.runtime);
  factory_ = std::make_unique<NodeFactory>();
  factory_->setClock(std::make_shared<SimClock>(sim_));
  runtime_->install(*factory_);
}

LockstepHost::~LockstepHost() = default;

Tree LockstepHost::loadTree(const std::string& path)
{
  return factory_->createTreeFromFile(path);
}

NodeStatus LockstepHost::step(Tree& tree)
{
  sim_->step();
  perception_->update();
  return tree.tickOnce();
}

LockstepHost::RunResult LockstepHost::run(Tree& tree, double limit_s)
{
  RunResult result;
  const double start_s = sim_->now();
  const auto wall_start = std::chrono::steady_clock::now();
  result.status = NodeStatus::RUNNING;
  while (result.status == NodeStatus::RUNNING && sim_->now() - start_s < limit_s)
  {
    result.status = step(tree);
    ++result.ticks;
  }
  result.simulated_s = sim_->now() - start_s;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

bool LockstepHost::graspValveHubHeadOn(const std::string& valve, double move_time_s)
{
  const std::optional<Eigen::VectorXd> q = sim_->headOnGraspConfiguration(valve);
  if (!q || !sim_->startTrajectory({ { *q, move_time_s } }).empty())
    return false;
  // The arm arrives a little after the setpoint (servo lag); the gripper then takes ~0.8 s.
  sim_->stepFor(move_time_s + 0.2);
  sim_->commandGripper(true, 10.0);
  sim_->stepFor(0.8);
  return sim_->graspKind() == sim::Simulator::GraspKind::VALVE_HEAD_ON;
}

}  // namespace adaptive_bt::lockstep
