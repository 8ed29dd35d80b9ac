#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace adaptive_bt
{
/// A motion to plan. Tool poses are the grasp centre's frame (the Z1's tool, 0.155 m along
/// link06 x) in the arm's base frame (link00), as DeviceObservation::pose_base is.
struct MotionPlanRequest
{
  enum class Kind
  {
    TO_JOINTS,     ///< a collision-free joint-space path to `goal_q`
    TO_TOOL_POSE,  ///< a collision-free joint-space path to a configuration reaching `goal_tool_pose`
    CARTESIAN,     ///< the tool through `waypoints` in straight lines (positions) and slerps
                   ///< (orientations), e.g. approach, grasp, twist about a handle, push, retract
  };
  Kind kind = Kind::TO_JOINTS;
  /// Where the motion starts: empty for the arm's configuration now.
  std::vector<double> start_q;
  std::vector<double> goal_q;                                        ///< TO_JOINTS, ArmMotion order
  Eigen::Isometry3d goal_tool_pose = Eigen::Isometry3d::Identity();  ///< TO_TOOL_POSE
  std::vector<Eigen::Isometry3d> waypoints;                          ///< CARTESIAN, after the start
  /// Fraction (0, 1] of the joint velocity limits a joint-space path may use.
  double speed_factor = 1.0;
  /// CARTESIAN: tool speeds along the path (scaled by speed_factor).
  double linear_speed_m_s = 0.1;
  double angular_speed_rad_s = 0.5;
  /// A device (by scene name) the tool may touch: the one being grasped, pushed or twisted.
  std::string allowed_contact;
};

/// A planned motion, timed and within the Z1's joint limits, ready for ArmMotion::start().
struct MotionPlan
{
  std::vector<std::vector<double>> positions;  ///< waypoints in ArmMotion::jointNames() order
  std::vector<double> times_from_start_s;      ///< increasing, one per waypoint
  double path_length_rad = 0.0;                ///< Σ over segments of the joint-space distance
  double duration_s = 0.0;                     ///< the last time
  double planning_time_s = 0.0;                ///< what planning cost (simulated in lockstep: see the implementation)
  int iterations = 0;                          ///< planner iterations used (0 for a Cartesian path)
  std::string message;                         ///< why it failed, or notes
};

/// Motion planning on request: a strategy asks, polls, then hands the plan to ArmMotion. In
/// lockstep the plan is made in-process (bounded by iterations, seeded, so a seed gives the same
/// plan) and charged in simulated time; under ROS the planning nodelet is asked through
/// actionlib. Only exact solutions count: a failed plan is FAILED with the reason (unreachable,
/// in collision, no path within the iteration budget, the planner-failure fault...).
///
/// Threading: tick thread; no method blocks.
class MotionPlanner
{
public:
  enum class State
  {
    IDLE,
    PLANNING,
    SUCCEEDED,
    FAILED,
    CANCELED,
  };

  virtual ~MotionPlanner() = default;
  /// Starts planning. "" when started, else why the request is malformed. A new request
  /// replaces one in progress.
  virtual std::string request(const MotionPlanRequest& request) = 0;
  virtual State state() const = 0;
  /// The latest completed plan (SUCCEEDED), or the reason (FAILED).
  virtual const MotionPlan& result() const = 0;
  /// Stops planning promptly; the state becomes CANCELED.
  virtual void cancel() = 0;
};

inline const char* toStr(MotionPlanner::State state)
{
  switch (state)
  {
    case MotionPlanner::State::IDLE:
      return "idle";
    case MotionPlanner::State::PLANNING:
      return "planning";
    case MotionPlanner::State::SUCCEEDED:
      return "succeeded";
    case MotionPlanner::State::FAILED:
      return "failed";
    case MotionPlanner::State::CANCELED:
      return "canceled";
  }
  return "?";
}

}  // namespace adaptive_bt
