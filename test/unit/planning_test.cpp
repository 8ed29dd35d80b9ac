// Motion planning (ROS-free): the Z1's collision model, OMPL joint-space planning, Cartesian
// paths, timing, determinism and cancellation.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "adaptive_bt/motion_requests.h"
#include "adaptive_bt/planning/collision_checker.h"
#include "adaptive_bt/planning/joint_space_planner.h"
#include "adaptive_bt/planning/planning_engine.h"
#include "adaptive_bt/planning/robot_geometry.h"
#include "adaptive_bt/planning/scene_geometry.h"
#include "adaptive_bt/sim/scene.h"

using namespace adaptive_bt;
using namespace adaptive_bt::planning;

namespace
{
const Eigen::VectorXd kForward = (Eigen::VectorXd(6) << 0, 1.5, -1.0, -0.54, 0, 0).finished();

sim::SceneConfig scene(const std::string& name)
{
  return sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/" + name + ".yaml");
}

Eigen::Isometry3d armBaseWorld(const sim::SceneConfig& s)
{
  return s.base_pose * Eigen::Translation3d(s.base.arm_mount_m);
}

std::shared_ptr<CollisionChecker> checkerFor(const sim::SceneConfig& s)
{
  auto checker = std::make_shared<CollisionChecker>(s.arm, z1OnQuadrupedGeometry(s.base.arm_mount_m), sceneObjects(s));
  checker->setArmBaseWorld(armBaseWorld(s));
  return checker;
}

/// The needle valve's device frame in the arm's base frame, as perception reports it: +z along
/// the scene's axis (towards the robot), +x along the handle at angle 0 (world +z here).
Eigen::Isometry3d needleValveFrame(const sim::SceneConfig& s)
{
  const auto& v = s.valves.front();
  Eigen::Matrix3d r;
  r.col(2) = v.axis_world.normalized();
  r.col(0) = Eigen::Vector3d::UnitZ();
  r.col(1) = r.col(2).cross(r.col(0));
  Eigen::Isometry3d world = Eigen::Isometry3d::Identity();
  world.linear() = r;
  world.translation() = v.hub_world;
  return armBaseWorld(s).inverse() * world;
}

/// Every configuration of a plan, and the straight segments between them at 1 mm, checked
/// against the model and the joint limits; "" when all hold.
std::string checkPlan(const MotionPlan& plan, const Eigen::VectorXd& start, const CollisionChecker& checker,
                      const std::string& allowed_contact = {})
{
  const auto& joints = checker.arm().joints();
  Eigen::VectorXd prev = start;
  double t_prev = 0.0;
  for (size_t k = 0; k < plan.positions.size(); ++k)
  {
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(plan.positions[k].data(), 6);
    const double dt = plan.times_from_start_s[k] - t_prev;
    if (!(dt > 0.0))
      return "times do not increase at waypoint " + std::to_string(k);
    const double step = 0.0005;  // rad: about 1 mm at the tool
    const int n = std::max(1, int(std::ceil((q - prev).norm() / step)));
    for (int s = 0; s <= n; ++s)
    {
      const Eigen::VectorXd qs = prev + (q - prev) * (double(s) / n);
      for (size_t i = 0; i < 6; ++i)
        if (qs[Eigen::Index(i)] < joints[i].lower_rad || qs[Eigen::Index(i)] > joints[i].upper_rad)
          return "waypoint " + std::to_string(k) + ": " + joints[i].name + " outside its limits";
      if (checker.collide(qs, allowed_contact))
        return "segment to waypoint " + std::to_string(k) +
               " collides: " + checker.describeContact(qs, allowed_contact);
    }
    for (size_t i = 0; i < 6; ++i)
      if (std::fabs(q[Eigen::Index(i)] - prev[Eigen::Index(i)]) / dt > joints[i].velocity_limit_rad_s * (1 + 1e-9))
        return "waypoint " + std::to_string(k) + ": " + joints[i].name + " above its velocity limit";
    prev = q;
    t_prev = plan.times_from_start_s[k];
  }
  return "";
}

Eigen::VectorXd lastQ(const MotionPlan& plan)
{
  return Eigen::Map<const Eigen::VectorXd>(plan.positions.back().data(), 6);
}

/// The approach of the benchmark: from "forward" to 10 cm in front of the needle valve's handle.
MotionPlanRequest approachRequest(const sim::SceneConfig& s)
{
  return motion_requests::toToolPose(
      motion_requests::preGraspPose(motion_requests::headOnGraspPose(needleValveFrame(s), 0.0), 0.10));
}

/// A vertical plate beside the arm's "forward" pose (arm base frame: x 0.30–0.60, y −0.15,
/// z 0.30–0.50), so that swinging joint 1 to −0.7 rad sweeps the forearm into it.
sim::SceneConfig withPlate(sim::SceneConfig s)
{
  sim::ObstacleSpec plate;
  plate.name = "plate";
  plate.shape = sim::ObstacleSpec::Shape::BOX;
  plate.size_m = { 0.30, 0.01, 0.20 };
  plate.pose_world =
      Eigen::Translation3d(armBaseWorld(s) * Eigen::Vector3d(0.45, -0.15, 0.40)) * Eigen::Quaterniond::Identity();
  s.obstacles.push_back(plate);
  return s;
}

MotionPlanRequest pastThePlate()
{
  MotionPlanRequest r;
  r.kind = MotionPlanRequest::Kind::TO_JOINTS;
  r.goal_q = { -0.7, 1.5, -1.0, -0.54, 0, 0 };
  return r;
}

std::string digest(const MotionPlan& plan)
{
  std::ostringstream s;
  s.precision(17);
  for (const auto& q : plan.positions)
    for (double v : q)
      s << v << ' ';
  s << "| " << plan.iterations;
  return s.str();
}

}  // namespace

//------------------------------------------------------------------------------ collision model

TEST(CollisionModel, TheForwardPoseIsFreeAndSoIsTheFoldedPose)
{
  const auto s = scene("needle_valve");
  auto checker = checkerFor(s);
  EXPECT_FALSE(checker->collide(kForward)) << checker->describeContact(kForward);
  const Eigen::VectorXd folded = Eigen::VectorXd::Zero(6);
  EXPECT_FALSE(checker->collide(folded)) << checker->describeContact(folded);
}

TEST(CollisionModel, TheToolInsideTheWallCollidesWithTheWall)
{
  const auto s = scene("needle_valve");
  auto checker = checkerFor(s);
  // The tool 5 cm into the wall (its face at world x = 0.921), beside the valve.
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = armBaseWorld(s).inverse() * Eigen::Vector3d(0.95, 0.2, 0.95);
  const auto ik = s.arm.inverseKinematics(target, kForward);
  ASSERT_TRUE(ik.converged);
  EXPECT_TRUE(checker->collide(ik.q));
  EXPECT_NE(checker->describeContact(ik.q).find("touches wall"), std::string::npos) << checker->describeContact(ik.q);
}

TEST(CollisionModel, TheGraspedHandleMayTouchOnlyTheGripperItIsAllowedFor)
{
  const auto s = scene("needle_valve");
  auto checker = checkerFor(s);
  const auto grasp = motion_requests::headOnGraspPose(needleValveFrame(s), 0.0);
  const auto ik = s.arm.inverseKinematics(grasp, kForward);
  ASSERT_TRUE(ik.converged);
  // The gripper's box reaches 4 mm short of the hub; the T-bar is 6.3 mm thick about it.
  const std::string contact = checker->describeContact(ik.q);
  EXPECT_NE(contact.find("gripper"), std::string::npos) << contact;
  EXPECT_NE(contact.find("needle_valve_t_bar"), std::string::npos) << contact;
  EXPECT_FALSE(checker->collide(ik.q, "needle_valve")) << checker->describeContact(ik.q, "needle_valve");
  EXPECT_TRUE(checker->collide(ik.q, "some_other_device"));
}

TEST(CollisionModel, SelfCollisionOfAnEnabledPairIsFound)
{
  const auto s = scene("needle_valve");
  auto checker = checkerFor(s);
  // Found by sampling: the arm stretched back over the quadruped, the gripper on its body.
  const Eigen::VectorXd onto_body = (Eigen::VectorXd(6) << 0, 1.662, -0.0621, -0.0942, 0, 0).finished();
  std::string contact = checker->describeContact(onto_body);
  EXPECT_NE(contact.find("base_body (base_body) touches gripper (gripper) (self-collision)"), std::string::npos)
      << contact;
  // The wrist folded back onto the upper arm: link04 on link02's tube, a pair the SRDF checks.
  const Eigen::VectorXd folded_wrist = (Eigen::VectorXd(6) << 0, 2.3005, -0.0511, 1.3440, 0, 0).finished();
  contact = checker->describeContact(folded_wrist);
  EXPECT_NE(contact.find("link02 (link02_tube) touches link04 (link04) (self-collision)"), std::string::npos)
      << contact;
}

TEST(CollisionModel, DisabledPairsAreNotChecked)
{
  // Two overlapping boxes on link00 and link06: found, unless their pair is disabled.
  const auto arm = sim::ArmModel::z1();
  RobotGeometry g;
  g.bodies.push_back({ "a", -1, { CollisionShape::box("a", { 2, 2, 2 }, Eigen::Isometry3d::Identity()) }, false });
  g.bodies.push_back(
      { "b", 5, { CollisionShape::box("b", { 0.05, 0.05, 0.05 }, Eigen::Isometry3d::Identity()) }, false });
  EXPECT_TRUE(CollisionChecker(arm, g, {}).collide(kForward));
  g.disabled_pairs.push_back({ "b", "a" });
  EXPECT_FALSE(CollisionChecker(arm, g, {}).collide(kForward));
  // The Z1's own list disables the SRDF's pairs and the adjacent ones.
  const auto z1 = z1OnQuadrupedGeometry({ 0.25, 0, 0.12 });
  EXPECT_TRUE(z1.pairDisabled("link03", "link02"));
  EXPECT_TRUE(z1.pairDisabled("gripper", "link06"));
  EXPECT_TRUE(z1.pairDisabled("base_body", "link00"));
  EXPECT_FALSE(z1.pairDisabled("gripper", "link02"));
  EXPECT_FALSE(z1.pairDisabled("gripper", "base_body"));
}

TEST(CollisionModel, TheSceneHasTheHandleTheMountAndTheBasket)
{
  auto names = [](const sim::SceneConfig& s)
  {
    std::string all;
    for (const auto& o : sceneObjects(s))
      all += o.shape.name + "/" + o.device + " ";
    return all;
  };
  const std::string valve = names(scene("needle_valve"));
  EXPECT_NE(valve.find("needle_valve_t_bar/needle_valve"), std::string::npos) << valve;
  EXPECT_NE(valve.find("wall/ "), std::string::npos) << valve;
  EXPECT_NE(valve.find("needle_valve_body/ "), std::string::npos) << valve;
  const std::string groceries = names(scene("groceries"));
  EXPECT_NE(groceries.find("basket_floor/ "), std::string::npos) << groceries;
  EXPECT_NE(groceries.find("orange/orange"), std::string::npos) << groceries;
  EXPECT_NE(groceries.find("table/ "), std::string::npos) << groceries;
  const std::string estop = names(scene("estop"));
  EXPECT_NE(estop.find("estop_cap/estop"), std::string::npos) << estop;
}

TEST(CollisionModel, ASegmentThroughTheHandleIsCaught)
{
  // A motion that sweeps the gripper across the valve's stem and T-bar, both ends free, is
  // missed by a check of its ends alone and caught at the planner's resolution.
  const auto s = scene("needle_valve");
  auto checker = checkerFor(s);
  PlanningEngine engine(checker);
  EXPECT_LT(engine.maxStepRad() * checker->maxPointSpeedPerJointRad(), 0.0051);
  const auto grasp = motion_requests::headOnGraspPose(needleValveFrame(s), 0.0);
  // The tool 2 cm beyond the hub, beside the stem at ±6 cm: both ends free, the sweep is not.
  Eigen::Isometry3d left = grasp, right = grasp;
  left.translation() += grasp.linear() * Eigen::Vector3d(0.02, 0.06, 0);
  right.translation() += grasp.linear() * Eigen::Vector3d(0.02, -0.06, 0);
  const auto a = s.arm.inverseKinematics(left, kForward);
  const auto b = s.arm.inverseKinematics(right, a.q);
  ASSERT_TRUE(a.converged && b.converged);
  ASSERT_FALSE(checker->collide(a.q)) << checker->describeContact(a.q);
  ASSERT_FALSE(checker->collide(b.q)) << checker->describeContact(b.q);
  EXPECT_TRUE(checker->segmentFree(a.q, b.q, (b.q - a.q).norm()));  // ends only: misses it
  EXPECT_FALSE(checker->segmentFree(a.q, b.q, engine.maxStepRad()));
}

//------------------------------------------------------------------------------ joint space

TEST(JointPlanning, FindsTheApproachWithinLimitsAndFreeOfCollision)
{
  const auto s = scene("needle_valve");
  auto checker = checkerFor(s);
  PlanningEngine engine(checker);
  const auto request = approachRequest(s);
  const auto out = engine.plan(request, kForward, 1);
  ASSERT_EQ(out.status, PlanningOutcome::Status::SUCCEEDED) << out.plan.message;
  EXPECT_EQ(checkPlan(out.plan, kForward, *checker), "");
  const Eigen::Isometry3d reached = s.arm.toolPose(lastQ(out.plan));
  EXPECT_LT((reached.translation() - request.goal_tool_pose.translation()).norm(), 2e-4);
  EXPECT_GT(out.plan.path_length_rad, 0.0);
  EXPECT_DOUBLE_EQ(out.plan.duration_s, out.plan.times_from_start_s.back());
}

TEST(JointPlanning, GoesAroundAnObstacleThatBlocksTheStraightMotion)
{
  const auto s = withPlate(scene("needle_valve"));
  auto checker = checkerFor(s);
  PlanningEngine engine(checker);
  const auto out = engine.plan(pastThePlate(), kForward, 3);
  ASSERT_EQ(out.status, PlanningOutcome::Status::SUCCEEDED) << out.plan.message;
  EXPECT_EQ(checkPlan(out.plan, kForward, *checker), "");
  EXPECT_FALSE(checker->segmentFree(kForward, lastQ(out.plan), engine.maxStepRad()))
      << "the plate must block the straight motion";
  EXPECT_GT(out.plan.positions.size(), 1u);
}

TEST(JointPlanning, RespectsTheSpeedFactor)
{
  const auto s = scene("needle_valve");
  auto checker = checkerFor(s);
  PlanningEngine engine(checker);
  auto request = approachRequest(s);
  const auto full = engine.plan(request, kForward, 1);
  request.speed_factor = 0.25;
  const auto slow = engine.plan(request, kForward, 1);
  ASSERT_EQ(slow.status, PlanningOutcome::Status::SUCCEEDED) << slow.plan.message;
  EXPECT_NEAR(slow.plan.duration_s, 4 * full.plan.duration_s, 1e-9);
  Eigen::VectorXd prev = kForward;
  for (size_t k = 0; k < slow.plan.positions.size(); ++k)
  {
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(slow.plan.positions[k].data(), 6);
    const double dt = slow.plan.times_from_start_s[k] - (k ? slow.plan.times_from_start_s[k - 1] : 0.0);
    EXPECT_LE((q - prev).cwiseAbs().maxCoeff() / dt, 0.25 * 3.1415 * (1 + 1e-9));
    prev = q;
  }
}

TEST(JointPlanning, RefusesAGoalInCollisionSayingWhatTouches)
{
  const auto s = scene("needle_valve");
  auto checker = checkerFor(s);
  PlanningEngine engine(checker);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = armBaseWorld(s).inverse() * Eigen::Vector3d(0.95, 0.2, 0.95);
  const auto ik = s.arm.inverseKinematics(target, kForward);
  ASSERT_TRUE(ik.converged);
  MotionPlanRequest r;
  r.kind = MotionPlanRequest::Kind::TO_JOINTS;
  r.goal_q.assign(ik.q.data(), ik.q.data() + 6);
  const auto out = engine.plan(r, kForward, 1);
  EXPECT_EQ(out.status, PlanningOutcome::Status::FAILED);
  EXPECT_NE(out.plan.message.find("the goal is in collision"), std::string::npos) << out.plan.message;
  EXPECT_NE(out.plan.message.find("wall"), std::string::npos) << out.plan.message;
  EXPECT_TRUE(out.plan.positions.empty());
}

TEST(JointPlanning, RefusesAnUnreachableToolPose)
{
  const auto s = scene("needle_valve");
  PlanningEngine engine(checkerFor(s));
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.5, 0.0, 0.3);  // twice the Z1's 0.74 m reach
  const auto out = engine.plan(motion_requests::toToolPose(far), kForward, 1);
  EXPECT_EQ(out.status, PlanningOutcome::Status::FAILED);
  EXPECT_NE(out.plan.message.find("unreachable"), std::string::npos) << out.plan.message;
}

TEST(JointPlanning, AToolPoseWhoseOrientationCannotBeTakenSaysSo)
{
  // Within reach, upside down: IK reaches the position exactly but not the orientation within
  // the joint limits. The reason must say so, not that the pose is beyond reach "no closer than
  // 0 mm".
  const auto s = scene("needle_valve");
  PlanningEngine engine(checkerFor(s));
  Eigen::Isometry3d upside_down = Eigen::Isometry3d::Identity();
  upside_down.translation() = Eigen::Vector3d(0.3, 0.0, 0.4);
  upside_down.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto out = engine.plan(motion_requests::toToolPose(upside_down), kForward, 1);
  EXPECT_EQ(out.status, PlanningOutcome::Status::FAILED);
  EXPECT_NE(out.plan.message.find("orientation"), std::string::npos) << out.plan.message;
  EXPECT_EQ(out.plan.message.find("beyond the arm's reach"), std::string::npos) << out.plan.message;
}

TEST(JointPlanning, RefusesAGoalOutsideTheJointLimitsNamingTheJoint)
{
  const auto s = scene("needle_valve");
  PlanningEngine engine(checkerFor(s));
  MotionPlanRequest r;
  r.kind = MotionPlanRequest::Kind::TO_JOINTS;
  r.goal_q = { 0, 3.1, -1.0, -0.54, 0, 0 };  // joint2's upper limit is 2.967
  const auto out = engine.plan(r, kForward, 1);
  EXPECT_EQ(out.status, PlanningOutcome::Status::FAILED);
  EXPECT_NE(out.plan.message.find("outside the joint limits: joint 2"), std::string::npos) << out.plan.message;
}

TEST(JointPlanning, FailsWhenTheIterationBudgetRunsOut)
{
  const auto s = withPlate(scene("needle_valve"));
  PlanningOptions options;
  options.joint.max_iterations = 1;
  PlanningEngine engine(checkerFor(s), options);
  const auto out = engine.plan(pastThePlate(), kForward, 3);
  EXPECT_EQ(out.status, PlanningOutcome::Status::FAILED);
  EXPECT_NE(out.plan.message.find("no collision-free path within 1 iterations"), std::string::npos) << out.plan.message;
}

TEST(JointPlanning, MalformedRequestsAreRefusedWithTheReason)
{
  const auto s = scene("needle_valve");
  PlanningEngine engine(checkerFor(s));
  MotionPlanRequest r;
  r.goal_q = { 0, 1 };
  EXPECT_NE(engine.validate(r).find("goal_q has 2 joint positions"), std::string::npos) << engine.validate(r);
  r = approachRequest(s);
  r.speed_factor = 0.0;
  EXPECT_NE(engine.validate(r).find("speed_factor"), std::string::npos);
  r = motion_requests::cartesian({});
  EXPECT_NE(engine.validate(r).find("at least one waypoint"), std::string::npos);
}

//------------------------------------------------------------------------------ determinism

TEST(Determinism, TheSameSeedGivesTheSamePlanInOneProcess)
{
  const auto s = withPlate(scene("needle_valve"));
  PlanningEngine engine(checkerFor(s));
  const auto a = engine.plan(pastThePlate(), kForward, 11);
  const auto b = engine.plan(pastThePlate(), kForward, 11);
  ASSERT_EQ(a.status, PlanningOutcome::Status::SUCCEEDED) << a.plan.message;
  EXPECT_EQ(digest(a.plan), digest(b.plan));
  EXPECT_EQ(a.work.iterations, b.work.iterations);
  // Another engine over the same scene, after other queries: still the same.
  PlanningEngine other(checkerFor(s));
  other.plan(approachRequest(s), kForward, 5);
  EXPECT_EQ(digest(other.plan(pastThePlate(), kForward, 11).plan), digest(a.plan));
}

TEST(Determinism, DifferentSeedsSampleDifferently)
{
  const auto s = withPlate(scene("needle_valve"));
  PlanningEngine engine(checkerFor(s));
  std::set<std::string> plans;
  for (uint64_t seed = 1; seed <= 5; ++seed)
  {
    const auto out = engine.plan(pastThePlate(), kForward, seed);
    ASSERT_EQ(out.status, PlanningOutcome::Status::SUCCEEDED) << "seed " << seed << ": " << out.plan.message;
    plans.insert(digest(out.plan));
  }
  EXPECT_GT(plans.size(), 1u) << "five seeds gave one plan: the seed does not reach the sampler";
}

// Run by the next test in a fresh process: plans once and writes the plan's digest.
TEST(Determinism, WritesThePlanForAnotherProcess)
{
  const char* out_path = std::getenv("ABT_PLAN_DIGEST_OUT");
  if (!out_path)
    GTEST_SKIP() << "run by TheSameSeedGivesTheSamePlanAcrossProcesses";
  const auto s = withPlate(scene("needle_valve"));
  PlanningEngine engine(checkerFor(s));
  std::ofstream(out_path) << digest(engine.plan(pastThePlate(), kForward, 11).plan);
}

TEST(Determinism, TheSameSeedGivesTheSamePlanAcrossProcesses)
{
  const std::string path = testing::TempDir() + "/abt_plan_digest_" + std::to_string(::getpid());
  char self[4096] = {};
  ASSERT_GT(::readlink("/proc/self/exe", self, sizeof(self) - 1), 0);
  const std::string command = "ABT_PLAN_DIGEST_OUT=" + path + " " + self +
                              " --gtest_filter=Determinism.WritesThePlanForAnotherProcess > /dev/null 2>&1";
  // Two other processes (each with OMPL's global RNG seeded from its own clock) and this one.
  std::string digests[2];
  for (auto& d : digests)
  {
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    std::ifstream in(path);
    std::getline(in, d);
    std::remove(path.c_str());
  }
  const auto s = withPlate(scene("needle_valve"));
  PlanningEngine engine(checkerFor(s));
  const std::string here = digest(engine.plan(pastThePlate(), kForward, 11).plan);
  ASSERT_FALSE(digests[0].empty());
  EXPECT_EQ(digests[0], here);
  EXPECT_EQ(digests[1], here);
}

//------------------------------------------------------------------------------ cancellation

TEST(Cancellation, AnotherThreadStopsAPlanPromptly)
{
  // Joint 1 may not cross 0.5–0.6 rad: a goal beyond it can never be reached, so the planner
  // runs until its (huge) budget ends, unless canceled.
  const auto arm = sim::ArmModel::z1();
  Eigen::VectorXd lower(6), upper(6);
  for (size_t i = 0; i < 6; ++i)
  {
    lower[Eigen::Index(i)] = arm.joints()[i].lower_rad;
    upper[Eigen::Index(i)] = arm.joints()[i].upper_rad;
  }
  JointSpacePlanner planner(lower, upper, [](const Eigen::VectorXd& q) { return q[0] < 0.5 || q[0] > 0.6; });
  Eigen::VectorXd goal = kForward;
  goal[0] = 1.0;
  JointPlannerOptions options;
  options.max_iterations = 30000;  // seconds of work uncanceled
  std::atomic<bool> cancel { false };
  std::chrono::steady_clock::time_point canceled_at;
  std::thread canceller(
      [&]
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        canceled_at = std::chrono::steady_clock::now();
        cancel = true;
      });
  const JointPath path = planner.plan(kForward, goal, 1, options, &cancel);
  const auto returned_at = std::chrono::steady_clock::now();
  canceller.join();
  EXPECT_TRUE(path.canceled);
  EXPECT_FALSE(path.solved);
  EXPECT_GT(path.iterations, 0);
  EXPECT_NE(path.message.find("canceled"), std::string::npos);
  // Prompt: within one iteration (one extension's motion check), far below 50 ms.
  EXPECT_LT(std::chrono::duration<double>(returned_at - canceled_at).count(), 0.05);
}

TEST(Cancellation, ACanceledEngineQueryReportsCanceled)
{
  const auto s = withPlate(scene("needle_valve"));
  PlanningEngine engine(checkerFor(s));
  std::atomic<bool> cancel { true };
  const auto joints = engine.plan(pastThePlate(), kForward, 3, &cancel);
  EXPECT_EQ(joints.status, PlanningOutcome::Status::CANCELED) << joints.plan.message;
  const auto grasp = motion_requests::headOnGraspPose(needleValveFrame(s), 0.0);
  const auto cartesian = engine.plan(motion_requests::cartesian({ grasp }, "needle_valve"), kForward, 3, &cancel);
  EXPECT_EQ(cartesian.status, PlanningOutcome::Status::CANCELED) << cartesian.plan.message;
}

//------------------------------------------------------------------------------ Cartesian

TEST(CartesianPlanning, ApproachesAndGraspsTheHandleInAStraightLine)
{
  const auto s = scene("needle_valve");
  auto checker = checkerFor(s);
  PlanningEngine engine(checker);
  const auto grasp = motion_requests::headOnGraspPose(needleValveFrame(s), 0.0);
  const auto pre = engine.plan(approachRequest(s), kForward, 1);
  ASSERT_EQ(pre.status, PlanningOutcome::Status::SUCCEEDED) << pre.plan.message;
  const Eigen::VectorXd at_pre = lastQ(pre.plan);
  const auto in = engine.plan(motion_requests::cartesian({ grasp }, "needle_valve", 1.0, 0.05), at_pre, 1);
  ASSERT_EQ(in.status, PlanningOutcome::Status::SUCCEEDED) << in.plan.message;
  EXPECT_EQ(checkPlan(in.plan, at_pre, *checker, "needle_valve"), "");
  // On the line from the pre-grasp to the grasp, within 1 mm, and at 5 cm/s: ≥ 2 s for 10 cm.
  const Eigen::Vector3d a = s.arm.toolPose(at_pre).translation(), b = grasp.translation();
  for (const auto& q : in.plan.positions)
  {
    const Eigen::Vector3d p = s.arm.toolPose(Eigen::Map<const Eigen::VectorXd>(q.data(), 6)).translation();
    EXPECT_LT((p - a).cross(b - a).norm() / (b - a).norm(), 1e-3);
  }
  EXPECT_GE(in.plan.duration_s, 0.999 * 0.1 / 0.05);
  EXPECT_LT((s.arm.toolPose(lastQ(in.plan)).translation() - b).norm(), 2e-4);
  // Without the contact allowed, the grasp touches the T-bar.
  const auto refused = engine.plan(motion_requests::cartesian({ grasp }), at_pre, 1);
  EXPECT_EQ(refused.status, PlanningOutcome::Status::FAILED);
  EXPECT_NE(refused.plan.message.find("needle_valve_t_bar"), std::string::npos) << refused.plan.message;
}

TEST(CartesianPlanning, ATwistAboutTheHandleAxisStaysOnTheCircle)
{
  const auto s = scene("needle_valve");
  auto checker = checkerFor(s);
  PlanningEngine engine(checker);
  const Eigen::Isometry3d device = needleValveFrame(s);
  const double radius_m = 0.0275;
  const auto grasp = motion_requests::sideGraspPose(device, 0.0, radius_m);
  const auto ik = s.arm.inverseKinematics(grasp, kForward);
  ASSERT_TRUE(ik.converged);
  const double twist_rad = M_PI / 2;
  const auto request = motion_requests::cartesian(
      motion_requests::twistWaypoints(grasp, device.translation(), device.linear().col(2), twist_rad), "needle_valve",
      1.0, 0.1, 0.5);
  const auto out = engine.plan(request, ik.q, 1);
  ASSERT_EQ(out.status, PlanningOutcome::Status::SUCCEEDED) << out.plan.message;
  EXPECT_EQ(checkPlan(out.plan, ik.q, *checker, "needle_valve"), "");
  // Every waypoint and the midpoints between them: on the circle (radius and plane) within 0.5 mm.
  const Eigen::Vector3d centre = device.translation(), axis = device.linear().col(2);
  double max_off_m = 0.0;
  Eigen::VectorXd prev = ik.q;
  for (const auto& qv : out.plan.positions)
  {
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(qv.data(), 6);
    for (double f : { 0.5, 1.0 })
    {
      const Eigen::Vector3d d = s.arm.toolPose(prev + f * (q - prev)).translation() - centre;
      const double along = d.dot(axis);
      const double radial = (d - along * axis).norm();
      max_off_m = std::max({ max_off_m, std::fabs(along), std::fabs(radial - radius_m) });
    }
    prev = q;
  }
  EXPECT_LT(max_off_m, 5e-4);
  // It turned by the angle: the tool's y (along the bar) rotated by 90° about the axis.
  const Eigen::Vector3d y0 = grasp.linear().col(1), y1 = s.arm.toolPose(prev).linear().col(1);
  EXPECT_NEAR(std::atan2(y0.cross(y1).dot(axis), y0.dot(y1)), twist_rad, 2e-3);
  // At 0.5 rad/s a quarter turn takes π s.
  EXPECT_GE(out.plan.duration_s, 0.999 * twist_rad / 0.5);
}

TEST(CartesianPlanning, APathBeyondReachFailsSayingWhere)
{
  const auto s = scene("needle_valve");
  PlanningEngine engine(checkerFor(s));
  Eigen::Isometry3d start_pose = s.arm.toolPose(kForward);
  Eigen::Isometry3d far = start_pose;
  far.translation().z() += 0.6;  // the tool 0.6 m higher, 1.08 m from link00: beyond the 0.74 m reach
  const auto out = engine.plan(motion_requests::cartesian({ far }), kForward, 1);
  EXPECT_EQ(out.status, PlanningOutcome::Status::FAILED);
  EXPECT_NE(out.plan.message.find("cannot reach waypoint 0"), std::string::npos) << out.plan.message;
  EXPECT_NE(out.plan.message.find("% of the way there"), std::string::npos) << out.plan.message;
}

TEST(CartesianPlanning, ATwistPastTheWristLimitFailsSayingWhere)
{
  const auto s = scene("needle_valve");
  PlanningEngine engine(checkerFor(s));
  const Eigen::Isometry3d device = needleValveFrame(s);
  const auto grasp = motion_requests::headOnGraspPose(device, 0.0);
  const auto ik = s.arm.inverseKinematics(grasp, kForward);
  ASSERT_TRUE(ik.converged);
  // A full turn about the hub: joint 6 spans ±160°, so the wrist runs out part of the way.
  const auto waypoints = motion_requests::twistWaypoints(grasp, device.translation(), device.linear().col(2), 2 * M_PI);
  const auto out = engine.plan(motion_requests::cartesian(waypoints, "needle_valve"), ik.q, 1);
  EXPECT_EQ(out.status, PlanningOutcome::Status::FAILED);
  EXPECT_NE(out.plan.message.find("the arm cannot"), std::string::npos) << out.plan.message;
  EXPECT_NE(out.plan.message.find("waypoint "), std::string::npos) << out.plan.message;
  EXPECT_TRUE(out.plan.positions.empty());
}

TEST(CartesianPlanning, RetractAndPushHelpersMoveAlongTheToolAxis)
{
  const Eigen::Isometry3d grasp = motion_requests::headOnGraspPose(Eigen::Isometry3d::Identity(), 0.3);
  const auto back = motion_requests::retractWaypoints(grasp, 0.1);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0].translation().isApprox(Eigen::Vector3d(0, 0, 0.1)));  // the approach is −z
  const auto push = motion_requests::pushWaypoints(grasp, -Eigen::Vector3d::UnitZ(), 0.005);
  EXPECT_TRUE(push[0].translation().isApprox(Eigen::Vector3d(0, 0, -0.005)));
  const auto carry = motion_requests::moveObjectWaypoints(Eigen::Isometry3d::Identity(),
                                                          Eigen::Isometry3d(Eigen::Translation3d(0.2, 0, 0)), 0.1);
  ASSERT_EQ(carry.size(), 3u);
  EXPECT_TRUE(carry[1].translation().isApprox(Eigen::Vector3d(0.2, 0, 0.1)));
}
