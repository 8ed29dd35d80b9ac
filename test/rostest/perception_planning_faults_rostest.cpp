// The scene's perception and planning faults act on the ROS path as in lockstep
// (lockstep_perception_test, sim_motion_planner_test): needle_valve_faults.yaml schedules a
// perception dropout over [0, 10) s, wrong detections over [10, 14) s and planner failures over
// [14, 17) s of simulated time, with the camera looking at the valve from the start. The test
// asks RosDevicePerception and RosMotionPlanner in each window, then after the last.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <memory>

#include "adaptive_bt/PerceiveDeviceAction.h"
#include "adaptive_bt/PlanMotionAction.h"
#include "adaptive_bt/nodelets/ros_device_perception.h"
#include "adaptive_bt/nodelets/ros_motion_planner.h"
#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/sim_camera/camera_scene.h"
#include "rostest_helpers.h"

namespace
{
using abt_test::waitFor;
using adaptive_bt::DevicePerception;
using adaptive_bt::MotionPlanner;
using adaptive_bt::nodelets::RosDevicePerception;
using adaptive_bt::nodelets::RosMotionPlanner;
}  // namespace

namespace adaptive_bt
{
void PrintTo(DevicePerception::State state, std::ostream* os)
{
  *os << toStr(state);
}
void PrintTo(MotionPlanner::State state, std::ostream* os)
{
  *os << toStr(state);
}
}  // namespace adaptive_bt

namespace
{

std::unique_ptr<abt_test::LatestMessage<sensor_msgs::JointState>> g_joint_states;
adaptive_bt::sim::SceneConfig g_scene;

/// Asks for the needle valve and waits for the answer.
DevicePerception::State perceive(RosDevicePerception& perception)
{
  std::string refusal;
  EXPECT_TRUE(waitFor([&] { return (refusal = perception.request("needle_valve")) == ""; }, 20.0)) << refusal;
  EXPECT_TRUE(waitFor([&] { return perception.state() != DevicePerception::State::PENDING; }, 20.0));
  return perception.state();
}

/// joint1 a little further from where the arm stands.
adaptive_bt::MotionPlanRequest nudgeJoint1()
{
  const auto js = g_joint_states->last();
  adaptive_bt::MotionPlanRequest r;
  r.kind = adaptive_bt::MotionPlanRequest::Kind::TO_JOINTS;
  r.goal_q.assign(js.position.begin(), js.position.begin() + 6);
  r.goal_q[0] += 0.1;
  return r;
}

MotionPlanner::State plan(RosMotionPlanner& planner)
{
  std::string refusal;
  EXPECT_TRUE(waitFor([&] { return (refusal = planner.request(nudgeJoint1())) == ""; }, 20.0)) << refusal;
  EXPECT_TRUE(waitFor([&] { return planner.state() != MotionPlanner::State::PLANNING; }, 20.0));
  return planner.state();
}

double distanceToTrueValveM(const adaptive_bt::DeviceObservation& seen)
{
  adaptive_bt::sim::Simulator probe(g_scene);  // the arm's base stands where the scene puts it
  const auto devices = adaptive_bt::sim::sceneDevices(g_scene);
  const Eigen::Isometry3d truth = probe.armBaseWorld().inverse() * devices.front().world_T_device;
  return (seen.pose_base.translation() - truth.translation()).norm();
}

TEST(FaultsOnTheRosPath, DropoutThenWrongPoseAndIdThenPlannerFailureThenAllWell)
{
  ros::NodeHandle nh;
  RosDevicePerception perception(nh);
  RosMotionPlanner planner(nh);
  ASSERT_TRUE(waitFor([] { return g_joint_states->count() > 10; }, 20.0)) << "no joint states";
  ASSERT_TRUE(actionlib::SimpleActionClient<adaptive_bt::PerceiveDeviceAction>("perceive_device", true)
                  .waitForServer(ros::Duration(20.0)));
  ASSERT_TRUE(actionlib::SimpleActionClient<adaptive_bt::PlanMotionAction>("plan_motion", true)
                  .waitForServer(ros::Duration(20.0)));
  ASSERT_LT(ros::Time::now().toSec(), 9.0) << "the nodes came up too late for the dropout's window";

  // [0, 10) s: a perception dropout fails the request, as in lockstep.
  ASSERT_EQ(perceive(perception), DevicePerception::State::FAILED)
      << "the image of " << perception.result().stamp_s << " s: " << perception.result().message;
  EXPECT_FALSE(perception.result().found);
  EXPECT_EQ(perception.result().message, "perception dropout (a scene fault): no image");
  EXPECT_LT(perception.result().stamp_s, 10.0);

  // [10, 14) s: a wrong detection reports the tag with a wrong pose, then with a wrong id.
  ASSERT_TRUE(abt_test::waitForRosTime(10.2, 20.0));
  ASSERT_EQ(perceive(perception), DevicePerception::State::SUCCEEDED)
      << "the image of " << perception.result().stamp_s << " s: " << perception.result().message;
  EXPECT_GT(distanceToTrueValveM(perception.result()), 0.05) << "the wrong pose moves the device by about 10 cm";
  ASSERT_EQ(perceive(perception), DevicePerception::State::FAILED)
      << "the image of " << perception.result().stamp_s << " s: " << perception.result().message;
  EXPECT_NE(perception.result().message.find("none of the tags"), std::string::npos) << perception.result().message;
  EXPECT_LT(perception.result().stamp_s, 14.0);

  // [14, 17) s: the planner-failure fault fails a plan, with lockstep's words.
  ASSERT_TRUE(abt_test::waitForRosTime(14.2, 20.0));
  ASSERT_EQ(plan(planner), MotionPlanner::State::FAILED) << "at " << ros::Time::now().toSec() << " s";
  EXPECT_EQ(planner.result().message, "the scene's planner-failure fault is active: planning failed");

  // After the faults: the valve where it is, and a plan.
  ASSERT_TRUE(abt_test::waitForRosTime(17.2, 20.0));
  ASSERT_EQ(perceive(perception), DevicePerception::State::SUCCEEDED) << perception.result().message;
  EXPECT_LT(distanceToTrueValveM(perception.result()), 0.02) << "the image of " << perception.result().stamp_s << " s";
  EXPECT_EQ(plan(planner), MotionPlanner::State::SUCCEEDED) << planner.result().message;
}

}  // namespace

int main(int argc, char** argv)
{
  return abt_test::runRostests(
      argc, argv, "perception_planning_faults_rostest",
      [](ros::NodeHandle& nh)
      {
        g_scene = adaptive_bt::sim::loadScene(ros::NodeHandle("~").param<std::string>("scene", ""));
        g_joint_states = std::make_unique<abt_test::LatestMessage<sensor_msgs::JointState>>(nh, "joint_states");
      },
      [] { g_joint_states.reset(); });
}
