// The robot interfaces' types through the perception and planning nodelets' messages and back
// (nodelets/clients/src/ros_conversions.cpp): what a strategy reads under ROS is what the
// nodelet computed. No master needed.
#include "adaptive_bt/nodelets/ros_conversions.h"

#include <gtest/gtest.h>

#include <cmath>

#include "adaptive_bt/planning/request_validation.h"

namespace adaptive_bt::nodelets
{
namespace
{
Eigen::Isometry3d somePose(double k)
{
  return Eigen::Translation3d(0.1 * k, -0.2, 0.3 + k) *
         Eigen::AngleAxisd(0.4 + k, Eigen::Vector3d(1, 2, 3).normalized());
}

TEST(RosConversions, ADeviceObservationComesBackAsItWent)
{
  DeviceObservation o;
  o.stamp_s = 12.345;
  o.found = true;
  o.device = "needle_valve";
  o.pose_base = somePose(1);
  o.handle_angle_rad = 0.283;
  o.handle_symmetry_rad = M_PI;
  o.quality = 0.71;
  TagObservation tag;
  tag.id = 3;
  tag.pose_camera = somePose(2);
  tag.decision_margin = 77.0;
  tag.hamming = 1;
  tag.pose_error = 1e-4;
  o.tags = { tag };
  o.message = "a note";

  const adaptive_bt::PerceivedDevice msg = toMsg(o, "link00", "wrist_camera_optical");
  EXPECT_EQ(msg.header.frame_id, "link00");
  EXPECT_EQ(msg.camera_frame, "wrist_camera_optical");
  const DeviceObservation back = fromMsg(msg);
  EXPECT_NEAR(back.stamp_s, o.stamp_s, 1e-9);
  EXPECT_TRUE(back.found);
  EXPECT_EQ(back.device, o.device);
  EXPECT_TRUE(back.pose_base.isApprox(o.pose_base, 1e-12));
  EXPECT_EQ(back.handle_angle_rad, o.handle_angle_rad);
  EXPECT_EQ(back.handle_symmetry_rad, o.handle_symmetry_rad);
  EXPECT_EQ(back.quality, o.quality);
  ASSERT_EQ(back.tags.size(), 1u);
  EXPECT_EQ(back.tags[0].id, 3);
  EXPECT_TRUE(back.tags[0].pose_camera.isApprox(tag.pose_camera, 1e-12));
  EXPECT_EQ(back.tags[0].decision_margin, 77.0);
  EXPECT_EQ(back.tags[0].hamming, 1);
  EXPECT_EQ(back.tags[0].pose_error, 1e-4);
  EXPECT_EQ(back.message, "a note");
}

TEST(RosConversions, NoImageIsAZeroStampAndBack)
{
  DeviceObservation o;  // stamp_s −1: nothing yet
  const adaptive_bt::PerceivedDevice msg = toMsg(o, "link00", "");
  EXPECT_TRUE(msg.header.stamp.isZero());
  EXPECT_LT(fromMsg(msg).stamp_s, 0.0);
}

TEST(RosConversions, EveryKindOfRequestComesBackAsItWent)
{
  MotionPlanRequest joints;
  joints.kind = MotionPlanRequest::Kind::TO_JOINTS;
  joints.start_q = { 0, 1.5, -1, -0.54, 0, 0 };
  joints.goal_q = { 0.3, 1.5, -1, -0.54, 0, 0.1 };
  joints.speed_factor = 0.5;
  MotionPlanRequest pose;
  pose.kind = MotionPlanRequest::Kind::TO_TOOL_POSE;
  pose.goal_tool_pose = somePose(3);
  MotionPlanRequest cartesian;
  cartesian.kind = MotionPlanRequest::Kind::CARTESIAN;
  cartesian.waypoints = { somePose(4), somePose(5) };
  cartesian.linear_speed_m_s = 0.05;
  cartesian.angular_speed_rad_s = 0.3;
  cartesian.allowed_contact = "needle_valve";
  for (const MotionPlanRequest& r : { joints, pose, cartesian })
  {
    const MotionPlanRequest back = fromGoal(toGoal(r));
    EXPECT_EQ(back.kind, r.kind);
    EXPECT_EQ(back.start_q, r.start_q);
    EXPECT_EQ(back.goal_q, r.goal_q);
    EXPECT_TRUE(back.goal_tool_pose.isApprox(r.goal_tool_pose, 1e-12));
    ASSERT_EQ(back.waypoints.size(), r.waypoints.size());
    for (size_t k = 0; k < r.waypoints.size(); ++k)
      EXPECT_TRUE(back.waypoints[k].isApprox(r.waypoints[k], 1e-12));
    EXPECT_EQ(back.speed_factor, r.speed_factor);
    EXPECT_EQ(back.linear_speed_m_s, r.linear_speed_m_s);
    EXPECT_EQ(back.angular_speed_rad_s, r.angular_speed_rad_s);
    EXPECT_EQ(back.allowed_contact, r.allowed_contact);
    EXPECT_EQ(planning::validateRequest(back, 6), planning::validateRequest(r, 6));
  }
}

TEST(RosConversions, AGoalOfNoKnownKindIsRefusedByValidation)
{
  adaptive_bt::PlanMotionGoal goal;
  goal.kind = 7;
  goal.speed_factor = 1.0;
  EXPECT_EQ(planning::validateRequest(fromGoal(goal), 6), "unknown request kind");
}

TEST(RosConversions, APlanComesBackAsItWent)
{
  MotionPlan plan;
  plan.positions = { { 0, 1, 2, 3, 4, 5 }, { 0.5, 1, 2, 3, 4, 5.5 } };
  plan.times_from_start_s = { 0.123456789, 0.987654321 };
  plan.path_length_rad = 0.707;
  plan.duration_s = 0.987654321;
  plan.planning_time_s = 0.004;
  plan.iterations = 3;
  plan.message = "RRTConnect: 3 iterations";
  const adaptive_bt::PlanMotionResult result = toResult(plan, { "joint1", "joint2" });
  EXPECT_EQ(result.joint_names, (std::vector<std::string> { "joint1", "joint2" }));
  const MotionPlan back = fromResult(result);
  EXPECT_EQ(back.positions, plan.positions);
  ASSERT_EQ(back.times_from_start_s.size(), 2u);
  for (size_t k = 0; k < 2; ++k)
    EXPECT_NEAR(back.times_from_start_s[k], plan.times_from_start_s[k], 1e-9);  // ros::Duration: ns
  EXPECT_EQ(back.path_length_rad, plan.path_length_rad);
  EXPECT_EQ(back.duration_s, plan.duration_s);
  EXPECT_EQ(back.planning_time_s, plan.planning_time_s);
  EXPECT_EQ(back.iterations, 3);
  EXPECT_EQ(back.message, plan.message);
}

}  // namespace
}  // namespace adaptive_bt::nodelets
