// The hardware, perception and planning nodelets in one manager, driven from this node through
// the ROS robot interfaces (RosDevicePerception, RosMotionPlanner), as a strategy would: look
// at the needle valve, find its tag in the simulated camera, plan to the pre-grasp pose, move
// there through the hardware's arm action and check the joint states.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "adaptive_bt/ExecuteJointTrajectoryAction.h"
#include "adaptive_bt/motion_requests.h"
#include "adaptive_bt/nodelets/ros_device_perception.h"
#include "adaptive_bt/nodelets/ros_motion_planner.h"
#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/sim_camera/camera_scene.h"
#include "rostest_helpers.h"

namespace
{
using abt_test::waitFor;
using adaptive_bt::DevicePerception;
using adaptive_bt::MotionPlan;
using adaptive_bt::MotionPlanner;
using adaptive_bt::nodelets::RosDevicePerception;
using adaptive_bt::nodelets::RosMotionPlanner;

std::unique_ptr<abt_test::LatestMessage<sensor_msgs::JointState>> g_joint_states;
std::unique_ptr<tf2_ros::Buffer> g_tf;
adaptive_bt::sim::SceneConfig g_scene;

/// The arm's base (link00) in the world, from the hardware's tf.
Eigen::Isometry3d armBaseWorld()
{
  return tf2::transformToEigen(g_tf->lookupTransform("world", "link00", ros::Time(0), ros::Duration(5.0)));
}

/// The tool pose that puts the wrist camera `distance_m` out along the device's axis, looking
/// at its hub (in link00).
Eigen::Isometry3d toolPoseViewing(const adaptive_bt::sim::SceneDevice& device, double distance_m)
{
  const Eigen::Isometry3d base_T_world = armBaseWorld().inverse();
  const Eigen::Vector3d hub = base_T_world * device.world_T_device.translation();
  const Eigen::Vector3d axis = base_T_world.linear() * device.world_T_device.linear().col(2);
  const Eigen::Isometry3d base_T_camera = adaptive_bt::sim::opticalFrameLookingAt(hub + distance_m * axis, hub);
  return base_T_camera * g_scene.camera.parentToOptical().inverse() * Eigen::Translation3d(g_scene.arm.toolOffset());
}

TEST(PerceptionAndPlanning, TheHardwareTakesAFrameOnRequest)
{
  ros::NodeHandle nh;
  abt_test::LatestMessage<sensor_msgs::Image> images(nh, "camera/image_raw");
  abt_test::LatestMessage<sensor_msgs::CameraInfo> infos(nh, "camera/camera_info");
  ASSERT_TRUE(ros::service::waitForService("camera/capture", ros::Duration(20.0)));
  ros::WallDuration(0.5).sleep();  // the subscriptions connect
  const double asked_s = ros::Time::now().toSec();
  std_srvs::Trigger capture;
  ASSERT_TRUE(ros::service::call("camera/capture", capture));
  EXPECT_TRUE(capture.response.success) << capture.response.message;
  ASSERT_TRUE(waitFor([&] { return images.count() > 0 && infos.count() > 0; }, 10.0)) << "no image";
  const sensor_msgs::Image image = images.last();
  const sensor_msgs::CameraInfo info = infos.last();
  EXPECT_EQ(images.count(), 1) << "one image per request, none streamed";
  EXPECT_EQ(image.encoding, "mono8");
  EXPECT_EQ(image.width, 848u);
  EXPECT_EQ(image.height, 480u);
  EXPECT_EQ(image.step, 848u);
  EXPECT_EQ(image.data.size(), 848u * 480u);
  EXPECT_EQ(image.header.frame_id, "wrist_camera_optical");
  // The next frame at or after the request: a multiple of 1/15 s, taken in the first control
  // period (2 ms) at or after it.
  const double stamp_s = image.header.stamp.toSec();
  EXPECT_GE(stamp_s, asked_s);
  const double frames = stamp_s * 15.0;
  EXPECT_LT(frames - std::floor(frames), 0.002 * 15.0 + 1e-9) << stamp_s;
  EXPECT_EQ(info.header.stamp, image.header.stamp);
  // camera_info's pixel centres are at integers: the principal point is ours less half a pixel.
  const auto k = adaptive_bt::sim::cameraIntrinsics(g_scene.camera);
  EXPECT_DOUBLE_EQ(info.K[0], k.fx);
  EXPECT_DOUBLE_EQ(info.K[4], k.fy);
  EXPECT_DOUBLE_EQ(info.K[2], k.cx - 0.5);
  EXPECT_DOUBLE_EQ(info.K[5], k.cy - 0.5);
  // Something is drawn: the backdrop is shaded and the frame noisy, not one grey level.
  const auto [lo, hi] = std::minmax_element(image.data.begin(), image.data.end());
  EXPECT_GT(int(*hi) - int(*lo), 30);
  // The mount, as static tf: link06 to the optical frame is the scene's camera.
  const Eigen::Isometry3d mount =
      tf2::transformToEigen(g_tf->lookupTransform("link06", "wrist_camera_optical", ros::Time(0), ros::Duration(5.0)));
  EXPECT_TRUE(mount.isApprox(g_scene.camera.parentToOptical(), 1e-9));
}

TEST(PerceptionAndPlanning, ThePlannerRefusesAMalformedRequestAsInLockstep)
{
  RosMotionPlanner planner { ros::NodeHandle() };
  adaptive_bt::MotionPlanRequest request;
  request.goal_q = { 0.0, 1.0 };  // two of six joints
  EXPECT_EQ(planner.request(request), "goal_q has 2 joint positions; the arm has 6 joints");
  EXPECT_EQ(planner.state(), MotionPlanner::State::IDLE);
}

TEST(PerceptionAndPlanning, PerceptionRefusesAnUnknownDeviceNamingTheKnownOnes)
{
  RosDevicePerception perception { ros::NodeHandle() };
  std::string refusal;
  // The device list is read off the tick thread once the nodelet has set it.
  ASSERT_TRUE(waitFor(
      [&]
      {
        refusal = perception.request("ball_valve");
        return refusal.find("unknown device") != std::string::npos;
      },
      20.0))
      << refusal;
  EXPECT_EQ(refusal, "unknown device 'ball_valve'; the scene's camera can perceive needle_valve");
}

TEST(PerceptionAndPlanning, PerceivesTheValveThenBringsTheArmToItsPreGraspPose)
{
  ros::NodeHandle nh;
  RosDevicePerception perception(nh);
  RosMotionPlanner planner(nh);
  abt_test::ArmExecutor arm(nh);
  ASSERT_TRUE(waitFor([] { return g_joint_states->count() > 10; }, 20.0)) << "no joint states";
  const auto devices = adaptive_bt::sim::sceneDevices(g_scene);
  ASSERT_FALSE(devices.empty());
  const adaptive_bt::sim::SceneDevice& valve = devices.front();
  ASSERT_EQ(valve.name, "needle_valve");

  // 1. Look at the valve from 0.4 m: a joint-space motion to the tool pose that puts the
  //    camera there, planned by the nodelet and run by the hardware.
  std::string refusal;
  ASSERT_TRUE(waitFor(
      [&] {
        return (refusal = planner.request(adaptive_bt::motion_requests::toToolPose(toolPoseViewing(valve, 0.4)))) == "";
      },
      20.0))
      << refusal;
  EXPECT_EQ(planner.state(), MotionPlanner::State::PLANNING);
  ASSERT_TRUE(waitFor([&] { return planner.state() != MotionPlanner::State::PLANNING; }, 30.0));
  ASSERT_EQ(planner.state(), MotionPlanner::State::SUCCEEDED) << planner.result().message;
  ASSERT_EQ(arm.run(planner.result(), 30.0), "");
  ASSERT_TRUE(abt_test::ArmExecutor::waitUntilStill(*g_joint_states, 10.0));

  // 2. Perceive it: its tag in the simulated camera, its pose and handle angle.
  ASSERT_TRUE(waitFor([&] { return (refusal = perception.request("needle_valve")) == ""; }, 20.0)) << refusal;
  const ros::Time asked = ros::Time::now();
  const ros::WallTime asked_wall = ros::WallTime::now();
  EXPECT_EQ(perception.state(), DevicePerception::State::PENDING);
  ASSERT_TRUE(waitFor([&] { return perception.state() != DevicePerception::State::PENDING; }, 30.0));
  // The latency a strategy sees (polled every 10 ms here): the next frame, rendering, detection.
  RecordProperty("perceive_ros_ms", std::to_string(1000.0 * (ros::Time::now() - asked).toSec()));
  RecordProperty("perceive_wall_ms", std::to_string(1000.0 * (ros::WallTime::now() - asked_wall).toSec()));
  ASSERT_EQ(perception.state(), DevicePerception::State::SUCCEEDED) << perception.result().message;
  const adaptive_bt::DeviceObservation seen = perception.result();
  EXPECT_TRUE(seen.found);
  EXPECT_EQ(seen.device, "needle_valve");
  ASSERT_EQ(seen.tags.size(), 1u);
  EXPECT_EQ(seen.tags[0].id, 3);
  EXPECT_GT(seen.quality, 0.2);
  EXPECT_GT(seen.stamp_s, 0.0);
  EXPECT_NEAR(seen.handle_symmetry_rad, M_PI, 1e-9);  // a T-bar
  const Eigen::Isometry3d true_device_base = armBaseWorld().inverse() * valve.world_T_device;
  // One tag 0.4 m away: a few millimetres, up to about 12 mm on a noisy frame (the lockstep
  // perceiver gives 11.5 mm on the faults test's frame of 17.268 s).
  EXPECT_LT((seen.pose_base.translation() - true_device_base.translation()).norm(), 0.02)
      << "perceived " << seen.pose_base.translation().transpose() << ", truly "
      << true_device_base.translation().transpose();
  // The tag went out through tf, in the camera's optical frame.
  EXPECT_TRUE(g_tf->canTransform("wrist_camera_optical", "tag_3", ros::Time(0), ros::Duration(5.0)));

  // 3. Plan to the pre-grasp pose from what was perceived, move there, check the joint states.
  //    The T-bar looks the same half a turn on, so either grasp will do: the first the arm
  //    reaches (near some wrist rolls IK finds no solution within the joint limits).
  Eigen::Isometry3d pre_grasp = Eigen::Isometry3d::Identity();
  double grasp_angle_rad = 0.0;
  std::string failures;
  for (int turn = 0; turn < 2 && (turn == 0 || planner.state() != MotionPlanner::State::SUCCEEDED); ++turn)
  {
    grasp_angle_rad = seen.handle_angle_rad + turn * seen.handle_symmetry_rad;
    pre_grasp = adaptive_bt::motion_requests::preGraspPose(
        adaptive_bt::motion_requests::headOnGraspPose(seen.pose_base, grasp_angle_rad));
    ASSERT_EQ(planner.request(adaptive_bt::motion_requests::toToolPose(pre_grasp)), "");
    ASSERT_TRUE(waitFor([&] { return planner.state() != MotionPlanner::State::PLANNING; }, 30.0));
    failures += planner.result().message + "; ";
  }
  ASSERT_EQ(planner.state(), MotionPlanner::State::SUCCEEDED) << failures;
  const MotionPlan plan = planner.result();
  ASSERT_FALSE(plan.positions.empty());
  RecordProperty("pre_grasp_planning_time_ms", std::to_string(1000.0 * plan.planning_time_s));
  // ROS time the nodelet spent: under the simulator's /clock a quick plan can start and end
  // within one clock period (a starved control thread publishes none meanwhile), so 0 is a
  // true answer; what must not happen is a negative or non-finite one.
  EXPECT_TRUE(std::isfinite(plan.planning_time_s) && plan.planning_time_s >= 0.0) << plan.planning_time_s;
  ASSERT_EQ(arm.run(plan, 30.0), "");
  ASSERT_TRUE(abt_test::ArmExecutor::waitUntilStill(*g_joint_states, 10.0));

  const sensor_msgs::JointState js = g_joint_states->last();
  ASSERT_GE(js.position.size(), 6u);
  Eigen::VectorXd q(6);
  for (int i = 0; i < 6; ++i)
  {
    q[i] = js.position[size_t(i)];
    EXPECT_NEAR(q[i], plan.positions.back()[size_t(i)], 0.01) << "joint" << i + 1;
  }
  // Where the joints put the tool: at the pre-grasp pose, 10 cm out from the true handle.
  const Eigen::Isometry3d tool = g_scene.arm.toolPose(q);
  EXPECT_LT((tool.translation() - pre_grasp.translation()).norm(), 0.005);
  const Eigen::Isometry3d true_pre_grasp = adaptive_bt::motion_requests::preGraspPose(
      adaptive_bt::motion_requests::headOnGraspPose(true_device_base, grasp_angle_rad));
  EXPECT_LT((tool.translation() - true_pre_grasp.translation()).norm(), 0.03);
  // The arm holds the planned orientation; the plan's comes from the tag's, which a single tag
  // gives to a few degrees (docs/perception.md).
  EXPECT_GT(tool.linear().col(0).dot(pre_grasp.linear().col(0)), std::cos(0.01));
  // One 4 cm tag at 0.4 m gives its normal to a few degrees (a fresh-clone CI run measured
  // 6.5°, 0.114 rad); the accuracy targets are the position and the handle angle.
  EXPECT_GT(seen.pose_base.linear().col(2).dot(true_device_base.linear().col(2)), std::cos(0.15))
      << "the perceived valve axis should be within 0.15 rad of the true one";
}

}  // namespace

int main(int argc, char** argv)
{
  std::unique_ptr<tf2_ros::TransformListener> listener;
  return abt_test::runRostests(
      argc, argv, "perception_planning_rostest",
      [&](ros::NodeHandle& nh)
      {
        g_scene = adaptive_bt::sim::loadScene(ros::NodeHandle("~").param<std::string>("scene", ""));
        g_joint_states = std::make_unique<abt_test::LatestMessage<sensor_msgs::JointState>>(nh, "joint_states");
        g_tf = std::make_unique<tf2_ros::Buffer>();
        listener = std::make_unique<tf2_ros::TransformListener>(*g_tf);
      },
      [&]
      {
        listener.reset();
        g_joint_states.reset();
      });
}
