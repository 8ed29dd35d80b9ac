#include "adaptive_bt/nodelets/ros_conversions.h"

#include <tf2_eigen/tf2_eigen.h>

#include <algorithm>

namespace adaptive_bt::nodelets
{
namespace
{
Eigen::Isometry3d toEigen(const geometry_msgs::Pose& pose)
{
  Eigen::Isometry3d out;
  tf2::fromMsg(pose, out);
  return out;
}
}  // namespace

adaptive_bt::PerceivedDevice toMsg(const DeviceObservation& o, const std::string& base_frame,
                                   const std::string& camera_frame)
{
  adaptive_bt::PerceivedDevice msg;
  msg.header.stamp = o.stamp_s < 0.0 ? ros::Time() : ros::Time(o.stamp_s);
  msg.header.frame_id = base_frame;
  msg.found = o.found;
  msg.device = o.device;
  msg.pose_base = tf2::toMsg(o.pose_base);
  msg.handle_angle = o.handle_angle_rad;
  msg.handle_symmetry = o.handle_symmetry_rad;
  msg.quality = o.quality;
  msg.camera_frame = camera_frame;
  for (const auto& t : o.tags)
  {
    adaptive_bt::DetectedTag tag;
    tag.id = t.id;
    tag.pose_camera = tf2::toMsg(t.pose_camera);
    tag.decision_margin = t.decision_margin;
    tag.hamming = t.hamming;
    tag.pose_error = t.pose_error;
    msg.tags.push_back(tag);
  }
  msg.message = o.message;
  return msg;
}

DeviceObservation fromMsg(const adaptive_bt::PerceivedDevice& msg)
{
  DeviceObservation o;
  o.stamp_s = msg.header.stamp.isZero() ? -1.0 : msg.header.stamp.toSec();
  o.found = msg.found;
  o.device = msg.device;
  o.pose_base = toEigen(msg.pose_base);
  o.handle_angle_rad = msg.handle_angle;
  o.handle_symmetry_rad = msg.handle_symmetry;
  o.quality = msg.quality;
  for (const auto& t : msg.tags)
  {
    TagObservation tag;
    tag.id = t.id;
    tag.pose_camera = toEigen(t.pose_camera);
    tag.decision_margin = t.decision_margin;
    tag.hamming = t.hamming;
    tag.pose_error = t.pose_error;
    o.tags.push_back(tag);
  }
  o.message = msg.message;
  return o;
}

adaptive_bt::PlanMotionGoal toGoal(const MotionPlanRequest& r)
{
  adaptive_bt::PlanMotionGoal goal;
  switch (r.kind)
  {
    case MotionPlanRequest::Kind::TO_JOINTS:
      goal.kind = adaptive_bt::PlanMotionGoal::TO_JOINTS;
      break;
    case MotionPlanRequest::Kind::TO_TOOL_POSE:
      goal.kind = adaptive_bt::PlanMotionGoal::TO_TOOL_POSE;
      break;
    case MotionPlanRequest::Kind::CARTESIAN:
      goal.kind = adaptive_bt::PlanMotionGoal::CARTESIAN;
      break;
  }
  goal.start_q = r.start_q;
  goal.goal_q = r.goal_q;
  goal.goal_tool_pose = tf2::toMsg(r.goal_tool_pose);
  for (const auto& w : r.waypoints)
    goal.waypoints.push_back(tf2::toMsg(w));
  goal.speed_factor = r.speed_factor;
  goal.linear_speed_m_s = r.linear_speed_m_s;
  goal.angular_speed_rad_s = r.angular_speed_rad_s;
  goal.allowed_contact = r.allowed_contact;
  return goal;
}

MotionPlanRequest fromGoal(const adaptive_bt::PlanMotionGoal& goal)
{
  MotionPlanRequest r;
  switch (goal.kind)
  {
    case adaptive_bt::PlanMotionGoal::TO_JOINTS:
      r.kind = MotionPlanRequest::Kind::TO_JOINTS;
      break;
    case adaptive_bt::PlanMotionGoal::TO_TOOL_POSE:
      r.kind = MotionPlanRequest::Kind::TO_TOOL_POSE;
      break;
    case adaptive_bt::PlanMotionGoal::CARTESIAN:
      r.kind = MotionPlanRequest::Kind::CARTESIAN;
      break;
    default:
      // Not one of the three: validation answers "unknown request kind".
      r.kind = static_cast<MotionPlanRequest::Kind>(int(goal.kind) + 100);
      break;
  }
  r.start_q = goal.start_q;
  r.goal_q = goal.goal_q;
  r.goal_tool_pose = toEigen(goal.goal_tool_pose);
  for (const auto& w : goal.waypoints)
    r.waypoints.push_back(toEigen(w));
  r.speed_factor = goal.speed_factor;
  r.linear_speed_m_s = goal.linear_speed_m_s;
  r.angular_speed_rad_s = goal.angular_speed_rad_s;
  r.allowed_contact = goal.allowed_contact;
  return r;
}

adaptive_bt::PlanMotionResult toResult(const MotionPlan& plan, const std::vector<std::string>& joint_names)
{
  adaptive_bt::PlanMotionResult result;
  result.joint_names = joint_names;
  const size_t n = std::min(plan.positions.size(), plan.times_from_start_s.size());
  for (size_t k = 0; k < n; ++k)
  {
    adaptive_bt::JointTrajectoryPoint p;
    p.positions = plan.positions[k];
    p.time_from_start = ros::Duration(plan.times_from_start_s[k]);
    result.points.push_back(p);
  }
  result.path_length_rad = plan.path_length_rad;
  result.duration_s = plan.duration_s;
  result.planning_time_s = plan.planning_time_s;
  result.iterations = plan.iterations;
  result.message = plan.message;
  return result;
}

MotionPlan fromResult(const adaptive_bt::PlanMotionResult& result)
{
  MotionPlan plan;
  for (const auto& p : result.points)
  {
    plan.positions.push_back(p.positions);
    plan.times_from_start_s.push_back(p.time_from_start.toSec());
  }
  plan.path_length_rad = result.path_length_rad;
  plan.duration_s = result.duration_s;
  plan.planning_time_s = result.planning_time_s;
  plan.iterations = result.iterations;
  plan.message = result.message;
  return plan;
}

}  // namespace adaptive_bt::nodelets
