#include "executor_host.h"

#include <std_msgs/Empty.h>

#include <algorithm>
#include <boost/make_shared.hpp>
#include <cctype>
#include <ctime>
#include <pluginlib/class_loader.hpp>
#include <stdexcept>

#include "adaptive_bt/EffortHeadroom.h"
#include "adaptive_bt/TaskStatus.h"
#include "adaptive_bt/TreeState.h"
#include "adaptive_bt/condition.h"
#include "adaptive_bt/executor/joined_names.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/nodelets/ros_device_perception.h"
#include "adaptive_bt/nodelets/ros_motion_planner.h"
#include "adaptive_bt/sim/arm_model.h"
#include "adaptive_bt/strategy.h"
#include "adaptive_bt/strategy_selector.h"
#include "adaptive_bt/task_state_estimator.h"
#include "resources/ros_arm_motion.h"
#include "resources/ros_base_motion.h"
#include "resources/ros_clock.h"
#include "resources/ros_gripper_control.h"
#include "resources/ros_joint_state_source.h"

namespace adaptive_bt::nodelets
{
namespace
{
/// Always loaded: the generic robot actions the setup, exit and recovery subtrees use.
const char* const kRobotActions = "adaptive_bt/RobotActionsLibrary";

/// The report folder's name: UTC time, tree and goal, in characters any file system takes.
std::string reportFolderName(const std::string& tree, uint64_t goal)
{
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::tm utc {};
  gmtime_r(&now, &utc);
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", &utc);
  std::string name = std::string(stamp) + "_" + (tree.empty() ? "tree" : tree) + "_goal" + std::to_string(goal);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.')
      c = '_';
  return name;
}

adaptive_bt::TaskProgress toMessage(const AdaptiveTaskProgress& p)
{
  adaptive_bt::TaskProgress m;
  m.task = p.task;
  m.started = p.started;
  m.running = p.running;
  m.attempt = p.attempt;
  m.counted_attempts = p.counted_attempts;
  m.strategy = p.strategy;
  m.parameter = p.parameter;
  m.explanation = p.explanation;
  m.ended_attempt = p.ended_attempt;
  m.ended_outcome = p.ended_outcome;
  m.ended_by = p.ended_by;
  m.end_reason = p.end_reason;
  m.stop_reason = p.stop_reason;
  return m;
}
}  // namespace

ExecutorHost::ExecutorHost(ros::NodeHandle node_handle, ros::NodeHandle private_handle, std::string name)
    : nh_(std::move(node_handle)), pnh_(std::move(private_handle)), name_(std::move(name))
{
}

ExecutorHost::~ExecutorHost()
{
  if (!executor_)
    return;
  // No recovery can run once the callbacks stop: halt now (the actions cancel their motions)
  // and tell the clients.
  executor_->haltNow("the executor is shutting down", true);
  for (const GoalResult& r : executor_->takeEndedGoals())
    sendResult(r);
}

void ExecutorHost::start()
{
  params_ = readExecutorParameters(pnh_);
  createResources();
  createProviders();

  catalog_ = std::make_shared<PluginCatalog>();
  plugin_loader_ = std::make_unique<PluginLoader>();
  plugin_loader_->installInto(*catalog_);
  std::shared_ptr<ExperienceStore> store;
  try
  {
    store = std::make_shared<SqliteExperienceStore>(params_.experience);
  }
  catch (const std::exception& ex)
  {
    throw std::runtime_error("parameter ~experience: " + std::string(ex.what()));
  }
  runtime_ = std::make_shared<AdaptiveRuntime>(resources_, catalog_, store);
  runtime_->setOptions(params_.runtime);
  factory_ = std::make_shared<NodeFactory>();
  factory_->setClock(std::make_shared<RosClock>());
  runtime_->install(*factory_);
  loadPlugins();

  TreeDocument document;
  document.path = params_.tree;
  try
  {
    executor_ = std::make_unique<TaskExecutor>(runtime_, factory_, document, resources_);
  }
  catch (const std::exception& ex)
  {
    throw std::runtime_error("parameter ~tree: the tree does not load: " + std::string(ex.what()));
  }
  executor_->setEventListener([this](const RuntimeEvent& e) { publishEvent(e); });
  // The report is read back from the store on a connection of its own: an in-memory store has
  // none to offer (and could not be rebuilt from afterwards).
  if (params_.report_dir.empty())
    ROS_INFO("executor '%s': ~report_dir is empty: no reports are written", name_.c_str());
  else if (params_.experience == ":memory:")
    ROS_WARN(
        "executor '%s': no reports are written: ~experience is :memory:, and a report is read from the "
        "experience store; set ~experience to a file",
        name_.c_str());
  else
    reports_ = std::make_unique<ReportWorker>(name_);
  advertise();
  ROS_INFO("executor '%s': %s loaded (trees %s; main %s); ticking on %s, at least %.0f Hz", name_.c_str(),
           params_.tree.c_str(), joinedNames(executor_->treeIds()).c_str(),
           executor_->mainTreeId().empty() ? "(none)" : executor_->mainTreeId().c_str(),
           nh_.resolveName(params_.joint_states_topic).c_str(), params_.min_tick_rate_hz);
}

void ExecutorHost::createResources()
{
  resources_ = std::make_shared<ResourceRegistry>();
  joint_states_ = std::make_shared<RosJointStateSource>();
  // The arm's joints and position limits are the Z1's (its URDF numbers, sim::ArmModel::z1()),
  // which the simulated and the real arm share.
  std::vector<RosArmMotion::Joint> joints;
  const sim::ArmModel z1 = sim::ArmModel::z1();
  for (const auto& j : z1.joints())
    joints.push_back({ j.name, j.lower_rad, j.upper_rad });
  arm_ = std::make_shared<RosArmMotion>(nh_, params_.arm_action, std::move(joints), joint_states_,
                                        params_.direct_stop ? params_.arm_stop_topic : std::string());
  gripper_ = std::make_shared<RosGripperControl>(nh_, params_.gripper_action, params_.gripper_joint, joint_states_);
  base_ = std::make_shared<RosBaseMotion>(nh_, params_.base_action);
  resources_->add<JointStateSource>(joint_states_);
  resources_->add<ArmMotion>(arm_);
  resources_->add<GripperControl>(gripper_);
  resources_->add<BaseMotion>(base_);
  resources_->add<EffortSnapshots>(std::make_shared<EffortSnapshots>());
  // Perception and planning: the nodelets' clients. Their actionlib clients are created only
  // once ROS time is valid (connect(), from the readiness timer, or a strategy's first request).
  if (!params_.perception_action.empty())
  {
    perception_ = std::make_shared<RosDevicePerception>(nh_, params_.perception_action);
    resources_->add<DevicePerception>(perception_);
  }
  if (!params_.planning_action.empty())
  {
    planner_ = std::make_shared<RosMotionPlanner>(nh_, params_.planning_action);
    resources_->add<MotionPlanner>(planner_);
  }
}

void ExecutorHost::createProviders()
{
  if (params_.resource_providers.empty())
    return;
  try
  {
    provider_loader_ =
        std::make_unique<pluginlib::ClassLoader<ResourceProvider>>("adaptive_bt", "adaptive_bt::ResourceProvider");
  }
  catch (const std::exception& ex)
  {
    throw std::runtime_error("parameter ~resource_providers: cannot look up resource providers: " +
                             std::string(ex.what()));
  }
  for (size_t i = 0; i < params_.resource_providers.size(); ++i)
  {
    const ProviderSpec& spec = params_.resource_providers[i];
    const std::string where = "parameter ~resource_providers[" + std::to_string(i) + "]";
    std::shared_ptr<ResourceProvider> provider;
    try
    {
      provider = provider_loader_->createSharedInstance(spec.type);
    }
    catch (const std::exception& ex)
    {
      throw std::runtime_error(where + ": unknown resource provider '" + spec.type + "' (" + ex.what() +
                               "); declared: " + joinedNames(provider_loader_->getDeclaredClasses()));
    }
    ros::NodeHandle private_handle(pnh_, spec.name);
    try
    {
      provider->provide(spec.name, spec.type, nh_, private_handle, *resources_);
    }
    catch (const std::exception& ex)
    {
      throw std::runtime_error(where + ": " + provider->describe() + " failed: " + ex.what());
    }
    providers_.push_back(provider);
  }
}

void ExecutorHost::loadPlugins()
{
  std::vector<std::string> names = { kRobotActions };
  for (const auto& p : params_.plugins)
    if (std::find(names.begin(), names.end(), p) == names.end())
      names.push_back(p);
  const std::vector<std::string> node_libraries = plugin_loader_->declaredNodeLibraries();
  const auto declared = [](const std::vector<std::string>& list, const std::string& name)
  { return std::find(list.begin(), list.end(), name) != list.end(); };
  const std::vector<std::string> strategies = catalog_->names<Strategy>("adaptive_bt::Strategy");
  const std::vector<std::string> conditions = catalog_->names<Condition>("adaptive_bt::Condition");
  const std::vector<std::string> selectors = catalog_->names<StrategySelector>("adaptive_bt::StrategySelector");
  const std::vector<std::string> estimators = catalog_->names<TaskStateEstimator>("adaptive_bt::TaskStateEstimator");
  for (const std::string& name : names)
  {
    auto index = std::find(params_.plugins.begin(), params_.plugins.end(), name);
    const std::string where = index == params_.plugins.end()
                                  ? std::string("the built-in node library ") + kRobotActions
                                  : "parameter ~plugins[" + std::to_string(index - params_.plugins.begin()) + "]";
    try
    {
      // An adaptive plugin is created by the trees through the catalog; one instance is made
      // now so that a library that does not load fails at start, not at the first goal.
      if (declared(node_libraries, name))
        plugin_loader_->loadNodeLibrary(name, *factory_, *resources_);
      else if (declared(strategies, name))
        catalog_->create<Strategy>(name, "adaptive_bt::Strategy");
      else if (declared(conditions, name))
        catalog_->create<Condition>(name, "adaptive_bt::Condition");
      else if (declared(selectors, name))
        catalog_->create<StrategySelector>(name, "adaptive_bt::StrategySelector");
      else if (declared(estimators, name))
        catalog_->create<TaskStateEstimator>(name, "adaptive_bt::TaskStateEstimator");
      else
        throw std::runtime_error(
            "unknown plugin '" + name + "'; declared node libraries: " + joinedNames(node_libraries) +
            "; strategies: " + joinedNames(strategies) + "; conditions: " + joinedNames(conditions) +
            "; selectors: " + joinedNames(selectors) + "; estimators: " + joinedNames(estimators) +
            " (is its package on ROS_PACKAGE_PATH and its devel space on CMAKE_PREFIX_PATH?)");
    }
    catch (const std::exception& ex)
    {
      throw std::runtime_error(where + ": " + ex.what());
    }
  }
}

void ExecutorHost::advertise()
{
  // Every message is published as a shared pointer and never touched again: zero copy for a
  // subscriber in the same manager.
  heartbeat_pub_ = nh_.advertise<std_msgs::Empty>(params_.heartbeat_topic, 1);
  status_pub_ = pnh_.advertise<adaptive_bt::TaskStatus>("status", 20);
  tree_state_pub_ = pnh_.advertise<adaptive_bt::TreeState>("tree_state", 20, true);
  events_.advertise(pnh_, "events", 100);
  // A small queue: when ticks fall behind, the newest reading is what counts.
  joint_state_sub_ = nh_.subscribe(params_.joint_states_topic, 2, &ExecutorHost::jointStateCb, this,
                                   ros::TransportHints().tcpNoDelay());
  fault_sub_ = nh_.subscribe(params_.fault_topic, 10, &ExecutorHost::faultCb, this);
  server_ = std::make_unique<Server>(
      pnh_, "run_task", [this](Server::GoalHandle gh) { goalCb(gh); }, [this](Server::GoalHandle gh) { cancelCb(gh); },
      false);
  last_tick_ = std::chrono::steady_clock::now();
  // Steady timers: they keep ticking (and the heartbeat beating) when /clock stands still.
  tick_timer_ = nh_.createSteadyTimer(
      ros::WallDuration(1.0 / params_.min_tick_rate_hz),
      [this](const ros::SteadyTimerEvent&)
      {
        // Half a period: the timer's own jitter must not skip a tick, or two periods could pass
        // without one (the timer fires once a period; a tick less than half a period ago, on a
        // joint state, makes this one unnecessary).
        const double since_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_tick_).count();
        if (since_s >= 0.5 / params_.min_tick_rate_hz)
          tick();
      });
  heartbeat_timer_ =
      nh_.createSteadyTimer(ros::WallDuration(1.0 / params_.heartbeat_rate_hz), [this](const ros::SteadyTimerEvent&)
                            { heartbeat_pub_.publish(boost::make_shared<std_msgs::Empty>()); });
  status_timer_ = nh_.createSteadyTimer(ros::WallDuration(1.0 / params_.status_rate_hz),
                                        [this](const ros::SteadyTimerEvent&)
                                        {
                                          if (executor_->activeGoal())
                                            publishStatus();
                                        });
  readiness_timer_ =
      nh_.createSteadyTimer(ros::WallDuration(0.05), [this](const ros::SteadyTimerEvent&) { readinessCb(); });
}

//----------------------------------------------------------------------------------- inputs

void ExecutorHost::readinessCb()
{
  // The action clients wait for a valid ROS time when they are created: only now, from a steady
  // timer, once /clock has come (see RosArmMotion).
  std::vector<std::string> missing;
  const bool clients = arm_->connect() & gripper_->connect() & base_->connect();
  if (!clients)
    missing.push_back("a valid ROS time (/clock, with /use_sim_time)");
  if (!arm_->isServerConnected())
    missing.push_back(arm_->actionName());
  if (!gripper_->isServerConnected())
    missing.push_back(gripper_->actionName());
  if (!base_->isServerConnected())
    missing.push_back(base_->actionName());
  if (!joint_states_->message())
    missing.push_back("a joint state on " + nh_.resolveName(params_.joint_states_topic));
  // Perception and planning are connected here too, but waited for only when asked: a tree
  // without them needs no nodelet; one that asks too early gets a "not connected" failure.
  if (perception_ && (!perception_->connect() || !perception_->isServerConnected()) &&
      params_.wait_for_perception_planning)
    missing.push_back(perception_->actionName());
  if (planner_ && (!planner_->connect() || !planner_->isServerConnected()) && params_.wait_for_perception_planning)
    missing.push_back(planner_->actionName());
  if (missing.empty())
  {
    server_->start();
    server_started_ = true;
    readiness_timer_.stop();
    const auto connection = [](const auto& client)
    {
      return !client ? std::string("none")
                     : client->actionName() + (client->isServerConnected() ? "" : " (not connected yet)");
    };
    ROS_INFO("executor '%s': ready; goals on %s; perception %s, planning %s", name_.c_str(),
             pnh_.resolveName("run_task").c_str(), connection(perception_).c_str(), connection(planner_).c_str());
    return;
  }
  const ros::SteadyTime now = ros::SteadyTime::now();
  if ((now - last_not_ready_log_).toSec() > 5.0)
  {
    last_not_ready_log_ = now;
    ROS_WARN("executor '%s': waiting for %s before taking goals", name_.c_str(), joinedNames(missing).c_str());
  }
}

void ExecutorHost::jointStateCb(const sensor_msgs::JointState::ConstPtr& message)
{
  joint_states_->update(message);
  tick();
}

void ExecutorHost::faultCb(const adaptive_bt::HardwareFault::ConstPtr& fault)
{
  if (!fault->active)
  {
    if (fault_)
      ROS_INFO("executor '%s': the hardware fault cleared; goals are taken again", name_.c_str());
    fault_.reset();
    return;
  }
  fault_ = *fault;
  if (executor_->activeGoal() || executor_->pendingGoal())
  {
    ROS_ERROR("executor '%s': hardware fault: %s; the goal is aborted", name_.c_str(), fault->message.c_str());
    executor_->haltNow("hardware fault: " + fault->message, true);
  }
  publishChanges();
}

void ExecutorHost::tick()
{
  last_tick_ = std::chrono::steady_clock::now();
  executor_->tick();
  publishChanges();
}

void ExecutorHost::goalCb(Server::GoalHandle gh)
{
  const auto goal = gh.getGoal();
  adaptive_bt::RunTaskResult refusal;
  refusal.tree = goal->tree;
  if (fault_)
  {
    refusal.exit_reason = "the hardware has a fault latched (" + nh_.resolveName(params_.fault_topic) +
                          "): " + fault_->message + "; clear it with the hardware's ~reset service";
    gh.setRejected(refusal, refusal.exit_reason);
    return;
  }
  const TaskExecutor::StartResult r = executor_->start(goal->tree, goal->params);
  if (!r.accepted)
  {
    refusal.exit_reason = r.message;
    ROS_WARN("executor '%s': goal rejected: %s", name_.c_str(), r.message.c_str());
    gh.setRejected(refusal, r.message);
    return;
  }
  gh.setAccepted();
  goals_[r.goal] = gh;
  ROS_INFO("executor '%s': goal %s accepted: tree %s", name_.c_str(), gh.getGoalID().id.c_str(),
           executor_->activeTreeId().c_str());
  publishChanges();
}

void ExecutorHost::cancelCb(Server::GoalHandle gh)
{
  for (const auto& [id, handle] : goals_)
    if (handle == gh)
    {
      executor_->cancel(id, "cancelled by the RunTask client");
      break;
    }
  // Ticked now, not at the next joint state: the running strategy is halted (the arm's motion
  // cancelled, the direct stop sent) in this callback, and the recovery starts.
  tick();
}

//---------------------------------------------------------------------------------- outputs

std::string ExecutorHost::goalIdOf(uint64_t goal) const
{
  auto it = goals_.find(goal);
  return it == goals_.end() ? std::string() : it->second.getGoalID().id;
}

void ExecutorHost::publishChanges()
{
  for (const GoalResult& r : executor_->takeEndedGoals())
    sendResult(r);
  const std::optional<uint64_t> active = executor_->activeGoal();
  if (executor_->progressRevision() != published_progress_)
  {
    published_progress_ = executor_->progressRevision();
    if (active)
    {
      auto it = goals_.find(*active);
      if (it != goals_.end())
      {
        adaptive_bt::RunTaskFeedback feedback;
        for (const AdaptiveTaskProgress& p : executor_->progress())
          feedback.tasks.push_back(toMessage(p));
        it->second.publishFeedback(feedback);
      }
      publishStatus();
    }
  }
  if (executor_->treeStateRevision() != published_tree_state_)
  {
    published_tree_state_ = executor_->treeStateRevision();
    adaptive_bt::TreeStatePtr msg(new adaptive_bt::TreeState);
    msg->stamp = ros::Time::now();
    msg->tree = executor_->activeTreeId();
    msg->goal_id = active ? goalIdOf(*active) : std::string();
    for (const auto& node : executor_->treeState())
    {
      msg->paths.push_back(node.path);
      msg->statuses.push_back(uint8_t(node.status));
    }
    tree_state_pub_.publish(msg);
  }
}

void ExecutorHost::publishStatus()
{
  const std::optional<uint64_t> active = executor_->activeGoal();
  const std::string goal_id = active ? goalIdOf(*active) : std::string();
  for (const AdaptiveTaskProgress& p : executor_->progress())
  {
    adaptive_bt::TaskStatusPtr msg(new adaptive_bt::TaskStatus);
    msg->stamp = ros::Time::now();
    msg->goal_id = goal_id;
    msg->tree = executor_->activeTreeId();
    msg->progress = toMessage(p);
    for (const JointHeadroom& h : runtime_->headroom(p.task))
    {
      adaptive_bt::EffortHeadroom j;
      j.joint = h.joint;
      j.effort_nm = h.effort_nm;
      j.limit_nm = h.limit_nm;
      j.headroom_nm = h.headroom_nm;
      j.ratio = h.ratio;
      msg->headroom.push_back(j);
    }
    status_pub_.publish(msg);
  }
}

void ExecutorHost::publishEvent(const RuntimeEvent& e)
{
  RuntimeEventPublisher::Fields f;
  if (const std::optional<uint64_t> active = executor_ ? executor_->activeGoal() : std::nullopt)
    f.goal_id = goalIdOf(*active);
  f.type = toStr(e.type);
  f.task = e.task;
  f.time_s = e.time_s;
  f.attempt = e.attempt_index;
  f.counted_attempts = e.counted_attempts;
  f.plugin = e.plugin;
  f.success = e.success;
  f.reason = e.reason;
  switch (e.type)
  {
    case RuntimeEvent::Type::STRATEGY_SELECTED:
    case RuntimeEvent::Type::SELECTION_FAILED:
      f.strategy = e.selection.strategy;
      f.parameter = e.selection.parameter;
      f.reason = e.selection.reason;
      break;
    case RuntimeEvent::Type::ATTEMPT_ENDED:
      f.strategy = e.attempt.record.strategy;
      f.parameter = e.attempt.record.parameter;
      f.outcome = toStr(e.attempt.record.outcome);
      f.ended_by = e.attempt.record.ended_by;
      f.reason = e.attempt.record.reason;
      break;
    default:
      break;
  }
  f.json = e.toJson();
  events_.publish(f);
}

void ExecutorHost::sendResult(const GoalResult& r)
{
  auto it = goals_.find(r.goal);
  if (it == goals_.end())
    return;
  adaptive_bt::RunTaskResult result;
  result.success = r.success;
  result.exit_reason = r.exit_reason;
  result.tree = r.tree_id;
  for (const AdaptiveTaskOutcome& t : r.tasks)
  {
    adaptive_bt::TaskOutcome o;
    o.task = t.task;
    o.success = t.success;
    o.stopped = t.stopped;
    o.counted_attempts = t.counted_attempts;
    o.attempts = t.attempts;
    o.exit_reason = t.exit_reason;
    result.tasks.push_back(o);
  }
  result.plugin_errors = r.plugin_errors;
  Server::GoalHandle& gh = it->second;
  result.report_dir = startReport(r, gh.getGoalID().id);
  // The feedback as the goal ended (its last attempt's end), before the result: once the
  // result is sent the client takes no more feedback.
  if (!r.progress.empty())
  {
    adaptive_bt::RunTaskFeedback feedback;
    for (const AdaptiveTaskProgress& p : r.progress)
      feedback.tasks.push_back(toMessage(p));
    gh.publishFeedback(feedback);
  }
  ROS_INFO("executor '%s': goal %s %s%s%s%s%s", name_.c_str(), gh.getGoalID().id.c_str(), toStr(r.state),
           r.exit_reason.empty() ? "" : ": ", r.exit_reason.c_str(),
           result.report_dir.empty() ? "" : "; its report: ", result.report_dir.c_str());
  switch (r.state)
  {
    case GoalState::SUCCEEDED:
      gh.setSucceeded(result);
      break;
    case GoalState::PREEMPTED:
      gh.setCanceled(result, r.exit_reason);
      break;
    default:
      gh.setAborted(result, r.exit_reason);
      break;
  }
  goals_.erase(it);
}

std::string ExecutorHost::startReport(const GoalResult& r, const std::string& goal_id)
{
  if (!reports_)
    return {};
  report::RunReportRequest request;
  request.db_path = params_.experience;
  for (const AdaptiveTaskOutcome& t : r.tasks)
    if (t.trial_id > 0)
      request.trial_ids.push_back(t.trial_id);
  request.out_dir = params_.report_dir + "/" + reportFolderName(r.tree_id, r.goal);
  request.title = "Tree " + r.tree_id + ": " + toStr(r.state) + " (executor " + name_ + ", goal " + goal_id + ")";
  reports_->enqueue(request);
  return request.out_dir;
}

}  // namespace adaptive_bt::nodelets
