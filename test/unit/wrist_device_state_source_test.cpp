// The valve's rotation under ROS from the grasped wrist (WristDeviceStateSource): joint-state
// messages as the hardware nodelet publishes them, from the simulator turning a grasped valve,
// go through the executor's RosJointStateSource; the source follows the valve's true rotation
// while the gripper holds and stands still while it does not. No master is needed.

#include "resources/wrist_device_state_source.h"

#include <gtest/gtest.h>

#include <boost/make_shared.hpp>

#include "adaptive_bt/lockstep/lockstep_host.h"
#include "adaptive_bt/sim/scene.h"
#include "resources/ros_joint_state_source.h"

using namespace adaptive_bt;
using adaptive_bt::nodelets::RosJointStateSource;
using adaptive_bt::nodelets::WristDeviceStateSource;

namespace
{
/// A gripper whose grasp the test sets (what RosGripperControl reports from its last result).
class HeldGripper : public GripperControl
{
public:
  std::string command(bool, double) override { return ""; }
  bool isGrasping() const override { return holding; }
  double position() const override { return 0.0; }
  bool holding = true;
};

std::vector<std::string> z1JointNames()
{
  const sim::ArmModel z1 = sim::ArmModel::z1();
  std::vector<std::string> names;
  for (const auto& j : z1.joints())
    names.push_back(j.name);
  return names;
}

/// The simulator's reading as the hardware nodelet's joint_states message (gripper first, to
/// show the order does not matter).
sensor_msgs::JointState::ConstPtr toMessage(const sim::Simulator::JointReading& r)
{
  auto m = boost::make_shared<sensor_msgs::JointState>();
  m->header.stamp = ros::Time(r.stamp_s);
  const size_t n = r.names.size();
  for (size_t i = 0; i < n; ++i)
  {
    const size_t k = (i + n - 1) % n;  // the last (the gripper) first
    m->name.push_back(r.names[k]);
    m->position.push_back(r.position_rad[Eigen::Index(k)]);
  }
  return m;
}

struct WristFixture : ::testing::Test
{
  WristFixture()
  {
    scene = sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml");
    scene.valves[0].rotation_from_closed_rad = 3.0;  // room to turn without reaching the seat
  }

  sim::SceneConfig scene;
};
}  // namespace

TEST_F(WristFixture, FollowsTheGraspedValveAndStandsStillWhileOpen)
{
  lockstep::LockstepHost host(scene, std::make_shared<PluginCatalog>());
  ASSERT_TRUE(host.graspValveHubHeadOn("needle_valve"));
  sim::Simulator& sim = host.simulator();
  auto joint_states = std::make_shared<RosJointStateSource>();
  auto gripper = std::make_shared<HeldGripper>();
  WristDeviceStateSource source(
      joint_states, gripper, z1JointNames(),
      sim::WristValveTracker(sim::ArmModel::z1(), sim::valveAxisInArmBase(scene, "needle_valve")));
  EXPECT_LT(source.latest().stamp_s, 0.0) << "no reading before the first joint state";

  // Tighten: joint6 turns by -0.6 rad (the trees' direction -1 closes) in 2 s, the valve with it.
  const double valve_start_rad = sim.valve("needle_valve").angle();
  Eigen::VectorXd target = sim.reading().position_rad.head(Eigen::Index(sim.arm().dof()));
  target[5] -= 0.6;
  ASSERT_EQ(sim.startTrajectory({ { target, 2.0 } }), "");
  for (int i = 0; i < 3000 && sim.executor().isActive(); ++i)
  {
    sim.step();
    joint_states->update(toMessage(sim.reading()));
    ASSERT_NEAR(source.latest().stamp_s, sim.reading().stamp_s, 1e-6);
  }
  sim.stepFor(0.2);
  joint_states->update(toMessage(sim.reading()));
  const double valve_turned_rad = sim.valve("needle_valve").angle() - valve_start_rad;
  ASSERT_GT(valve_turned_rad, 0.5) << "the simulated valve should have turned with the wrist";
  const double tracked_rad = source.latest().rotation_rad;
  EXPECT_NEAR(tracked_rad, valve_turned_rad, 0.01) << "measured through the wrist vs the simulator's truth";

  // Open: the wrist winds back by 0.4 rad, the handle does not turn, and neither does the reading.
  gripper->holding = false;
  auto open = boost::make_shared<sensor_msgs::JointState>(*toMessage(sim.reading()));
  for (int i = 1; i <= 40; ++i)
  {
    auto m = boost::make_shared<sensor_msgs::JointState>(*open);
    m->header.stamp = open->header.stamp + ros::Duration(0.002 * i);
    for (size_t k = 0; k < m->name.size(); ++k)
      if (m->name[k] == "joint6")
        m->position[k] += 0.01 * i;
    joint_states->update(m);
    EXPECT_DOUBLE_EQ(source.latest().rotation_rad, tracked_rad);
  }

  // Held again (the regrasp): turning on counts from where it stands, not from where it opened.
  // Read on every message, as the runtime samples every new reading during an attempt; the
  // step into the first held reading is not counted (the jaws closed somewhere within it).
  gripper->holding = true;
  auto last = boost::make_shared<sensor_msgs::JointState>(*joint_states->message());
  for (int i = 1; i <= 20; ++i)
  {
    auto m = boost::make_shared<sensor_msgs::JointState>(*last);
    m->header.stamp = last->header.stamp + ros::Duration(0.002 * i);
    for (size_t k = 0; k < m->name.size(); ++k)
      if (m->name[k] == "joint6")
        m->position[k] -= 0.01 * i;
    joint_states->update(m);
    source.latest();
  }
  EXPECT_NEAR(source.latest().rotation_rad, tracked_rad + 0.19, 1e-6);
}

TEST_F(WristFixture, AJointStateWithoutAnArmJointIsAnError)
{
  auto joint_states = std::make_shared<RosJointStateSource>();
  WristDeviceStateSource source(
      joint_states, std::make_shared<HeldGripper>(), z1JointNames(),
      sim::WristValveTracker(sim::ArmModel::z1(), sim::valveAxisInArmBase(scene, "needle_valve")));
  auto m = boost::make_shared<sensor_msgs::JointState>();
  m->header.stamp = ros::Time(1.0);
  m->name = { "joint1", "joint2", "joint3", "joint4", "joint5" };
  m->position = { 0, 0, 0, 0, 0 };
  joint_states->update(m);
  try
  {
    source.latest();
    FAIL() << "expected an error";
  }
  catch (const RuntimeError& e)
  {
    EXPECT_NE(std::string(e.what()).find("no position of joint6"), std::string::npos) << e.what();
  }
}

TEST_F(WristFixture, AnUnknownValveNamesTheScenesValves)
{
  try
  {
    sim::valveAxisInArmBase(scene, "gate_valve");
    FAIL() << "expected an error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("no valve named 'gate_valve'; its valves: needle_valve"), std::string::npos)
        << e.what();
  }
}
