// The simulator against independent computations: Jacobian vs finite differences, gravity vs
// potential energy, joint torques vs a static equilibrium, the device models' curves, the
// coupling of a grasped valve, damage detection, faults, determinism.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>

#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/sim/simulator.h"

using namespace adaptive_bt::sim;
using ::testing::HasSubstr;

namespace adaptive_bt::sim
{
/// Readable states in gtest failure messages.
void PrintTo(TrajectoryExecutor::State state, std::ostream* os)
{
  *os << toStr(state);
}
}  // namespace adaptive_bt::sim

namespace
{
Eigen::VectorXd forward()
{
  return (Eigen::VectorXd(6) << 0, 1.5, -1.0, -0.54, 0, 0).finished();
}

Eigen::VectorXd randomConfig(const ArmModel& arm, std::mt19937& rng)
{
  Eigen::VectorXd q(Eigen::Index(arm.dof()));
  for (size_t i = 0; i < arm.dof(); ++i)
  {
    std::uniform_real_distribution<double> d(arm.joints()[i].lower_rad, arm.joints()[i].upper_rad);
    q[Eigen::Index(i)] = d(rng);
  }
  return q;
}

double potentialEnergy(const ArmModel& arm, const Eigen::VectorXd& q)
{
  const auto f = arm.frames(q);
  double v = 0.0;
  for (const auto& l : arm.links())
    if (l.frame >= 0)
      v += l.mass_kg * 9.81 * (f[size_t(l.frame)] * l.com_m).z();
  return v;
}

/// Head-on grasp of the needle valve of config/scenes/needle_valve.yaml.
struct ValveRig
{
  SceneConfig scene;
  std::unique_ptr<Simulator> sim;

  explicit ValveRig(double rotation_from_closed_rad = 6.0, double noise = 0.0)
  {
    scene = loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml");
    scene.sensors.effort_noise_nm = noise;
    scene.sensors.grasp_offset_m = 0.0;
    scene.valves[0].rotation_from_closed_rad = rotation_from_closed_rad;
    sim = std::make_unique<Simulator>(scene);
  }

  /// The tool on the hub, pointing along the stem, its y axis turned `jaw_offset_rad` from the
  /// handle's bar about the stem (0: the bar between the jaws).
  Eigen::Isometry3d headOnPose(double jaw_offset_rad = 0.0) const
  {
    const Eigen::Isometry3d base_T_world = sim->armBaseWorld().inverse();
    const Eigen::Vector3d x_tool = -(base_T_world.linear() * sim->valveSpec("needle_valve").axis_world);
    const Eigen::Vector3d bar = base_T_world.linear() * sim->valveHandleDirectionWorld("needle_valve");
    const Eigen::Vector3d y_tool =
        Eigen::AngleAxisd(jaw_offset_rad, x_tool) * (bar - bar.dot(x_tool) * x_tool).normalized();
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.linear().col(0) = x_tool;
    target.linear().col(1) = y_tool;
    target.linear().col(2) = x_tool.cross(y_tool);
    target.translation() = base_T_world * sim->valveSpec("needle_valve").hub_world;
    return target;
  }

  /// Moves the tool to `target` and closes the gripper there.
  void moveAndClose(const Eigen::Isometry3d& target)
  {
    const auto ik = sim->arm().inverseKinematics(target, sim->q());
    ASSERT_TRUE(ik.converged) << ik.position_error_m;
    ASSERT_EQ(sim->startTrajectory({ { ik.q, 3.0 } }), "");
    sim->stepFor(3.2);
    ASSERT_EQ(sim->executor().state(), TrajectoryExecutor::State::SUCCEEDED);
    sim->commandGripper(true, 10.0);
    sim->stepFor(0.8);
  }

  /// The head-on pose, either way round the bar (0 or π), that leaves the wrist roll nearest
  /// the centre of its range, turned further by `jaw_offset_rad`.
  Eigen::Isometry3d centredHeadOnPose(double jaw_offset_rad = 0.0) const
  {
    double best_q6 = 1e9;
    Eigen::Isometry3d best = headOnPose(jaw_offset_rad);
    for (const double flip : { 0.0, M_PI })
    {
      const Eigen::Isometry3d pose = headOnPose(flip + jaw_offset_rad);
      const auto ik = sim->arm().inverseKinematics(pose, sim->q());
      if (ik.converged && sim->arm().withinLimits(ik.q) && std::fabs(ik.q[5]) < best_q6)
      {
        best_q6 = std::fabs(ik.q[5]);
        best = pose;
      }
    }
    return best;
  }

  /// Moves the tool onto the hub, pointing along the stem, the bar between the jaws, and
  /// closes the gripper.
  void graspHeadOn()
  {
    moveAndClose(centredHeadOnPose());
    ASSERT_EQ(sim->graspKind(), Simulator::GraspKind::VALVE_HEAD_ON);
  }

  /// Turns joint6 (the wrist roll, along the stem) by `delta_rad` in `seconds`.
  std::string twistWrist(double delta_rad, double seconds)
  {
    Eigen::VectorXd q = sim->q();
    q[5] += delta_rad;
    return sim->startTrajectory({ { q, seconds } });
  }
};

}  // namespace

TEST(ArmModel, JacobianMatchesFiniteDifferences)
{
  const ArmModel arm = ArmModel::z1();
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial)
  {
    const Eigen::VectorXd q = randomConfig(arm, rng);
    const Jacobian jac = arm.jacobian(q);
    const Eigen::Isometry3d t0 = arm.toolPose(q);
    for (Eigen::Index i = 0; i < 6; ++i)
    {
      const double h = 1e-7;
      Eigen::VectorXd qh = q;
      qh[i] += h;
      const Eigen::Isometry3d t1 = arm.toolPose(qh);
      const Eigen::Vector3d dp = (t1.translation() - t0.translation()) / h;
      const Eigen::AngleAxisd dr(t1.linear() * t0.linear().transpose());
      const Eigen::Vector3d dw = dr.angle() * dr.axis() / h;
      EXPECT_LT((dp - jac.block<3, 1>(0, i)).norm(), 1e-5) << "joint " << i;
      EXPECT_LT((dw - jac.block<3, 1>(3, i)).norm(), 1e-5) << "joint " << i;
    }
  }
}

TEST(ArmModel, UrdfGeometryAtZeroAndForward)
{
  const ArmModel arm = ArmModel::z1();
  // link06 origin, SIM_PARAMS §1.2 (checked there with an independent FK).
  // Returns a copy: translation() of the temporary frames would dangle.
  auto link06 = [&](const Eigen::VectorXd& q) -> Eigen::Vector3d { return arm.frames(q)[5].translation(); };
  EXPECT_LT((link06(Eigen::VectorXd::Zero(6)) - Eigen::Vector3d(-0.0128, 0, 0.1605)).norm(), 1e-4);
  EXPECT_LT((link06(forward()) - Eigen::Vector3d(0.313, 0, 0.403)).norm(), 2e-3);
  EXPECT_NEAR(arm.totalMassKg(), 4.748, 1e-3);  // arm links (without link00) + the gripper
}

TEST(ArmModel, GravityTorquesAreTheGradientOfPotentialEnergy)
{
  const ArmModel arm = ArmModel::z1();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 30; ++trial)
  {
    const Eigen::VectorXd q = randomConfig(arm, rng);
    const Eigen::VectorXd tau = arm.gravityTorques(q);
    for (Eigen::Index i = 0; i < 6; ++i)
    {
      const double h = 1e-6;
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      EXPECT_NEAR(tau[i], (potentialEnergy(arm, qp) - potentialEnergy(arm, qm)) / (2 * h), 1e-5) << i;
    }
  }
  // SIM_PARAMS §1.3 reference: "forward" with no payload, (j2, j3, j4) ≈ (4.0, 4.6, 1.0) N·m in
  // magnitude (computed there without the gripper; ours includes it, so larger).
  const Eigen::VectorXd tau = arm.gravityTorques(forward());
  EXPECT_GT(std::fabs(tau[1]), 4.0);
  EXPECT_LT(std::fabs(tau[1]), 12.0);
}

TEST(ArmModel, ExternalWrenchTorquesMatchAStaticEquilibrium)
{
  const ArmModel arm = ArmModel::z1();
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0.0, 10.0);
  for (int trial = 0; trial < 30; ++trial)
  {
    const Eigen::VectorXd q = randomConfig(arm, rng);
    const auto f = arm.frames(q);
    const Eigen::Vector3d p = f.back().translation();
    Vector6d w;
    w << n(rng), n(rng), n(rng), n(rng), n(rng), n(rng);
    const Eigen::VectorXd tau = arm.externalWrenchTorques(q, w, p);
    // Each joint alone must balance the moment of the wrench about its own axis.
    for (size_t i = 0; i < 6; ++i)
    {
      const Eigen::Vector3d z = f[i].linear() * arm.joints()[i].axis;
      const Eigen::Vector3d moment_about_joint = w.tail<3>() + (p - f[i].translation()).cross(w.head<3>());
      EXPECT_NEAR(tau[Eigen::Index(i)] + z.dot(moment_about_joint), 0.0, 1e-9);
    }
  }
}

TEST(ArmModel, HeadOnMomentLoadsOnlyTheWristRoll)
{
  // A moment about the tool's x axis (a valve's stem, head-on) is carried by joint6 alone;
  // the same torque as a tangential push at a 27.5 mm lever (a fingertip at the bar's end,
  // carrying no moment) loads the big joints.
  const ArmModel arm = ArmModel::z1();
  const Eigen::VectorXd q = forward();
  const Eigen::Isometry3d tool = arm.toolPose(q);
  const Eigen::Vector3d x = tool.linear().col(0);
  Vector6d head_on;
  head_on << Eigen::Vector3d::Zero(), 2.0 * x;
  const Eigen::VectorXd t1 = arm.externalWrenchTorques(q, head_on, tool.translation());
  EXPECT_NEAR(std::fabs(t1[5]), 2.0, 1e-9);
  for (int i : { 1, 2, 3 })
    EXPECT_NEAR(t1[i], 0.0, 1e-9);
  Vector6d side;
  side << (2.0 / 0.0275) * tool.linear().col(2), Eigen::Vector3d::Zero();
  const Eigen::VectorXd t2 = arm.externalWrenchTorques(q, side, tool.translation());
  EXPECT_GT(std::fabs(t2[1]), 10.0);  // joint2 carries tens of N·m for a 2 N·m valve
  EXPECT_NEAR(t2[5], 0.0, 1e-9);
}

TEST(ArmModel, LeastEffortWrenchMeetsTheTorqueAndLoadsTheJointsLeast)
{
  // A rigid grasp 27.5 mm out from a stem along the tool's z: of the wrenches with the valve's
  // 2 N·m about the stem, the least-effort one loads the joints (Σ τ²) no more than the pure
  // moment or the tangential push, and far less than the push.
  const ArmModel arm = ArmModel::z1();
  const Eigen::VectorXd q = forward();
  const auto frames = arm.frames(q);
  const Eigen::Isometry3d tool = frames.back();
  const Eigen::Vector3d axis = tool.linear().col(0);
  const Eigen::Vector3d stem = tool.translation() - 0.0275 * tool.linear().col(2);
  const Vector6d w = arm.leastEffortWrenchAbout(frames, tool.translation(), stem, axis, 2.0);
  const Eigen::Vector3d r = tool.translation() - stem;
  EXPECT_NEAR(axis.dot(w.tail<3>() + r.cross(w.head<3>())), 2.0, 1e-9);
  Vector6d moment, push;
  moment << Eigen::Vector3d::Zero(), 2.0 * axis;
  push << (2.0 / 0.0275) * axis.cross(r).normalized(), Eigen::Vector3d::Zero();
  const double least = arm.externalWrenchTorques(q, w, tool.translation()).squaredNorm();
  EXPECT_LE(least, arm.externalWrenchTorques(q, moment, tool.translation()).squaredNorm() + 1e-9);
  EXPECT_LT(least, 0.01 * arm.externalWrenchTorques(q, push, tool.translation()).squaredNorm());
}

TEST(ArmModel, InverseKinematicsRoundTrip)
{
  const ArmModel arm = ArmModel::z1();
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 0.15);
  int converged = 0;
  for (int trial = 0; trial < 40; ++trial)
  {
    Eigen::VectorXd q = randomConfig(arm, rng);
    const Eigen::Isometry3d target = arm.toolPose(q);
    Eigen::VectorXd seed = q;
    for (Eigen::Index i = 0; i < 6; ++i)
      seed[i] += n(rng);
    const auto r = arm.inverseKinematics(target, seed);
    if (r.converged)
    {
      ++converged;
      EXPECT_LT((arm.toolPose(r.q).translation() - target.translation()).norm(), 2e-4);
      EXPECT_TRUE(arm.withinLimits(r.q));
    }
  }
  EXPECT_GE(converged, 36);
}

TEST(Valve, TorqueCurveShape)
{
  ValveParams p;  // the needle valve defaults
  Valve v(p, 6.0);
  const double closed = v.closedAngle();
  EXPECT_NEAR(closed, 2 * M_PI * 5, 1e-12);
  // Running torque before the seat; the seat rises steeply and monotonically to tau_tight.
  EXPECT_DOUBLE_EQ(v.seatTorque(closed - 1.0), 0.0);
  double prev = 0.0;
  for (double d = p.seat_contact_rad; d >= 0.0; d -= 0.01)
  {
    const double t = v.seatTorque(closed - d);
    EXPECT_GE(t, prev);
    prev = t;
  }
  EXPECT_NEAR(v.seatTorque(closed), p.tau_tight_nm, 1e-9);
  EXPECT_LT(v.seatTorque(closed - p.seat_contact_rad / 2), 0.25 * p.tau_tight_nm);  // exponential: steep at the end
  EXPECT_NEAR(v.seatTorque(closed + 0.01), p.tau_tight_nm + 5.0, 1e-9);             // the wall, 500 N·m/rad
  // Stiction from rest, then running friction (closing: negative = resists).
  EXPECT_NEAR(v.torqueAt(v.angle() + 0.001, 0.5), -(1.5 * 0.15 + 0.005), 1e-12);
  v.moveTo(v.angle() + 0.001, 0.5);
  EXPECT_NEAR(v.torqueAt(v.angle() + 0.001, 0.5), -(0.15 + 0.005), 1e-12);
  // At rest a threaded stem holds without torque.
  EXPECT_DOUBLE_EQ(v.torqueAt(v.angle(), 0.0), 0.0);

  // Opening a tightened valve: break away 1.2x the seating torque reached, then run.
  Valve tight(p, 0.0);
  EXPECT_TRUE(tight.isTight());
  EXPECT_NEAR(tight.torqueAt(tight.angle() - 0.001, -0.5), 1.2 * p.tau_tight_nm, 1e-9);
  tight.moveTo(tight.angle() - 0.001, -0.5);
  EXPECT_LT(tight.torqueAt(tight.angle() - 0.001, -0.5), 0.3);
}

TEST(EStop, LatchesAtItsStrokeAndReleasesWhenTwisted)
{
  EStopParams p;
  EStop e(p);
  EXPECT_DOUBLE_EQ(e.pushForceAt(0.0), 0.0);
  EXPECT_NEAR(e.pushForceAt(0.005), 10 + 8000 * 0.005, 1e-9);  // 50 N: the datasheet minimum
  e.press(0.005);
  EXPECT_FALSE(e.isLatched());
  e.press(0.0056);
  EXPECT_TRUE(e.isLatched());
  EXPECT_EQ(e.latchCount(), 1);
  e.press(-0.01);  // the presser lifts off
  EXPECT_TRUE(e.isLatched());
  EXPECT_NEAR(e.stroke(), p.latch_at_m, 1e-12);
  EXPECT_GT(e.pushForceAt(0.0105), e.pushForceAt(0.0099) + 30.0);  // the end stop
  EXPECT_NEAR(e.twistTorqueAt(0.5), 0.4 + 0.5 * 0.5, 1e-12);
  e.twistTo(0.9);
  EXPECT_TRUE(e.isLatched());
  e.twistTo(1.05);
  EXPECT_FALSE(e.isLatched());
  EXPECT_DOUBLE_EQ(e.twistTorqueAt(0.5), 0.0);  // a released head does not turn
}

TEST(Simulator, HeadOnTwistTightensTheValveAndTheWristCarriesTheTorque)
{
  ValveRig rig(0.6);
  rig.graspHeadOn();
  // Closing = right-handed about the stem axis (-x), i.e. joint6 negative.
  const double gravity6 = rig.sim->effort()[5];
  ASSERT_EQ(rig.twistWrist(-0.3, 1.0), "");
  rig.sim->stepFor(0.5);
  const double running = rig.sim->effort()[5] - gravity6;
  // Packing (0.15 N·m) and the valve's damping, plus joint6's own damping (1 N·m·s/rad) and
  // friction (1 N·m, URDF): the Z1's joint friction is larger than the needle valve's drag.
  EXPECT_NEAR(std::fabs(running), 0.15 + 0.01 * 0.3 + 1.0 * 0.3 + 1.0 * std::tanh(0.3 / 0.01), 0.1);
  rig.sim->stepFor(1.0);
  const Valve& v = rig.sim->valve("needle_valve");
  EXPECT_NEAR(v.rotationToClosed(), 0.3, 0.01);
  // Into the seat: the wrist effort climbs to the seating torque; the other joints stay calm.
  ASSERT_EQ(rig.twistWrist(-0.3, 1.0), "");
  rig.sim->stepFor(1.2);
  EXPECT_TRUE(v.isTight());
  EXPECT_EQ(rig.sim->damageEvents(), 0);
  EXPECT_GT(rig.sim->executor().peak_effort_nm[5], 2.0);
  EXPECT_LT(rig.sim->executor().peak_effort_nm[1], 15.0);
}

TEST(Simulator, AHeadOnGraspNeedsTheBarBetweenTheJaws)
{
  // Turned a quarter turn about the stem, the jaws close across the bar's ends: no grasp.
  ValveRig across;
  across.moveAndClose(across.centredHeadOnPose(M_PI / 2));
  EXPECT_EQ(across.sim->graspKind(), Simulator::GraspKind::NONE);
  bool missed = false;
  for (const auto& e : across.sim->events())
    missed |= e.type == "grasp" && e.text.find("missed: the jaws are") != std::string::npos;
  EXPECT_TRUE(missed) << "a missed grasp says why";
  // A little off still grips (within grasp_alignment_tolerance_rad).
  ValveRig near;
  near.moveAndClose(near.centredHeadOnPose(0.25));
  EXPECT_EQ(near.sim->graspKind(), Simulator::GraspKind::VALVE_HEAD_ON);
}

TEST(Simulator, OverloadIsADamageEventAndStopsTheArm)
{
  ValveRig rig(0.1);
  rig.graspHeadOn();
  // Far past closed: the wall would need more than joint6's 30 N·m.
  ASSERT_EQ(rig.twistWrist(-0.5, 1.0), "");
  rig.sim->stepFor(1.2);
  EXPECT_EQ(rig.sim->damageEvents(), 1);  // the arm stopped: the overload lasted one step
  ASSERT_EQ(rig.sim->damageEpisodes().size(), 1u);
  EXPECT_EQ(rig.sim->damageEpisodes()[0].joint, "joint6");
  EXPECT_FALSE(rig.sim->damageEpisodes()[0].ongoing());
  EXPECT_EQ(rig.sim->executor().state(), TrajectoryExecutor::State::ABORTED);
  EXPECT_THAT(rig.sim->executor().abortReason(), HasSubstr("joint6 overloaded"));
  EXPECT_EQ(rig.sim->executor().abortCause(), TrajectoryExecutor::AbortCause::OVERLOAD);
  const Eigen::VectorXd q_stop = rig.sim->q();
  rig.sim->stepFor(0.2);
  EXPECT_LT((rig.sim->q() - q_stop).norm(), 1e-9);  // stays stopped
  bool logged = false;
  for (const auto& e : rig.sim->events())
    logged = logged || e.type == "damage";
  EXPECT_TRUE(logged);
}

namespace
{
/// A 12 kg case of water at the tool in the "forward" pose: held, it needs more than the hard
/// limits of joint2, joint3 and joint4 at rest, so every step it is held is overloaded. The base
/// is rigid so that a released case stays between the jaws and can be picked up again.
struct HeavyCaseScene
{
  SceneConfig scene;
  Eigen::VectorXd static_demand_nm;  ///< the arm's statics holding it, per joint

  HeavyCaseScene()
  {
    scene.sensors.grasp_offset_m = 0.0;
    scene.base.linear_compliance_m_per_n = 0.0;
    scene.base.angular_compliance_rad_per_nm = 0.0;
    Simulator probe(scene);
    const ArmModel& arm = probe.arm();
    GroceryParams water;
    water.name = "water_case";
    water.mass_kg = 12.0;
    water.width_m = 0.07;
    const Eigen::Vector3d gravity_base = probe.armBaseWorld().linear().transpose() * Eigen::Vector3d(0, 0, -9.81);
    Vector6d weight;
    weight << water.mass_kg * gravity_base, Eigen::Vector3d::Zero();
    static_demand_nm = arm.gravityTorques(probe.q(), gravity_base) +
                       arm.externalWrenchTorques(probe.q(), weight, arm.toolPose(probe.q()).translation());
    scene.items.push_back(
        { water, Eigen::Translation3d(probe.plannedToolPoseWorld().translation()) * Eigen::Quaterniond::Identity() });
  }

  /// The joints whose hard limit the static demand exceeds.
  std::vector<std::string> overloadedJoints() const
  {
    const ArmModel arm = ArmModel::z1();
    std::vector<std::string> names;
    for (size_t i = 0; i < arm.dof(); ++i)
      if (std::fabs(static_demand_nm[Eigen::Index(i)]) > arm.joints()[i].effort_limit_nm)
        names.push_back(arm.joints()[i].name);
    return names;
  }
};
}  // namespace

TEST(Simulator, AnOverloadEpisodeIsOneDamageEventHoweverManyStepsItLasts)
{
  const HeavyCaseScene heavy;
  ASSERT_EQ(heavy.overloadedJoints(), (std::vector<std::string> { "joint2", "joint3", "joint4" }));
  const SceneConfig& scene = heavy.scene;

  Simulator sim(scene);
  sim.commandGripper(true, 10.0);
  ASSERT_EQ(sim.graspKind(), Simulator::GraspKind::ITEM);
  sim.stepFor(0.5);  // 250 steps, every one of them overloaded, three joints at once
  EXPECT_EQ(sim.damageEvents(), 1);
  sim.commandGripper(false, 10.0);  // let go: the overload ends
  sim.stepFor(0.1);
  EXPECT_EQ(sim.damageEvents(), 1);
  sim.commandGripper(true, 10.0);  // picked up again: a second episode
  ASSERT_EQ(sim.graspKind(), Simulator::GraspKind::ITEM);
  sim.stepFor(0.2);
  EXPECT_EQ(sim.damageEvents(), 2);

  std::vector<SimEvent> damage;
  for (const auto& e : sim.events())
    if (e.type == "damage")
      damage.push_back(e);
  ASSERT_EQ(damage.size(), 2u);
  // Stamped when the episode starts; naming the joint loaded furthest beyond its hard limit
  // (joint3, 66 N·m of 30) and its peak demand.
  EXPECT_NEAR(damage[0].time_s, 0.0, 1e-9);
  EXPECT_NEAR(damage[1].time_s, 0.6, 1.5 * sim.dt());
  for (const auto& e : damage)
    EXPECT_THAT(e.text, HasSubstr("joint3 overloaded: peak"));
}

TEST(Simulator, ADamageEpisodeRecordsItsJointsAndPeakAndAbortsGoalsStartedDuringIt)
{
  const HeavyCaseScene heavy;
  Simulator sim(heavy.scene);
  sim.commandGripper(true, 10.0);
  sim.stepFor(0.3);
  ASSERT_EQ(sim.damageEpisodes().size(), 1u);
  {
    const DamageEpisode& e = sim.damageEpisodes()[0];
    EXPECT_TRUE(e.ongoing());
    EXPECT_NEAR(e.start_s, 0.0, 1e-9);
    // joint3 is loaded furthest beyond its limit (66 of 30 N·m; joint2 62 of 60, joint4 35 of
    // 30), and the peak is what the statics say it takes to hold the case still.
    EXPECT_EQ(e.joint, "joint3");
    EXPECT_NEAR(e.peak_demand_nm, std::fabs(heavy.static_demand_nm[2]), 1e-6);
    EXPECT_DOUBLE_EQ(e.limit_nm, 30.0);
    EXPECT_EQ(e.overloaded_joints, heavy.overloadedJoints());
  }
  // A goal started while the arm is overloaded aborts at once. Its first step would swing the
  // 12 kg case at about 7 m/s² (the servo's acceleration limit at 0.47 m), more than joint1 can
  // deliver: a joint overloading during the episode joins it, it is not a new one.
  Eigen::VectorXd q = sim.q();
  q[0] += 0.2;
  ASSERT_EQ(sim.startTrajectory({ { q, 1.0 } }), "");
  sim.step();
  EXPECT_EQ(sim.executor().state(), TrajectoryExecutor::State::ABORTED);
  EXPECT_THAT(sim.executor().abortReason(), HasSubstr("joint3 overloaded"));
  sim.stepFor(0.2);
  const double release_s = sim.now();
  sim.commandGripper(false, 10.0);
  sim.step();

  ASSERT_EQ(sim.damageEpisodes().size(), 1u);
  const DamageEpisode& e = sim.damageEpisodes()[0];
  EXPECT_FALSE(e.ongoing());
  EXPECT_NEAR(e.end_s, release_s, 1e-9);  // the first step without the case
  EXPECT_EQ(e.joint, "joint3");
  EXPECT_EQ(e.overloaded_joints, (std::vector<std::string> { "joint2", "joint3", "joint4", "joint1" }));
  int damage_logged = 0;
  for (const auto& ev : sim.events())
    if (ev.type == "damage")
    {
      ++damage_logged;
      EXPECT_THAT(ev.text, HasSubstr("joint3 overloaded: peak " + std::to_string(e.peak_demand_nm)));
      EXPECT_THAT(ev.text, HasSubstr("overloaded joints: joint2 joint3 joint4 joint1"));
      EXPECT_THAT(ev.text, HasSubstr("lasted " + std::to_string(e.end_s - e.start_s) + " s"));
    }
  EXPECT_EQ(damage_logged, 1);
}

TEST(Simulator, BaseDeviationGrowsWithWrenchAndReach)
{
  SceneConfig scene;
  Simulator sim(scene);
  CompliantBase& base = sim.base();
  Vector6d w = Vector6d::Zero();
  w[0] = 20.0;
  auto deviation = [&](const Vector6d& wrench, const Eigen::VectorXd& q)
  {
    const Eigen::Isometry3d tool = sim.arm().toolPose(q);
    return ((base.deflectedMount(wrench) * tool).translation() - (base.nominalMount() * tool).translation()).norm();
  };
  // The same tool orientation, 0.2 m further out: the tilt moves the far one more.
  const Eigen::Isometry3d ref = sim.arm().toolPose(forward());
  auto placed = [&](double dx)
  {
    Eigen::Isometry3d t = ref;
    t.translation().x() += dx;
    const auto ik = sim.arm().inverseKinematics(t, forward());
    EXPECT_TRUE(ik.converged) << dx;
    return ik.q;
  };
  const Eigen::VectorXd near = placed(-0.1), far = placed(0.15);
  Vector6d tilt_only = Vector6d::Zero();
  tilt_only[4] = 8.0;
  EXPECT_GT(deviation(tilt_only, far), 1.2 * deviation(tilt_only, near));  // |r| 0.54 m -> 0.73 m
  EXPECT_NEAR(deviation(2 * w, near), 2 * deviation(w, near), 1e-12);
  EXPECT_GT(deviation(w, near), 0.0);
  // An external push deflects it too.
  Vector6d push = Vector6d::Zero();
  push[1] = 50.0;
  base.push(push, 1.0);
  sim.step();
  EXPECT_GT(sim.endEffectorDeviationM(), 0.005);
  sim.stepFor(1.1);
  EXPECT_LT(sim.endEffectorDeviationM(), 1e-9);
}

TEST(Simulator, HeldItemSlipsWhenAcceleratedBeyondTheGrip)
{
  SceneConfig scene;
  scene.sensors.grasp_offset_m = 0.0;
  Simulator probe(scene);
  const Eigen::Vector3d tool = probe.plannedToolPoseWorld().translation();
  GroceryParams juice;
  juice.name = "juice_box";
  juice.mass_kg = 1.06;
  juice.width_m = 0.07;
  juice.friction_coefficient = 0.6;
  scene.items.push_back({ juice, Eigen::Translation3d(tool) * Eigen::Quaterniond::Identity() });
  // Held with 0.5 N·m (9.1 N of grip): holds 2 x 0.6 x 9.1 = 10.9 N, just above its 10.4 N weight.
  Simulator sim(scene);
  sim.commandGripper(true, 0.5);
  sim.stepFor(1.0);
  ASSERT_EQ(sim.graspKind(), Simulator::GraspKind::ITEM);
  EXPECT_NEAR(sim.gripForceN(), 0.5 / 0.055, 1e-9);
  EXPECT_FALSE(sim.item("juice_box").dropped);
  // The item's weight shows in the efforts (what the weight estimator reads).
  // A fast move: its acceleration (the joint servo's 15 rad/s² limit, about 7 m/s² at the tool)
  // needs more than the grip holds.
  Eigen::VectorXd q = sim.q();
  q[0] += 1.2;
  ASSERT_EQ(sim.startTrajectory({ { q, 0.4 } }), "");
  sim.stepFor(0.5);
  EXPECT_TRUE(sim.item("juice_box").dropped);
  // The same move, slowly, with a firm grip: held.
  Simulator slow(scene);
  slow.commandGripper(true, 3.0);
  slow.stepFor(1.0);
  ASSERT_EQ(slow.startTrajectory({ { q, 3.0 } }), "");
  slow.stepFor(3.2);
  EXPECT_FALSE(slow.item("juice_box").dropped);
  EXPECT_TRUE(slow.item("juice_box").held);
}

TEST(Simulator, ItemRestingOnItsSupportNeitherSlipsNorLoadsTheArmUntilLifted)
{
  SceneConfig scene;
  scene.sensors.grasp_offset_m = 0.0;
  Simulator probe(scene);
  const Eigen::Isometry3d tool = probe.plannedToolPoseWorld();
  GroceryParams juice;
  juice.name = "juice_box";
  juice.mass_kg = 1.06;
  juice.width_m = 0.07;
  juice.friction_coefficient = 0.6;
  scene.items.push_back({ juice, Eigen::Translation3d(tool.translation()) * Eigen::Quaterniond::Identity(), true });
  Simulator empty(scene);
  empty.stepFor(0.5);
  // A light grip (0.1 N·m: 1.8 N, holding 2.2 N of its 10.4 N weight) on the item where it
  // rests: the table carries it, so it neither slips nor loads the arm.
  Simulator sim(scene);
  sim.commandGripper(true, 0.1);
  sim.stepFor(0.5);
  ASSERT_EQ(sim.graspKind(), Simulator::GraspKind::ITEM);
  EXPECT_FALSE(sim.item("juice_box").dropped);
  EXPECT_NEAR(sim.effort()[1], empty.effort()[1], 0.05);
  // Lifted 3 cm off it, the grip must hold the weight: it slips.
  Eigen::Isometry3d up = sim.armBaseWorld().inverse() * sim.plannedToolPoseWorld();
  up.translation().z() += 0.03;
  const auto ik = sim.arm().inverseKinematics(up, sim.q());
  ASSERT_TRUE(ik.converged);
  ASSERT_EQ(sim.startTrajectory({ { ik.q, 1.0 } }), "");
  sim.stepFor(1.2);
  EXPECT_TRUE(sim.item("juice_box").dropped);
  // With a firm grip it is carried, and its weight loads the shoulder.
  Simulator firm(scene);
  firm.commandGripper(true, 1.0);
  firm.stepFor(0.5);
  ASSERT_EQ(firm.startTrajectory({ { ik.q, 1.0 } }), "");
  firm.stepFor(1.5);
  EXPECT_FALSE(firm.item("juice_box").dropped);
  EXPECT_GT(std::fabs(firm.effort()[1] - empty.effort()[1]), 1.0);
}

TEST(Simulator, FragileItemIsDamagedByTooStrongAGrip)
{
  SceneConfig scene;
  scene.sensors.grasp_offset_m = 0.0;
  Simulator probe(scene);
  GroceryParams orange;
  orange.name = "orange";
  orange.mass_kg = 0.14;
  orange.width_m = 0.072;
  orange.grip_force_limit_n = 30.0;
  scene.items.push_back(
      { orange, Eigen::Translation3d(probe.plannedToolPoseWorld().translation()) * Eigen::Quaterniond::Identity() });
  Simulator gentle(scene);
  gentle.commandGripper(true, 1.0);  // 18 N
  gentle.stepFor(1.0);
  EXPECT_FALSE(gentle.item("orange").damaged);
  Simulator hard(scene);
  hard.commandGripper(true, 10.0);  // 182 N
  hard.stepFor(1.0);
  EXPECT_TRUE(hard.item("orange").damaged);
}

TEST(Simulator, EStopPressedByTheToolLatches)
{
  SceneConfig scene;
  Simulator probe(scene);
  const Eigen::Isometry3d tool = probe.plannedToolPoseWorld();
  EStopSpec spec;
  spec.params = EStopParams();
  spec.axis_out_world = -tool.linear().col(0);  // facing the tool
  spec.cap_world = tool.translation() + 0.005 * tool.linear().col(0);
  scene.estops.push_back(spec);
  Simulator sim(scene);
  // Push 12 mm along the tool's x: past the latch (5.5 mm) onto the end stop (10 mm).
  Eigen::Isometry3d target = sim.armBaseWorld().inverse() * tool;
  target.translate(Eigen::Vector3d(0.0125, 0, 0));
  const auto ik = sim.arm().inverseKinematics(target, sim.q());
  ASSERT_TRUE(ik.converged);
  ASSERT_EQ(sim.startTrajectory({ { ik.q, 2.0 } }), "");
  sim.stepFor(2.5);
  EXPECT_TRUE(sim.estop("estop").isLatched());
  EXPECT_EQ(sim.damageEvents(), 0);
}

TEST(Simulator, DeterministicForASeedAndNoisy)
{
  auto run = [](uint64_t seed)
  {
    ValveRig rig(1.0, 0.05);
    rig.scene.seed = seed;
    rig.sim = std::make_unique<Simulator>(rig.scene);
    rig.graspHeadOn();
    rig.twistWrist(-0.5, 1.0);
    std::vector<double> trace;
    for (int i = 0; i < 600; ++i)
    {
      rig.sim->step();
      trace.push_back(rig.sim->reading().effort_nm[5]);
    }
    return trace;
  };
  const auto a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Simulator, InjectedFaultsShowInTheReadings)
{
  SceneConfig scene;
  scene.sensors.effort_noise_nm = 0.0;
  auto fault = [](Fault::Type type, double start_s, double duration_s, int joint = -1, double magnitude = 0.0)
  {
    Fault f;
    f.type = type;
    f.start_s = start_s;
    f.duration_s = duration_s;
    f.joint = joint;
    f.magnitude = magnitude;
    return f;
  };
  const Fault spike = fault(Fault::Type::EFFORT_SPIKE, 0.1, 0.05, 5, 40.0);
  const Fault nan = fault(Fault::Type::NAN_READING, 0.2, 0.01, 1);
  const Fault stale = fault(Fault::Type::STALE_JOINT_STATE, 0.3, 0.1);
  const Fault missing = fault(Fault::Type::MISSING_JOINT_STATE, 0.5, 0.1);
  const Fault planner = fault(Fault::Type::PLANNER_FAILURE, 0.7, 0.1);
  scene.faults = { spike, nan, stale, missing, planner };
  Simulator sim(scene);
  const double normal6 = sim.reading().effort_nm[5];
  sim.stepFor(0.12);
  EXPECT_NEAR(sim.reading().effort_nm[5], normal6 + 40.0, 1e-6);
  sim.stepFor(0.085);  // t = 0.205
  EXPECT_TRUE(std::isnan(sim.reading().effort_nm[1]));
  EXPECT_FALSE(std::isnan(sim.reading().effort_nm[2]));
  sim.stepFor(0.1);  // t = 0.305: stale
  const double stamp = sim.reading().stamp_s;
  sim.stepFor(0.05);
  EXPECT_DOUBLE_EQ(sim.reading().stamp_s, stamp);
  EXPECT_TRUE(sim.reading().published);
  sim.stepFor(0.2);  // t = 0.555: missing
  EXPECT_FALSE(sim.reading().published);
  sim.stepFor(0.2);  // t = 0.755
  EXPECT_TRUE(sim.plannerFailure());
  EXPECT_TRUE(sim.reading().published);
  EXPECT_NEAR(sim.reading().stamp_s, sim.now(), 1e-12);
}

TEST(TrajectoryExecutor, RejectsBadGoalsWithTheReason)
{
  SceneConfig scene;
  Simulator sim(scene);
  Eigen::VectorXd q = sim.q();
  Eigen::VectorXd bad = q;
  bad[2] = std::nan("");
  EXPECT_THAT(sim.startTrajectory({ { bad, 1.0 } }), HasSubstr("joint3 is not a number"));
  bad = q;
  bad[1] = 3.5;
  EXPECT_THAT(sim.startTrajectory({ { bad, 5.0 } }), HasSubstr("joint2 = 3.5"));
  bad = q;
  bad[0] += 2.0;
  EXPECT_THAT(sim.startTrajectory({ { bad, 0.2 } }), HasSubstr("above its limit"));
  EXPECT_THAT(sim.startTrajectory({ { q.head(5), 1.0 } }), HasSubstr("has 5 joint positions"));
  EXPECT_THAT(sim.startTrajectory({}), HasSubstr("no points"));
  EXPECT_EQ(sim.executor().state(), TrajectoryExecutor::State::IDLE);
  // A good one runs, reports progress, and can be cancelled: the arm then holds.
  Eigen::VectorXd good = q;
  good[0] += 0.5;
  ASSERT_EQ(sim.startTrajectory({ { good, 2.0 } }), "");
  sim.stepFor(1.0);
  EXPECT_NEAR(sim.executor().progress(sim.now()), 0.5, 0.01);
  sim.executor().cancel();
  const double j1 = sim.q()[0];
  sim.stepFor(0.5);
  EXPECT_NEAR(sim.q()[0], j1, 0.02);
  EXPECT_EQ(sim.executor().state(), TrajectoryExecutor::State::CANCELED);
}

namespace
{
/// The largest |true joint position − target| over the arm's joints, rad.
double largestJointErrorRad(const Simulator& sim, const Eigen::VectorXd& target)
{
  return (sim.q() - target).cwiseAbs().maxCoeff();
}
}  // namespace

TEST(TrajectoryExecutor, SucceedsWhenTheArmHasArrivedNotWhenTheSetpointTimeHasPassed)
{
  SceneConfig scene;
  // Readings five times the tolerance off: arrival is judged on the true joint positions.
  scene.sensors.position_noise_rad = 0.05;
  Simulator sim(scene);
  // A 50 mrad nudge of joint1 in 60 ms: the servo's 15 rad/s² acceleration limit leaves the
  // arm about 20 mrad short when the setpoint reaches the target.
  Eigen::VectorXd target = sim.q();
  target[0] += 0.05;
  ASSERT_EQ(sim.startTrajectory({ { target, 0.06 } }), "");
  const double end_s = sim.now() + 0.06;
  while (sim.now() < end_s + 0.5 * sim.dt())
    sim.step();
  EXPECT_GT(largestJointErrorRad(sim, target), 0.01);
  EXPECT_EQ(sim.executor().state(), TrajectoryExecutor::State::RUNNING);
  EXPECT_LT(sim.executor().progress(sim.now()), 1.0);

  double error_before_last_step_rad = largestJointErrorRad(sim, target);
  while (sim.executor().isActive() && sim.now() < end_s + 1.0)
  {
    error_before_last_step_rad = largestJointErrorRad(sim, target);
    sim.step();
  }
  ASSERT_EQ(sim.executor().state(), TrajectoryExecutor::State::SUCCEEDED) << sim.executor().abortReason();
  EXPECT_LE(largestJointErrorRad(sim, target), 0.01);
  EXPECT_GT(error_before_last_step_rad, 0.01);  // it succeeded at the first step within the tolerance
  EXPECT_DOUBLE_EQ(sim.executor().progress(sim.now()), 1.0);
  // This short move settles without leaving the tolerance band again.
  for (int i = 0; i < 100; ++i)
  {
    sim.step();
    EXPECT_LE(largestJointErrorRad(sim, target), 0.01) << "at t = " << sim.now() << " s";
  }
}

TEST(TrajectoryExecutor, AbortsWithTheReasonWhenTheArmHasNotArrivedHalfASecondAfterTheEnd)
{
  SceneConfig scene;
  // A drive too weak to follow (0.5 rad/s²): when the setpoint reaches joint1's target after
  // 1 s the arm has come a quarter of the way, and half a second later it is still 0.4 rad short.
  scene.acceleration_limit_rad_s2 = 0.5;
  Simulator sim(scene);
  Eigen::VectorXd target = sim.q();
  target[0] += 1.0;
  ASSERT_EQ(sim.startTrajectory({ { target, 1.0 } }), "");
  const double end_s = sim.now() + 1.0;
  while (sim.executor().isActive() && sim.now() < end_s + 2.0)
    sim.step();
  EXPECT_EQ(sim.executor().state(), TrajectoryExecutor::State::ABORTED);
  EXPECT_NEAR(sim.now(), end_s + 0.5, 1.5 * sim.dt());
  EXPECT_GT(std::fabs(sim.q()[0] - target[0]), 0.3);
  EXPECT_THAT(sim.executor().abortReason(), HasSubstr("not arrived"));
  EXPECT_EQ(sim.executor().abortCause(), TrajectoryExecutor::AbortCause::NOT_ARRIVED);
  EXPECT_THAT(sim.executor().abortReason(), HasSubstr("joint1"));
  EXPECT_THAT(sim.executor().abortReason(), ::testing::Not(HasSubstr("joint2")));  // only joints out of tolerance
  EXPECT_LT(sim.executor().progress(sim.now()), 1.0);
}

TEST(TrajectoryExecutor, ArrivalCriteriaAreConfigurableAndJudgedOnTheGivenPositions)
{
  const ArmModel arm = ArmModel::z1();
  const Eigen::VectorXd q0 = forward();
  Eigen::VectorXd goal = q0;
  goal[0] += 0.3;
  Eigen::VectorXd q_des, qd_des;
  EXPECT_DOUBLE_EQ(TrajectoryExecutor(arm).arrivalCriteria().tolerance_rad, 0.01);
  EXPECT_DOUBLE_EQ(TrajectoryExecutor(arm).arrivalCriteria().settle_timeout_s, 0.5);

  TrajectoryExecutor ex(arm, { 0.05, 0.2 });
  ASSERT_EQ(ex.start({ { goal, 1.0 } }, q0, 10.0), "");
  // At the goal before its time: not done, the setpoint is still on its way.
  ex.observe(10.5, goal);
  EXPECT_EQ(ex.state(), TrajectoryExecutor::State::RUNNING);
  Eigen::VectorXd q = goal;
  q[0] -= 0.06;  // outside 0.05
  ex.observe(11.0, q);
  ex.observe(11.19, q);
  EXPECT_EQ(ex.state(), TrajectoryExecutor::State::RUNNING);
  // While it settles the setpoint holds the final point.
  ex.setpoint(11.19, q_des, qd_des);
  EXPECT_EQ(q_des, goal);
  EXPECT_EQ(qd_des, Eigen::VectorXd::Zero(6));
  EXPECT_LT(ex.progress(11.19), 1.0);
  EXPECT_GT(ex.progress(11.19), 0.999);
  q[0] = goal[0] - 0.04;  // inside 0.05, outside the default 0.01
  ex.observe(11.195, q);
  EXPECT_EQ(ex.state(), TrajectoryExecutor::State::SUCCEEDED);
  EXPECT_DOUBLE_EQ(ex.progress(11.195), 1.0);

  // Not there 0.2 s after the end: aborted, naming the joints out of tolerance (a NaN is).
  ASSERT_EQ(ex.start({ { goal, 1.0 } }, q0, 20.0), "");
  q = goal;
  q[0] -= 0.06;
  q[4] = std::nan("");
  q[5] += 0.049;
  ex.observe(21.19, q);
  EXPECT_EQ(ex.state(), TrajectoryExecutor::State::RUNNING);
  ex.observe(21.21, q);
  EXPECT_EQ(ex.state(), TrajectoryExecutor::State::ABORTED);
  EXPECT_THAT(ex.abortReason(), HasSubstr("joint1 at "));
  EXPECT_THAT(ex.abortReason(), HasSubstr("-0.060000 rad from its target"));
  EXPECT_THAT(ex.abortReason(), HasSubstr("joint5 at "));
  EXPECT_THAT(ex.abortReason(), HasSubstr("nan rad"));
  EXPECT_THAT(ex.abortReason(), ::testing::Not(HasSubstr("joint6")));
  EXPECT_THAT(ex.abortReason(), HasSubstr("tolerance 0.050000 rad"));
  EXPECT_LT(ex.progress(21.21), 1.0);

  // A cancel while the arm settles (a strategy's condition fired) ends the goal first.
  ASSERT_EQ(ex.start({ { goal, 1.0 } }, q0, 30.0), "");
  ex.observe(31.1, q0);
  ex.cancel();
  ex.observe(31.3, q0);
  EXPECT_EQ(ex.state(), TrajectoryExecutor::State::CANCELED);

  EXPECT_THROW(ex.setArrivalCriteria({ 0.0, 0.5 }), std::invalid_argument);
  EXPECT_THROW(ex.setArrivalCriteria({ 0.01, -1.0 }), std::invalid_argument);
  EXPECT_THROW(ex.setArrivalCriteria({ std::nan(""), 0.5 }), std::invalid_argument);
  EXPECT_THROW(ex.observe(31.4, q0.head(5)), std::invalid_argument);

  // From the scene, for the simulator's executor.
  SceneConfig scene;
  scene.trajectory_arrival = { 0.05, 0.2 };
  Simulator sim(scene);
  EXPECT_DOUBLE_EQ(sim.executor().arrivalCriteria().tolerance_rad, 0.05);
  scene.trajectory_arrival.settle_timeout_s = std::numeric_limits<double>::infinity();
  try
  {
    Simulator bad(scene);
    FAIL() << "an infinite settle timeout was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("settle timeout is inf s"));
  }
}

TEST(Scene, LoadsTheShippedSceneAndRejectsBadKeys)
{
  const std::string dir = std::string(ABT_SOURCE_DIR) + "/config";
  SceneConfig c = loadScene(dir + "/scenes/needle_valve.yaml");
  ASSERT_EQ(c.valves.size(), 1u);
  EXPECT_EQ(c.valves[0].params.name, "needle_valve");
  EXPECT_NEAR(c.valves[0].params.seat_contact_rad, 30 * M_PI / 180, 1e-12);
  EXPECT_NEAR(c.valves[0].rotation_from_closed_rad, 6.0, 1e-12);
  EXPECT_FALSE(c.valves[0].rotation_known);
  ASSERT_EQ(c.tags.size(), 1u);
  EXPECT_EQ(c.tags[0].attached_to, "needle_valve");
  for (const char* f : { "needle_valve", "globe_valve" })
    EXPECT_NO_THROW(loadValveParams(dir + "/devices/" + f + ".yaml"));
  for (const char* f : { "groceries", "estop", "globe_valve" })
    EXPECT_NO_THROW(Simulator(loadScene(dir + "/scenes/" + f + ".yaml"))) << f;
  const SceneConfig groceries = loadScene(dir + "/scenes/groceries.yaml");
  EXPECT_EQ(groceries.items.size(), 4u);
  EXPECT_EQ(groceries.tags.size(), 4u);
  EXPECT_TRUE(groceries.basket.contains(groceries.basket.position_world + Eigen::Vector3d(0.1, 0.05, 0.02)));
  EXPECT_FALSE(groceries.basket.contains(groceries.basket.position_world + Eigen::Vector3d(0.2, 0, 0.02)));
  EXPECT_NO_THROW(loadEStopParams(dir + "/devices/estop.yaml"));
  for (const char* f : { "plastic_bottle", "juice_box", "orange", "toy_banana" })
    EXPECT_NO_THROW(loadGroceryParams(dir + "/devices/" + std::string(f) + ".yaml"));

  const std::string bad = ::testing::TempDir() + "/bad_scene.yaml";
  std::ofstream(bad) << "dt_s: 0.002\nvalves:\n  - {file: nope.yaml}\n";
  try
  {
    loadScene(bad);
    FAIL();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("nope.yaml: cannot open the file"));
  }
  std::ofstream(bad) << "dt_s: 0.002\nsede: 3\n";
  try
  {
    loadScene(bad);
    FAIL();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("unknown key 'sede'"));
  }
  std::ofstream(bad) << "tags:\n  - {id: 900}\n";
  EXPECT_THROW(loadScene(bad), std::runtime_error);
  std::ofstream(bad) << "faults:\n  - {type: gremlins}\n";
  EXPECT_THROW(loadScene(bad), std::runtime_error);
}

TEST(Scene, ReadsObstaclesForThePlannerAndRejectsBadOnes)
{
  const std::string dir = std::string(ABT_SOURCE_DIR) + "/config";
  const SceneConfig c = loadScene(dir + "/scenes/needle_valve.yaml");
  ASSERT_EQ(c.obstacles.size(), 3u);
  EXPECT_EQ(c.obstacles[0].name, "needle_valve_stem");
  EXPECT_EQ(c.obstacles[0].shape, ObstacleSpec::Shape::CYLINDER);
  // rpy (0, π/2, 0) turns the cylinder's axis (z) onto world x, the valve's axis.
  EXPECT_TRUE((c.obstacles[0].pose_world.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-4));
  EXPECT_EQ(c.obstacles[2].name, "wall");
  EXPECT_TRUE(c.obstacles[2].size_m.isApprox(Eigen::Vector3d(0.05, 1.2, 1.2)));

  const std::string bad = ::testing::TempDir() + "/bad_obstacles.yaml";
  auto error = [&](const std::string& obstacle)
  {
    std::ofstream(bad) << "obstacles:\n  - " << obstacle << "\n";
    try
    {
      loadScene(bad);
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("{name: w, shape: cone}"), HasSubstr("obstacles[0]: 'shape' must be box, cylinder or sphere"));
  EXPECT_THAT(error("{shape: box, size_m: [1, 1, 1]}"), HasSubstr("obstacles[0]: 'name' is missing"));
  EXPECT_THAT(error("{name: w, shape: box, size_m: [1, 0, 1]}"), HasSubstr("3 positive edge lengths"));
  EXPECT_THAT(error("{name: w, shape: sphere}"), HasSubstr("'radius_m' must be a positive number"));
  EXPECT_THAT(error("{name: w, shape: sphere, radius_m: 0.1, colour: red}"), HasSubstr("unknown key 'colour'"));
}
