#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "adaptive_bt/sim/arm_model.h"
#include "adaptive_bt/sim/compliant_base.h"
#include "adaptive_bt/sim/estop.h"
#include "adaptive_bt/sim/grocery_item.h"
#include "adaptive_bt/sim/obstacle_spec.h"
#include "adaptive_bt/sim/trajectory_executor.h"
#include "adaptive_bt/sim/valve.h"
#include "adaptive_bt/sim/wrist_camera_params.h"

namespace adaptive_bt::sim
{
/// A modelled fault, active from start_s for duration_s (simulated time).
struct Fault
{
  enum class Type
  {
    EFFORT_SPIKE,         ///< adds `magnitude` N·m to the effort reading of `joint` (-1: all)
    STALE_JOINT_STATE,    ///< readings freeze (values and stamp)
    MISSING_JOINT_STATE,  ///< no reading is published
    NAN_READING,          ///< effort and position of `joint` (-1: all) read NaN
    PERCEPTION_DROPOUT,   ///< perception sees nothing
    WRONG_DETECTION,      ///< perception reports a tag with a wrong pose or id
    PLANNER_FAILURE,      ///< planning fails
    BASE_PUSH,            ///< `wrench` pushes the base
  };
  Type type = Type::EFFORT_SPIKE;
  double start_s = 0.0;
  double duration_s = 0.0;
  int joint = -1;
  double magnitude = 0.0;
  Vector6d wrench = Vector6d::Zero();
};
Fault::Type faultTypeFromString(const std::string& text);
/// Whether a fault of `type` among `faults` is active at `time_s` (from start_s for duration_s)
/// and, with `joint` ≥ -1, on that joint (a fault on joint -1 is on every joint); -2: any joint.
/// The simulator's own test, shared with the nodelets that read the scene's fault schedule.
bool faultActiveAt(const std::vector<Fault>& faults, Fault::Type type, double time_s, int joint = -2);

/// A valve in the scene. Closing is a right-handed rotation about `axis_world`.
struct ValveSpec
{
  ValveParams params;
  Eigen::Vector3d hub_world = Eigen::Vector3d::Zero();  ///< the handle's hub (grasp point head-on)
  Eigen::Vector3d axis_world = Eigen::Vector3d::UnitZ();
  double rotation_from_closed_rad = 3.14;
  /// Whether the robot is told the required rotation (an accurate initial task state) or
  /// must start from a default guess; the simulator itself always knows the truth.
  bool rotation_known = false;
};

/// An AprilTag (tag36h11) the wrist camera can see: `pose_world` is the tag's frame (x right,
/// y down as drawn, z into the tag), `size_m` the edge of its black square.
struct AprilTagSpec
{
  int id = 0;
  double size_m = 0.04;
  Eigen::Isometry3d pose_world = Eigen::Isometry3d::Identity();
  std::string attached_to;  ///< device or item name it marks ("" for the scene)
};

/// Where packed groceries go: an open box, `size_m` inner dimensions, centred at
/// `position_world` (its floor).
struct BasketSpec
{
  bool present = false;
  Eigen::Vector3d position_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d size_m { 0.3, 0.2, 0.12 };

  bool contains(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = p - position_world;
    return present && std::fabs(d.x()) <= size_m.x() / 2 && std::fabs(d.y()) <= size_m.y() / 2 && d.z() >= -1e-6 &&
           d.z() <= size_m.z();
  }
};

/// An e-stop: `cap_world` is the centre of the top of the head when released; pressing moves
/// along −axis_out_world.
struct EStopSpec
{
  EStopParams params;
  Eigen::Vector3d cap_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_out_world = Eigen::Vector3d::UnitZ();
  bool latched = false;
};

struct ItemSpec
{
  GroceryParams params;
  Eigen::Isometry3d pose_world = Eigen::Isometry3d::Identity();
  /// Whether it stands on something (a table) that carries its weight until the gripper lifts it
  /// off (GroceryItem::carried); false: it hangs where it is, its weight on the jaws at once.
  bool on_support = false;
};

struct SensorParams
{
  double effort_noise_nm = 0.02;  ///< standard deviation of each effort reading
  double position_noise_rad = 1e-4;
  double grasp_offset_m = 0.002;  ///< standard deviation of where a grasp lands
};

/// Everything that defines a simulated world; loadScene() reads it from YAML.
struct SceneConfig
{
  ArmModel arm = ArmModel::z1();
  BaseParams base;
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_initial;  ///< default: the Z1's "forward" pose
  std::vector<ValveSpec> valves;
  std::vector<EStopSpec> estops;
  std::vector<ItemSpec> items;
  std::vector<AprilTagSpec> tags;
  BasketSpec basket;
  std::vector<ObstacleSpec> obstacles;  ///< fixed solids for the planner (mounts, walls)
  SensorParams sensors;
  WristCameraParams camera;
  std::vector<Fault> faults;
  double dt_s = 0.002;                      ///< the control period (the Z1's 500 Hz)
  double servo_gain_per_s = 40.0;           ///< position-error gain of the joint servo
  double acceleration_limit_rad_s2 = 15.0;  ///< per joint (an estimate; the SDK gives none)
  double grasp_tolerance_m = 0.015;
  /// A head-on grasp of a T-bar or a wheel's spoke needs the bar between the jaws: the jaws
  /// close along the tool's z, so the bar must lie along the tool's y within this angle
  /// (modulo the handle's symmetry). Past it a jaw lands on the bar's end or misses it.
  double grasp_alignment_tolerance_rad = 0.35;
  double jaw_lever_m = 0.055;  ///< gripper torque -> fingertip force
  /// When a trajectory counts as arrived (tolerance, settle timeout); see TrajectoryExecutor.
  ArrivalCriteria trajectory_arrival;
  uint64_t seed = 1;
};

/// A timestamped simulator event (damage, grasp, latch, slip, fault).
struct SimEvent
{
  double time_s;
  std::string type;
  std::string text;
};

/// One overload episode, i.e. one damage event. It starts at the first control step on which a
/// joint's demanded effort exceeds its hard limit and ends at the first step on which no
/// joint's does. Joints that overload while it lasts belong to the same episode: one
/// excessive load is one event, however many joints it reaches and however many steps it lasts.
struct DamageEpisode
{
  double start_s = 0.0;         ///< the first overloaded step
  double end_s = -1.0;          ///< the first step without overload; -1 while it lasts
  std::string joint;            ///< the joint loaded furthest beyond its hard limit (largest |demand| / limit)
  double peak_demand_nm = 0.0;  ///< that joint's largest |demand|
  double limit_nm = 0.0;        ///< its hard limit
  std::vector<std::string> overloaded_joints;  ///< every joint that overloaded, in the order they did
  bool ongoing() const { return end_s < 0.0; }
};

/// The simulated robot and its world, stepped in lockstep: one step() advances simulated time
/// by the control period. Deterministic for a scene and seed.
///
/// Each step: the trajectory executor gives the joint setpoint; the joint servo proposes the
/// next joint positions within velocity and position limits; the grasped device or object
/// answers with the wrench it would exert at that configuration (quasi-static coupling, so a
/// stiff seat or end stop stays stable at 2 ms); the joint efforts are gravity plus −Jᵀw plus
/// joint friction; if one exceeds its hard limit the actuator is overloaded (part of a damage
/// episode), the arm stops and the goal aborts; else the motion and the device state are
/// committed, and the executor judges from the true joint positions whether the goal has arrived.
/// The compliant base then deflects under the wrench, which moves the real end effector away
/// from the planned one. Readings get seeded noise and the scheduled faults.
class Simulator
{
public:
  struct JointReading
  {
    double stamp_s = -1.0;
    std::vector<std::string> names;
    Eigen::VectorXd position_rad;
    Eigen::VectorXd velocity_rad_s;
    Eigen::VectorXd effort_nm;
    bool published = false;  ///< false while a MISSING_JOINT_STATE fault holds
  };
  enum class GraspKind
  {
    NONE,
    VALVE_HEAD_ON,
    VALVE_SIDE,
    ESTOP,
    ITEM,
  };

  explicit Simulator(SceneConfig config);

  void step();
  /// Steps until `seconds` of simulated time have passed.
  void stepFor(double seconds);
  double now() const { return time_s_; }
  double dt() const { return config_.dt_s; }
  uint64_t steps() const { return steps_; }
  const SceneConfig& config() const { return config_; }
  const ArmModel& arm() const { return config_.arm; }

  // Arm ------------------------------------------------------------------------------------
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }
  /// True joint efforts (no noise, no faults), N·m; the gripper is last.
  const Eigen::VectorXd& effort() const { return effort_; }
  /// What the joint-state sensor reports (noise, faults, timestamp).
  const JointReading& reading() const { return reading_; }
  TrajectoryExecutor& executor() { return executor_; }
  /// Starts a joint trajectory from the current configuration; "" or why it was rejected.
  std::string startTrajectory(const std::vector<TrajectoryPoint>& points);

  /// Gripper: close (grasping whatever is between the jaws) or open, with a torque limit.
  void commandGripper(bool close, double max_effort_nm);
  double gripperAngle() const { return gripper_rad_; }
  double gripForceN() const;

  /// The arm's mount in the world (nominal: where the base controller holds it).
  Eigen::Isometry3d armBaseWorld() const { return base_.nominalMount(); }
  /// Tool pose if the base did not deflect (what a planner expects) and as it really is.
  Eigen::Isometry3d plannedToolPoseWorld() const;
  Eigen::Isometry3d toolPoseWorld() const;
  double endEffectorDeviationM() const;

  GraspKind graspKind() const { return grasp_.kind; }
  const std::string& graspedName() const { return grasp_.name; }

  // World ----------------------------------------------------------------------------------
  CompliantBase& base() { return base_; }
  Valve& valve(const std::string& name);
  EStop& estop(const std::string& name);
  GroceryItem& item(const std::string& name);
  const ValveSpec& valveSpec(const std::string& name) const;
  /// The valve's frame in the world (device_frame.h: +z its axis, +x its handle at angle 0).
  const Eigen::Isometry3d& valveFrameWorld(const std::string& name) const;
  /// The world direction of the valve's handle now.
  Eigen::Vector3d valveHandleDirectionWorld(const std::string& name) const;
  /// A joint configuration holding the valve's hub head-on, the bar between the jaws, either
  /// way round the bar, whichever leaves the wrist roll nearer the centre of its range; empty
  /// when neither is reachable. From the simulator's truth: for scripted set-ups and tests
  /// (the strategies find the handle with perception).
  std::optional<Eigen::VectorXd> headOnGraspConfiguration(const std::string& valve) const;
  const EStopSpec& estopSpec(const std::string& name) const;

  // Faults and events ----------------------------------------------------------------------
  void injectFault(const Fault& fault);
  bool perceptionDropout() const { return faultActive(Fault::Type::PERCEPTION_DROPOUT); }
  bool wrongDetection() const { return faultActive(Fault::Type::WRONG_DETECTION); }
  bool plannerFailure() const { return faultActive(Fault::Type::PLANNER_FAILURE); }
  /// Damage events: overload episodes (DamageEpisode), not the control steps spent overloaded.
  int damageEvents() const { return int(damage_episodes_.size()); }
  const std::vector<DamageEpisode>& damageEpisodes() const { return damage_episodes_; }
  /// Events in time order. Each damage episode logs one "damage" event when it starts; its text
  /// names the joint and its peak demand so far and is final when the episode ends.
  const std::vector<SimEvent>& events() const { return events_; }

private:
  struct Grasp
  {
    GraspKind kind = GraspKind::NONE;
    std::string name;
    size_t index = 0;
    Eigen::Quaterniond tool_orientation_at_grasp;
    double device_angle_at_grasp = 0.0;
    double last_twist = 0.0;  ///< committed twist since the grasp, for unwrapping
    double lever_m = 0.0;
  };

  bool faultActive(Fault::Type type, int joint = -2) const;
  void tryGrasp();
  double twistAbout(const Eigen::Quaterniond& now, const Eigen::Vector3d& axis) const;
  void updateReading();
  void log(const std::string& type, const std::string& text);
  /// Starts or extends the damage episode for this step's overloaded `demand`.
  void recordOverload(const Eigen::VectorXd& demand);
  void endDamageEpisode();
  static std::string describe(const DamageEpisode& episode);

  SceneConfig config_;
  CompliantBase base_;
  TrajectoryExecutor executor_;
  std::vector<Valve> valves_;
  std::vector<Eigen::Isometry3d> valve_frames_world_;  ///< per valve, fixed
  std::vector<EStop> estops_;
  std::vector<GroceryItem> items_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_ { 0.0, 1.0 };

  double time_s_ = 0.0;
  uint64_t steps_ = 0;
  Eigen::VectorXd q_, qd_, q_hold_, effort_;
  Eigen::Vector3d tool_velocity_world_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tool_position_world_ = Eigen::Vector3d::Zero();
  // Per-step buffers, sized once: a step allocates nothing.
  std::vector<Eigen::Isometry3d> frames_;
  Eigen::VectorXd q_des_, qd_des_, qd_cmd_, q_next_, demand_, wrench_torques_;
  Eigen::Vector3d tool_accel_world_ = Eigen::Vector3d::Zero();
  Vector6d mount_wrench_world_ = Vector6d::Zero();
  double gripper_rad_ = -1.5708;  // open
  bool gripper_close_ = false;
  double gripper_max_effort_nm_ = 10.0;
  double gripper_effort_nm_ = 0.0;
  Grasp grasp_;
  JointReading reading_;
  std::vector<Fault> faults_;
  std::vector<bool> fault_started_;
  std::vector<DamageEpisode> damage_episodes_;
  size_t damage_event_index_ = 0;  ///< the ongoing episode's "damage" entry in events_
  std::vector<SimEvent> events_;
};

}  // namespace adaptive_bt::sim
