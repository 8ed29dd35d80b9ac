// The generic robot actions (adaptive_bt/RobotActionsLibrary) on the lockstep robot, and a real
// adaptive task whose setup they make, run by the TaskExecutor as the ROS executor runs it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../common/robot_actions_executor.h"
#include "../common/valve_grasp_configuration.h"
#include "adaptive_bt/reports_failure_reason.h"
#include "adaptive_bt/executor/task_executor.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/lockstep/lockstep_host.h"
#include "adaptive_bt/robot_actions/robot_actions_library.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/sim/scene.h"

using namespace adaptive_bt;
using ::testing::HasSubstr;

namespace
{
sim::SceneConfig needleValve()
{
  return sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml");
}

std::shared_ptr<PluginCatalog> shippedCatalog()
{
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  return catalog;
}

/// A lockstep host with the robot actions registered from its resources.
struct ActionsHost
{
  lockstep::LockstepHost host;
  explicit ActionsHost(lockstep::LockstepHostOptions options = {})
      : host(needleValve(), shippedCatalog(), std::move(options))
  {
    std::shared_ptr<NodeLibrary> library = createShippedNodeLibrary("adaptive_bt/RobotActionsLibrary");
    library->registerNodes(host.factory(), "adaptive_bt/RobotActionsLibrary", host.resources());
    host.factory().addKeepAlive(library);
  }
  Tree load(const std::string& body)
  {
    return host.factory().createTreeFromText("<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body +
                                             "</BehaviorTree></root>");
  }
  std::string joints(const std::vector<double>& q)
  {
    std::string out;
    for (size_t i = 0; i < q.size(); ++i)
      out += (i ? ";" : "") + std::to_string(q[i]);
    return out;
  }
};

}  // namespace

TEST(RobotActions, ApproachAndGraspTheValveHub)
{
  ActionsHost h;
  const std::string grasp_q = abt_test::valveGraspConfiguration(h.host.simulator(), "needle_valve");
  ASSERT_FALSE(grasp_q.empty());
  Tree tree = h.load(R"(<Sequence><adaptive_bt.OpenGripper/><adaptive_bt.MoveArmToJoints positions=")" + grasp_q +
                     R"(" duration_s="3.0"/><adaptive_bt.CloseGripper max_effort_nm="10"/></Sequence>)");
  EXPECT_FALSE(h.host.resources().find<GripperControl>()->isGrasping());
  const auto run = h.host.run(tree, 10.0);
  EXPECT_EQ(run.status, NodeStatus::SUCCESS);
  EXPECT_EQ(h.host.simulator().graspKind(), sim::Simulator::GraspKind::VALVE_HEAD_ON);
  EXPECT_GT(run.simulated_s, 3.0);  // the move took its time, then the jaws closed
  EXPECT_LT(run.simulated_s, 5.0);
  EXPECT_EQ(h.host.simulator().damageEvents(), 0);
}

TEST(RobotActions, ClosingOnNothingFailsWhenAGraspIsExpected)
{
  ActionsHost h;
  Tree expecting = h.load(R"(<adaptive_bt.CloseGripper/>)");
  EXPECT_EQ(h.host.run(expecting, 5.0).status, NodeStatus::FAILURE);
  Tree not_expecting = h.load(R"(<Sequence><adaptive_bt.OpenGripper/><adaptive_bt.CloseGripper expect_grasp="false"/>
                                 <Inverter><adaptive_bt.IsGrasping/></Inverter></Sequence>)");
  EXPECT_EQ(h.host.run(not_expecting, 5.0).status, NodeStatus::SUCCESS);
}

TEST(RobotActions, HaltingAMoveStopsTheArm)
{
  ActionsHost h;
  std::vector<double> q(h.host.simulator().q().data(), h.host.simulator().q().data() + h.host.simulator().q().size());
  q[0] += 0.5;
  Tree tree = h.load(R"(<adaptive_bt.MoveArmToJoints positions=")" + h.joints(q) + R"(" duration_s="2.0"/>)");
  for (int i = 0; i < 100; ++i)
    ASSERT_EQ(h.host.step(tree), NodeStatus::RUNNING);
  ArmMotion& arm = *h.host.resources().find<ArmMotion>();
  ASSERT_EQ(arm.status().state, MotionStatus::State::RUNNING);
  tree.haltTree();
  EXPECT_EQ(arm.status().state, MotionStatus::State::CANCELED);
  const double joint1 = h.host.simulator().q()[0];
  h.host.simulator().stepFor(0.5);
  EXPECT_NEAR(h.host.simulator().q()[0], joint1, 0.02);  // it stays where it stopped
  EXPECT_LT(h.host.simulator().q()[0], q[0] - 0.2);
}

TEST(RobotActions, AMoveOfTheWrongLengthOrBeyondTheLimitsThrowsNamingTheNode)
{
  ActionsHost h;
  Tree short_move = h.load(R"(<adaptive_bt.MoveArmToJoints name="reach" positions="0;0"/>)");
  try
  {
    h.host.step(short_move);
    FAIL() << "a 2-value target was accepted for a 6-joint arm";
  }
  catch (const RuntimeError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("Main/reach"));
    EXPECT_THAT(e.what(), HasSubstr("'positions' has 2 values; the arm has 6 joints"));
  }
  Tree far = h.load(R"(<adaptive_bt.MoveArmToJoints positions="9;0;0;0;0;0"/>)");
  try
  {
    h.host.step(far);
    FAIL() << "a target beyond joint1's limit was accepted";
  }
  catch (const RuntimeError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("the arm refused the motion"));
  }
}

TEST(RobotActions, WalkTheBaseAndStopItByHalting)
{
  ActionsHost h;
  const double x0 = h.host.simulator().base().nominalPose().translation().x();
  Tree walk = h.load(R"(<adaptive_bt.WalkBaseTo x_m=")" + std::to_string(x0 + 0.1) + R"(" y_m="0"/>)");
  const auto run = h.host.run(walk, 20.0);
  EXPECT_EQ(run.status, NodeStatus::SUCCESS);
  EXPECT_NEAR(h.host.simulator().base().nominalPose().translation().x(), x0 + 0.1, 0.01);

  Tree far = h.load(R"(<adaptive_bt.WalkBaseTo x_m=")" + std::to_string(x0 + 2.0) + R"(" y_m="0"/>)");
  for (int i = 0; i < 200; ++i)
    h.host.step(far);
  far.haltTree();
  EXPECT_FALSE(h.host.simulator().base().isWalking());
}

TEST(RobotActions, ANodeWhoseInterfaceTheHostLacksFailsAtLoadNamingTheType)
{
  NodeFactory factory;
  ResourceRegistry only_an_arm;
  lockstep::LockstepHost host(needleValve(), shippedCatalog());
  only_an_arm.add<ArmMotion>(host.resources().getShared<ArmMotion>("test"));
  robot_actions::RobotActionsLibrary library;
  library.registerNodes(factory, "adaptive_bt/RobotActionsLibrary", only_an_arm);
  EXPECT_NO_THROW(factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><adaptive_bt.StopArm/></BehaviorTree></root>)"));
  try
  {
    factory.createTreeFromText(
        R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><adaptive_bt.WalkBaseTo x_m="1" y_m="0"/></BehaviorTree></root>)");
    FAIL() << "built a base action without a BaseMotion";
  }
  catch (const std::exception& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("node adaptive_bt.WalkBaseTo needs a resource of type adaptive_bt::BaseMotion"));
  }
}

TEST(RobotActions, TheSetupTreeTightensTheValveUnderTheTaskExecutor)
{
  // What the ROS executor runs in test/integration/executor_run_task.test, in lockstep.
  lockstep::LockstepHostOptions options;
  options.store = std::make_shared<SqliteExperienceStore>(":memory:");
  ActionsHost h(options);
  std::shared_ptr<AdaptiveRuntime> runtime(std::shared_ptr<void>(), &h.host.runtime());
  std::shared_ptr<NodeFactory> factory(std::shared_ptr<void>(), &h.host.factory());
  TreeDocument doc;
  doc.path = std::string(ABT_SOURCE_DIR) + "/trees/tasks/needle_valve_tighten_setup.xml";
  TaskExecutor executor(runtime, factory, doc);
  EXPECT_EQ(executor.mainTreeId(), "Tighten");
  const std::string grasp_q = abt_test::valveGraspConfiguration(h.host.simulator(), "needle_valve");
  const auto start = executor.start("", { "grasp_q=" + grasp_q });
  ASSERT_TRUE(start.accepted) << start.message;
  std::vector<GoalResult> ended;
  for (int step = 0; step < 200000 && ended.empty(); ++step)
  {
    h.host.simulator().step();
    executor.tick();
    ended = executor.takeEndedGoals();
  }
  ASSERT_EQ(ended.size(), 1u) << "no result after 400 s simulated";
  EXPECT_EQ(ended[0].state, GoalState::SUCCEEDED) << ended[0].exit_reason;
  ASSERT_EQ(ended[0].tasks.size(), 1u);
  EXPECT_GE(ended[0].tasks[0].counted_attempts, 1);
  EXPECT_EQ(h.host.simulator().damageEvents(), 0);
  EXPECT_TRUE(h.host.simulator().valve("needle_valve").isTight());
  EXPECT_EQ(options.store->counts().attempts, uint64_t(ended[0].tasks[0].attempts));
}

namespace
{
/// An arm whose every motion the hardware aborts, with its words (what RosArmMotion reports from
/// the arm action's error_string).
class AbortingArm : public ArmMotion
{
public:
  static constexpr const char* kWords = "joint1 reached its hard effort limit (30.1 of 30 N·m); the arm stopped";
  const std::vector<std::string>& jointNames() const override { return names_; }
  std::vector<double> currentPositions() const override { return { 0.0 }; }
  std::pair<double, double> jointLimits(size_t) const override { return { -1.0, 1.0 }; }
  std::string start(const std::vector<std::vector<double>>&, const std::vector<double>&) override
  {
    status_.state = MotionStatus::State::FAILED;
    status_.message = kWords;
    return "";
  }
  MotionStatus status() const override { return status_; }
  void cancel() override {}

private:
  std::vector<std::string> names_ { "joint1" };
  MotionStatus status_;
};

/// Ticks until the goal ends (at most 100 ticks; the fakes answer at once).
std::vector<GoalResult> runUntilEnded(abt_test::RobotActionsExecutor& x)
{
  for (int i = 0; i < 100; ++i)
  {
    x.executor->tick();
    auto ended = x.executor->takeEndedGoals();
    if (!ended.empty())
      return ended;
  }
  return {};
}
}  // namespace

TEST(RobotActions, AMoveTheHardwareAbortsEndsTheGoalWithTheHardwaresWords)
{
  auto resources = std::make_shared<ResourceRegistry>();
  resources->add<ArmMotion>(std::make_shared<AbortingArm>());
  abt_test::RobotActionsExecutor x(
      resources, R"(<Sequence name="approach"><adaptive_bt.MoveArmToJoints name="reach" positions="0.5"
                                  duration_s="1"/></Sequence>)");
  ASSERT_TRUE(x.executor->start("", {}).accepted);
  const auto ended = runUntilEnded(x);
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].state, GoalState::ABORTED);
  EXPECT_EQ(ended[0].exit_reason,
            "tree 'Main' returned FAILURE: node 'reach' (adaptive_bt.MoveArmToJoints) at Main/reach failed: "
            "the arm's motion failed: " +
                std::string(AbortingArm::kWords));
  const RuntimeEvent* failed = x.firstEvent("node_failed");
  ASSERT_NE(failed, nullptr) << "no node_failed event";
  EXPECT_EQ(failed->plugin, "node 'reach' (adaptive_bt.MoveArmToJoints) at Main/reach");
  EXPECT_EQ(failed->reason, "the arm's motion failed: " + std::string(AbortingArm::kWords));
}

TEST(RobotActions, AFailureTheTreeHandlesIsNotReported)
{
  // The Fallback takes the failed move: the goal succeeds and names no failure.
  auto resources = std::make_shared<ResourceRegistry>();
  resources->add<ArmMotion>(std::make_shared<AbortingArm>());
  abt_test::RobotActionsExecutor x(
      resources, R"(<Fallback><adaptive_bt.MoveArmToJoints name="reach" positions="0.5" duration_s="1"/>
                                  <AlwaysSuccess/></Fallback>)");
  ASSERT_TRUE(x.executor->start("", {}).accepted);
  const auto ended = runUntilEnded(x);
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].state, GoalState::SUCCEEDED);
  EXPECT_EQ(x.firstEvent("node_failed"), nullptr);
}

namespace
{
/// A gripper whose commands are refused (as RosGripperControl's while its action is not
/// connected) or, once sent, aborted by the hardware with its words.
class FailingGripper : public GripperControl
{
public:
  std::string refusal;
  std::string failure;
  std::string command(bool, double) override { return refusal; }
  std::string lastCommandFailure() const override { return failure; }
  bool isGrasping() const override { return false; }
  double position() const override { return 0.0; }
};
}  // namespace

TEST(RobotActions, AGripperCommandRefusedOrAbortedFailsTheNodeWithWhy)
{
  auto gripper = std::make_shared<FailingGripper>();
  auto resources = std::make_shared<ResourceRegistry>();
  resources->add<GripperControl>(gripper);
  gripper->refusal = "the gripper action /gripper/command is not connected (is the hardware nodelet running?)";
  {
    abt_test::RobotActionsExecutor x(resources, R"(<adaptive_bt.OpenGripper name="open"/>)");
    ASSERT_TRUE(x.executor->start("", {}).accepted);
    const auto ended = runUntilEnded(x);
    ASSERT_EQ(ended.size(), 1u);
    EXPECT_EQ(ended[0].state, GoalState::ABORTED);
    EXPECT_THAT(
        ended[0].exit_reason,
        HasSubstr("node 'open' (adaptive_bt.OpenGripper) at Main/open failed: the gripper refused the command: " +
                  gripper->refusal));
  }
  gripper->refusal.clear();
  gripper->failure = "the gripper action /gripper/command ended ABORTED: the hardware has a fault latched";
  abt_test::RobotActionsExecutor x(resources, R"(<adaptive_bt.CloseGripper name="close" expect_grasp="false"/>)");
  // The node itself says why.
  Tree tree = x.factory->createTree("Main");
  auto* close = dynamic_cast<ReportsFailureReason*>(tree.findNodes("close").at(0));
  ASSERT_NE(close, nullptr);
  NodeStatus status = NodeStatus::RUNNING;
  for (int i = 0; i < 10 && status == NodeStatus::RUNNING; ++i)
    status = tree.tickOnce();
  EXPECT_EQ(status, NodeStatus::FAILURE);
  EXPECT_EQ(close->failureReason(), gripper->failure);
}

namespace
{
/// An integrator's library as it was written before node libraries got resources.
class FactoryOnlyLibrary : public NodeLibrary
{
protected:
  void onRegisterNodes(NodeFactory& factory) override
  {
    factory.registerSimpleAction("old.Act", [](TreeNode&) { return NodeStatus::SUCCESS; });
  }
};

class HooklessLibrary : public NodeLibrary
{
};
}  // namespace

TEST(NodeLibraryResources, ALibraryWithTheOldHookStillRegistersWhenGivenResources)
{
  NodeFactory factory;
  ResourceRegistry resources;
  FactoryOnlyLibrary library;
  library.registerNodes(factory, "old/Library", resources);
  EXPECT_TRUE(factory.isRegistered("old.Act"));
  EXPECT_TRUE(library.isRegistered());
  try
  {
    library.registerNodes(factory, "old/Library");
    FAIL() << "registered twice";
  }
  catch (const LogicError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("node library 'old/Library' was already registered"));
  }
}

TEST(NodeLibraryResources, ALibraryOverridingNeitherHookFailsNamingItself)
{
  NodeFactory factory;
  HooklessLibrary library;
  try
  {
    library.registerNodes(factory, "my_pkg/Empty");
    FAIL() << "a library without nodes registered";
  }
  catch (const LogicError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("node library 'my_pkg/Empty' overrides neither"));
  }
  EXPECT_FALSE(library.isRegistered());
}
