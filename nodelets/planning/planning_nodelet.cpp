// The planning nodelet: serves planning::PlanningEngine (OMPL RRTConnect, FCL, Cartesian paths)
// as the actionlib action `plan_motion` (adaptive_bt/PlanMotion), one query at a time on the
// action server's own thread, preemptable.
//
// Parameters (private):
//   scene: PATH             the scene YAML the hardware nodelet runs (the arm, its mount, the
//                           collision scene, the seed and the planner-failure fault)
//   seed: N                 overrides the scene's seed (as the hardware nodelet's `seed` does)
//   max_iterations: 5000    RRTConnect's budget per query (iterations, never time)
//   world_frame: world      the frame the scene is in
//   base_frame: link00      the arm's base frame, where tool poses are given
// Interfaces (in the nodelet's namespace):
//   plan_motion             adaptive_bt/PlanMotion action
//   joint_states            sensor_msgs/JointState, taken as ConstPtr: the start of a request
//                           whose start_q is empty
//   tf                      world_frame → base_frame at the request: where the arm's base is as
//                           the quadruped walks
//
// Determinism: the n-th query's seed is seed × 1000003 + n, as in lockstep, so the same
// requests from the same starts give the same plans. The start differs from lockstep's in the
// joint sensor's noise (lockstep plans from the true configuration).
//
// Threading: the joint-state callback (manager threads) stores the latest reading under
// `mutex_`. Planning runs on the action server's execute thread, the only one touching the
// engine. A cancel, or a newer goal, arrives on a manager thread as the server's preempt
// callback, which sets `cancel_`: the engine checks it every planner iteration and every
// Cartesian sample, so the query ends within milliseconds.
#include <actionlib/server/simple_action_server.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>

#include "adaptive_bt/PlanMotionAction.h"
#include "adaptive_bt/nodelets/ros_conversions.h"
#include "adaptive_bt/planning/planner_failure_fault.h"
#include "adaptive_bt/planning/planning_engine.h"
#include "adaptive_bt/planning/robot_geometry.h"
#include "adaptive_bt/planning/scene_geometry.h"
#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::nodelets
{
class PlanningNodelet : public nodelet::Nodelet
{
public:
  ~PlanningNodelet() override
  {
    cancel_ = true;
    // Joins the execute thread while server_ still points at the server it uses.
    if (server_)
      server_->shutdown();
  }

private:
  using Server = actionlib::SimpleActionServer<adaptive_bt::PlanMotionAction>;
  using Result = adaptive_bt::PlanMotionResult;
  static constexpr double kMeasuredStartSpeedFactor = 0.99;

  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string scene_path;
    if (!pnh.getParam("scene", scene_path))
    {
      NODELET_FATAL("planning nodelet: the parameter '%s' (the scene YAML) is missing",
                    pnh.resolveName("scene").c_str());
      return;
    }
    pnh.param<std::string>("world_frame", world_frame_, "world");
    pnh.param<std::string>("base_frame", base_frame_, "link00");
    planning::PlanningOptions options;
    pnh.param("max_iterations", options.joint.max_iterations, options.joint.max_iterations);
    if (options.joint.max_iterations <= 0)
    {
      NODELET_FATAL("planning nodelet: max_iterations is %d; it must be positive", options.joint.max_iterations);
      return;
    }
    try
    {
      sim::SceneConfig scene = sim::loadScene(scene_path);
      int seed = 0;
      seed_ = pnh.getParam("seed", seed) ? uint64_t(seed) : scene.seed;
      faults_ = scene.faults;
      for (const auto& joint : scene.arm.joints())
        joint_names_.push_back(joint.name);
      checker_ = std::make_shared<planning::CollisionChecker>(
          scene.arm, planning::z1OnQuadrupedGeometry(scene.base.arm_mount_m), planning::sceneObjects(scene));
      engine_ = std::make_unique<planning::PlanningEngine>(checker_, options);
    }
    catch (const std::exception& ex)
    {
      NODELET_FATAL("planning nodelet: cannot use the scene '%s': %s", scene_path.c_str(), ex.what());
      return;
    }
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
    joint_sub_ = nh.subscribe("joint_states", 10, &PlanningNodelet::jointStatesCb, this);
    server_ = std::make_unique<Server>(
        nh, "plan_motion", [this](const adaptive_bt::PlanMotionGoalConstPtr& goal) { executeCb(goal); }, false);
    server_->registerPreemptCallback([this] { cancel_ = true; });
    server_->start();
    NODELET_INFO("planning nodelet: the scene of '%s', %d iterations a query (%s)", scene_path.c_str(),
                 options.joint.max_iterations, nh.resolveName("plan_motion").c_str());
  }

  void jointStatesCb(const sensor_msgs::JointStateConstPtr& msg)
  {
    // The arm's joints by name, in the engine's order; a reading without all of them (or with
    // NaN: a sensor fault) is not a start.
    Eigen::VectorXd q(Eigen::Index(joint_names_.size()));
    for (size_t i = 0; i < joint_names_.size(); ++i)
    {
      const auto it = std::find(msg->name.begin(), msg->name.end(), joint_names_[i]);
      const size_t k = size_t(it - msg->name.begin());
      if (it == msg->name.end() || k >= msg->position.size() || !std::isfinite(msg->position[k]))
        return;
      q[Eigen::Index(i)] = msg->position[k];
    }
    std::lock_guard<std::mutex> lock(mutex_);
    latest_q_ = q;
  }

  void executeCb(const adaptive_bt::PlanMotionGoalConstPtr& goal)
  {
    // A preempt that came before this goal started belongs to it too (the server has already
    // told us): reset the flag first, then look at the server's own.
    cancel_ = false;
    if (server_->isPreemptRequested())
    {
      server_->setPreempted(canceledResult(), "canceled");
      return;
    }
    const ros::Time requested = ros::Time::now();
    MotionPlanRequest request = fromGoal(*goal);
    if (auto why = engine_->validate(request); !why.empty())
    {
      abort(MotionPlan(), why);
      return;
    }
    const bool fault_at_request = sim::faultActiveAt(faults_, sim::Fault::Type::PLANNER_FAILURE, requested.toSec());
    Eigen::VectorXd current_q;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      current_q = latest_q_;
    }
    if (request.start_q.empty() && current_q.size() == 0)
    {
      abort(MotionPlan(), "no joint state with every arm joint on " + joint_sub_.getTopic() +
                              " yet: the start is unknown (give start_q)");
      return;
    }
    // A measured start is off the true one by the sensor's noise (10^-4 rad in the scenes), and
    // the hardware checks the first segment's speed from where the arm truly is: a plan timed
    // at exactly the velocity limits was refused ("joint2 would move at 3.141858 rad/s, above
    // its limit of 3.141500 rad/s"). So such plans keep 1 % below the limits.
    if (request.start_q.empty())
      request.speed_factor = std::min(request.speed_factor, kMeasuredStartSpeedFactor);
    try
    {
      checker_->setArmBaseWorld(tf2::transformToEigen(
          tf_buffer_->lookupTransform(world_frame_, base_frame_, ros::Time(0), ros::Duration(1.0))));
    }
    catch (const tf2::TransformException& ex)
    {
      abort(MotionPlan(), "no transform from " + world_frame_ + " to " + base_frame_ +
                              ": where the arm's base is in the scene is unknown: " + ex.what());
      return;
    }
    const uint64_t seed = seed_ * 1000003ull + queries_++;
    if (current_q.size() == 0)
      current_q = Eigen::VectorXd::Zero(Eigen::Index(joint_names_.size()));  // unused: start_q is given
    planning::PlanningOutcome outcome = engine_->plan(request, current_q, seed, &cancel_);
    outcome.plan.planning_time_s = (ros::Time::now() - requested).toSec();
    if (outcome.status == planning::PlanningOutcome::Status::CANCELED || server_->isPreemptRequested())
    {
      server_->setPreempted(canceledResult(), "canceled");
      return;
    }
    // The fault fails a plan requested or due while it is active, as in lockstep.
    if (fault_at_request || sim::faultActiveAt(faults_, sim::Fault::Type::PLANNER_FAILURE, ros::Time::now().toSec()))
    {
      const MotionPlan failed = planning::failedByPlannerFault(outcome.plan);
      abort(failed, failed.message);
      return;
    }
    if (outcome.status == planning::PlanningOutcome::Status::SUCCEEDED)
      server_->setSucceeded(toResult(outcome.plan, joint_names_), "");
    else
      abort(outcome.plan, outcome.plan.message);
  }

  void abort(const MotionPlan& plan, const std::string& why)
  {
    MotionPlan failed = plan;
    failed.message = why;
    server_->setAborted(toResult(failed, joint_names_), why);
  }

  Result canceledResult() const
  {
    MotionPlan canceled;
    canceled.message = "canceled";
    return toResult(canceled, joint_names_);
  }

  std::string world_frame_, base_frame_;
  uint64_t seed_ = 0;
  std::vector<sim::Fault> faults_;
  std::vector<std::string> joint_names_;

  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber joint_sub_;
  std::unique_ptr<Server> server_;

  std::mutex mutex_;
  Eigen::VectorXd latest_q_;  // under mutex_; empty until a complete reading came

  // The execute thread's alone (cancel_ also written by the preempt callback).
  std::shared_ptr<planning::CollisionChecker> checker_;
  std::unique_ptr<planning::PlanningEngine> engine_;
  uint64_t queries_ = 0;
  std::atomic<bool> cancel_ { false };
};

}  // namespace adaptive_bt::nodelets

PLUGINLIB_EXPORT_CLASS(adaptive_bt::nodelets::PlanningNodelet, nodelet::Nodelet)
