// DevicePerception in lockstep: request, poll, the simulated latency, the dropout and
// wrong-detection faults, an unknown device, cancel; on the shipped scenes with the arm
// looking at the device.

#include <gtest/gtest.h>

#include <cmath>

#include "adaptive_bt/lockstep/lockstep_host.h"
#include "adaptive_bt/lockstep/sim_device_perception.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/sim_camera/camera_scene.h"

namespace adaptive_bt
{
void PrintTo(DevicePerception::State state, std::ostream* os)
{
  *os << toStr(state);
}

namespace
{
using lockstep::SimDevicePerception;
using State = DevicePerception::State;

sim::SceneConfig sceneLookingAt(const std::string& file, double distance_m)
{
  sim::SceneConfig scene = sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/" + file);
  const auto devices = sim::sceneDevices(scene);
  EXPECT_FALSE(devices.empty());
  const sim::SceneDevice& d = devices.front();
  // Where the camera should be, in the arm base frame: out along the device axis, looking
  // at the hub; then the tool pose that puts it there, by inverse kinematics.
  sim::Simulator probe(scene);
  const Eigen::Isometry3d base_T_world = probe.armBaseWorld().inverse();
  const Eigen::Vector3d hub = base_T_world * d.world_T_device.translation();
  const Eigen::Vector3d axis = base_T_world.linear() * d.world_T_device.linear().col(2);
  const Eigen::Isometry3d base_T_camera = sim::opticalFrameLookingAt(hub + distance_m * axis, hub);
  const Eigen::Isometry3d link06_T_camera = scene.camera.parentToOptical();
  const Eigen::Isometry3d target =
      base_T_camera * link06_T_camera.inverse() * Eigen::Translation3d(scene.arm.toolOffset());
  const auto ik = scene.arm.inverseKinematics(target, probe.q());
  EXPECT_TRUE(ik.converged) << "no arm pose puts the camera " << distance_m << " m in front of " << d.name
                            << " (position error " << ik.position_error_m << " m)";
  scene.q_initial = ik.q;
  return scene;
}

/// Steps until the request is answered; returns the simulated seconds it took.
double pollUntilAnswered(sim::Simulator& sim, SimDevicePerception& perception, double limit_s = 1.0)
{
  const double start = sim.now();
  while (perception.state() == State::PENDING && sim.now() - start < limit_s)
  {
    sim.step();
    perception.update();
  }
  return sim.now() - start;
}

/// The true device frame in the arm's (deflected) base frame.
Eigen::Isometry3d trueDeviceInBase(sim::Simulator& sim, const sim::SceneDevice& d)
{
  const Eigen::Isometry3d world_T_base = sim.toolPoseWorld() * sim.arm().toolPose(sim.q()).inverse();
  return world_T_base.inverse() * d.world_T_device;
}

TEST(LockstepPerceptionTest, TheNeedleValveIsFoundWhereItIsWithItsHandleAngle)
{
  auto sim = std::make_shared<sim::Simulator>(sceneLookingAt("needle_valve.yaml", 0.4));
  SimDevicePerception perception(sim);
  sim->stepFor(0.2);  // settle
  ASSERT_EQ(perception.request("needle_valve"), "");
  EXPECT_EQ(perception.state(), State::PENDING);
  pollUntilAnswered(*sim, perception);
  ASSERT_EQ(perception.state(), State::SUCCEEDED) << perception.result().message;
  const DeviceObservation& obs = perception.result();
  EXPECT_TRUE(obs.found);
  EXPECT_EQ(obs.device, "needle_valve");
  ASSERT_FALSE(obs.tags.empty());
  EXPECT_EQ(obs.tags.front().id, 3);
  const auto devices = sim::sceneDevices(sim->config());
  const Eigen::Isometry3d truth = trueDeviceInBase(*sim, devices.front());
  EXPECT_LT((obs.pose_base.translation() - truth.translation()).norm(), 0.01)
      << "perceived " << obs.pose_base.translation().transpose() << ", truly " << truth.translation().transpose();
  EXPECT_NEAR(obs.handle_symmetry_rad, M_PI, 1e-12);
  EXPECT_LT(
      perception::angleDistanceModulo(obs.handle_angle_rad, sim->valve("needle_valve").angle(), M_PI) * 180 / M_PI, 3.0)
      << "perceived " << obs.handle_angle_rad << " rad, the valve is at " << sim->valve("needle_valve").angle();
  EXPECT_GT(obs.quality, 0.3);
  EXPECT_LE(obs.quality, 1.0);
}

TEST(LockstepPerceptionTest, TheGlobeValvesWheelIsMeasuredModuloItsSpokes)
{
  auto sim = std::make_shared<sim::Simulator>(sceneLookingAt("globe_valve.yaml", 0.45));
  SimDevicePerception perception(sim);
  ASSERT_EQ(perception.request("globe_valve"), "");
  pollUntilAnswered(*sim, perception);
  ASSERT_EQ(perception.state(), State::SUCCEEDED) << perception.result().message;
  EXPECT_NEAR(perception.result().handle_symmetry_rad, 2 * M_PI / 3, 1e-12);
  EXPECT_LT(perception::angleDistanceModulo(perception.result().handle_angle_rad, sim->valve("globe_valve").angle(),
                                            2 * M_PI / 3) *
                180 / M_PI,
            3.0);
}

TEST(LockstepPerceptionTest, TheEStopIsFoundWithoutAnAngle)
{
  auto sim = std::make_shared<sim::Simulator>(sceneLookingAt("estop.yaml", 0.4));
  SimDevicePerception perception(sim);
  ASSERT_EQ(perception.request("estop"), "");
  pollUntilAnswered(*sim, perception);
  ASSERT_EQ(perception.state(), State::SUCCEEDED) << perception.result().message;
  EXPECT_EQ(perception.result().handle_symmetry_rad, 0.0) << "a round head has no angle";
  const auto devices = sim::sceneDevices(sim->config());
  EXPECT_LT(
      (perception.result().pose_base.translation() - trueDeviceInBase(*sim, devices.front()).translation()).norm(),
      0.015);
}

TEST(LockstepPerceptionTest, TheAnswerComesAfterTheNextFrameAndTheProcessingTime)
{
  auto sim = std::make_shared<sim::Simulator>(sceneLookingAt("needle_valve.yaml", 0.4));
  SimDevicePerception perception(sim);
  const auto& cam = sim->config().camera;
  const double frame_s = 1.0 / cam.rate_hz;
  for (double wait_s : { 0.01, 0.05, 0.101 })
  {
    sim->stepFor(wait_s);
    const double asked = sim->now();
    ASSERT_EQ(perception.request("needle_valve"), "");
    EXPECT_GE(perception.exposureTime(), asked - 1e-9);
    EXPECT_LT(perception.exposureTime(), asked + frame_s + 1e-9);
    EXPECT_NEAR(perception.answerTime(), perception.exposureTime() + cam.processing_s, 1e-12);
    // Still pending one step before the answer is due.
    while (sim->now() + sim->dt() < perception.answerTime() - 1e-9)
    {
      sim->step();
      perception.update();
      ASSERT_EQ(perception.state(), State::PENDING) << "at " << sim->now() << " s, due " << perception.answerTime();
    }
    pollUntilAnswered(*sim, perception);
    EXPECT_EQ(perception.state(), State::SUCCEEDED) << perception.result().message;
    const double latency = sim->now() - asked;
    EXPECT_GE(latency, cam.processing_s - 1e-9);
    EXPECT_LE(latency, frame_s + cam.processing_s + sim->dt() + 1e-9);
    EXPECT_NEAR(perception.result().stamp_s, perception.exposureTime(), sim->dt() + 1e-9);
  }
}

TEST(LockstepPerceptionTest, AnUnknownDeviceIsRefusedNamingItAndTheKnownOnes)
{
  auto sim = std::make_shared<sim::Simulator>(sceneLookingAt("needle_valve.yaml", 0.4));
  SimDevicePerception perception(sim);
  const std::string error = perception.request("ball_valve");
  EXPECT_NE(error.find("'ball_valve'"), std::string::npos) << error;
  EXPECT_NE(error.find("needle_valve"), std::string::npos) << error;
  EXPECT_EQ(perception.state(), State::IDLE);
}

TEST(LockstepPerceptionTest, APerceptionDropoutFailsTheRequest)
{
  sim::SceneConfig scene = sceneLookingAt("needle_valve.yaml", 0.4);
  sim::Fault dropout;
  dropout.type = sim::Fault::Type::PERCEPTION_DROPOUT;
  dropout.start_s = 0.5;
  dropout.duration_s = 0.5;
  scene.faults.push_back(dropout);
  auto sim = std::make_shared<sim::Simulator>(scene);
  SimDevicePerception perception(sim);
  sim->stepFor(0.6);
  ASSERT_EQ(perception.request("needle_valve"), "");
  pollUntilAnswered(*sim, perception);
  EXPECT_EQ(perception.state(), State::FAILED);
  EXPECT_FALSE(perception.result().found);
  EXPECT_NE(perception.result().message.find("dropout"), std::string::npos) << perception.result().message;
  // After the fault, the next request succeeds.
  sim->stepFor(0.5);
  ASSERT_EQ(perception.request("needle_valve"), "");
  pollUntilAnswered(*sim, perception);
  EXPECT_EQ(perception.state(), State::SUCCEEDED) << perception.result().message;
}

TEST(LockstepPerceptionTest, AWrongDetectionReportsAWrongPoseThenAWrongId)
{
  sim::SceneConfig scene = sceneLookingAt("needle_valve.yaml", 0.4);
  scene.faults.push_back(sim::Fault { sim::Fault::Type::WRONG_DETECTION, 0.0, 10.0 });
  auto sim = std::make_shared<sim::Simulator>(scene);
  SimDevicePerception perception(sim);
  const auto devices = sim::sceneDevices(sim->config());

  ASSERT_EQ(perception.request("needle_valve"), "");
  pollUntilAnswered(*sim, perception);
  ASSERT_EQ(perception.state(), State::SUCCEEDED) << perception.result().message;
  const double off_m =
      (perception.result().pose_base.translation() - trueDeviceInBase(*sim, devices.front()).translation()).norm();
  EXPECT_GT(off_m, 0.05) << "the wrong pose should move the device by about 10 cm";

  ASSERT_EQ(perception.request("needle_valve"), "");
  pollUntilAnswered(*sim, perception);
  EXPECT_EQ(perception.state(), State::FAILED);
  EXPECT_NE(perception.result().message.find("none of the tags"), std::string::npos) << perception.result().message;
}

TEST(LockstepPerceptionTest, TheFaultTypeParsesFromTheScene)
{
  EXPECT_EQ(sim::faultTypeFromString("wrong_detection"), sim::Fault::Type::WRONG_DETECTION);
  try
  {
    sim::faultTypeFromString("wrong_detections");
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("wrong_detection"), std::string::npos) << e.what();
  }
}

TEST(LockstepPerceptionTest, CancelStopsAPendingRequest)
{
  auto sim = std::make_shared<sim::Simulator>(sceneLookingAt("needle_valve.yaml", 0.4));
  SimDevicePerception perception(sim);
  sim->stepFor(0.01);
  ASSERT_EQ(perception.request("needle_valve"), "");
  perception.cancel();
  EXPECT_EQ(perception.state(), State::CANCELED);
  sim->stepFor(0.2);
  perception.update();
  EXPECT_EQ(perception.state(), State::CANCELED);
}

TEST(LockstepPerceptionTest, TheHostOffersPerceptionAndTakesTheImageAsItSteps)
{
  auto catalog = std::make_shared<PluginCatalog>();
  addShippedPlugins(*catalog);
  lockstep::LockstepHost host(sceneLookingAt("needle_valve.yaml", 0.4), catalog);
  DevicePerception* perception = host.resources().find<DevicePerception>();
  ASSERT_NE(perception, nullptr);
  ASSERT_EQ(perception->request("needle_valve"), "");
  Tree tree = host.factory().createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><AlwaysSuccess/></BehaviorTree></root>)");
  for (int i = 0; i < 100 && perception->state() == State::PENDING; ++i)
    host.step(tree);
  EXPECT_EQ(perception->state(), State::SUCCEEDED) << perception->result().message;
}

}  // namespace
}  // namespace adaptive_bt
