#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace adaptive_bt::sim
{
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// One revolute joint of a serial arm, from its URDF (origin rpy = 0 for the Z1).
struct JointParams
{
  std::string name;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();  ///< in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     ///< in the joint frame
  double lower_rad = -3.14;
  double upper_rad = 3.14;
  double effort_limit_nm = 30.0;  ///< hard limit: beyond it the actuator is overloaded
  double velocity_limit_rad_s = 3.1415;
  double damping_nm_s = 1.0;
  double friction_nm = 1.0;
};

/// A link's mass and centre of mass, in the frame of the joint that moves it.
struct LinkInertial
{
  std::string name;
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
  /// Index of the joint whose frame carries the link (-1: the arm base).
  int frame = -1;
};

/// Kinematics and statics of a serial arm (the Unitree Z1 by default, from its URDF numbers).
///
/// Frames: `base` is the arm's mounting frame (link00); joint i's frame is its child link's;
/// the tool frame is link06 translated by `tool_offset_m` (the grasp centre between the jaws).
/// All results are in the base frame; the simulator places the base in the world.
class ArmModel
{
public:
  /// The Z1 of unitree_ros z1_description (const.xacro limits, URDF inertials, gripper links
  /// fixed to link06; SIM_PARAMS.md §1).
  static ArmModel z1();

  ArmModel(std::vector<JointParams> joints, std::vector<LinkInertial> links, Eigen::Vector3d tool_offset_m);

  size_t dof() const { return joints_.size(); }
  const std::vector<JointParams>& joints() const { return joints_; }
  const std::vector<LinkInertial>& links() const { return links_; }
  const Eigen::Vector3d& toolOffset() const { return tool_offset_m_; }
  double totalMassKg() const;

  /// Frames of every joint (after its rotation) and, last, the tool frame.
  std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q) const;
  Eigen::Isometry3d toolPose(const Eigen::VectorXd& q) const;

  /// Geometric Jacobian of a point fixed to the last link (base frame): rows 0–2 linear
  /// velocity of the point, rows 3–5 angular velocity. Default point: the tool centre.
  Jacobian jacobian(const Eigen::VectorXd& q) const;
  Jacobian jacobianAt(const Eigen::VectorXd& q, const Eigen::Vector3d& point_base_m) const;

  /// The same without allocating, for the simulator's step: frames into `out` (resized once),
  /// and τ = −Jᵀw computed joint by joint as z_i · (m + (p − o_i) × f), negated.
  void frames(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const;
  void externalWrenchTorques(const std::vector<Eigen::Isometry3d>& frames, const Vector6d& wrench_base,
                             const Eigen::Vector3d& point_base_m, Eigen::VectorXd& out) const;
  /// The wrench [force; moment] a rigid grasp at `point_base_m` passes to the arm when the
  /// grasped body can move only about one axis and resists that motion with `torque_nm`: of all
  /// the wrenches whose moment about the axis (through `axis_point_base_m` along the unit
  /// `axis_base`) is `torque_nm`, the one that loads the joints least, Σ τ_i², which is how an
  /// arm whose joints are equally stiff shares a statically indeterminate load (the bearing of
  /// the body takes the rest). Closed form: w = τ (JJᵀ)⁻¹c / (cᵀ(JJᵀ)⁻¹c), c = [a × r; a], with a
  /// small regularization near singular configurations. Allocates nothing.
  Vector6d leastEffortWrenchAbout(const std::vector<Eigen::Isometry3d>& frames, const Eigen::Vector3d& point_base_m,
                                  const Eigen::Vector3d& axis_point_base_m, const Eigen::Vector3d& axis_base,
                                  double torque_nm) const;
  /// The same from frames already computed (the simulator computes them once per step).
  Jacobian jacobianAt(const std::vector<Eigen::Isometry3d>& frames, const Eigen::Vector3d& point_base_m) const;
  Eigen::VectorXd gravityTorques(const std::vector<Eigen::Isometry3d>& frames, const Eigen::Vector3d& gravity,
                                 double payload_kg, const Eigen::Vector3d& payload_com_tool_m) const;

  /// Motor torques that hold the arm still against gravity (`gravity` in the base frame,
  /// default −9.81 z), optionally with a payload at `payload_com_tool_m` in the tool frame.
  Eigen::VectorXd gravityTorques(const Eigen::VectorXd& q, const Eigen::Vector3d& gravity = { 0, 0, -9.81 },
                                 double payload_kg = 0.0,
                                 const Eigen::Vector3d& payload_com_tool_m = Eigen::Vector3d::Zero()) const;

  /// Motor torques that balance an external wrench [force; moment] the environment applies to
  /// the arm at `point_base_m` (base frame): τ = −Jᵀ w.
  Eigen::VectorXd externalWrenchTorques(const Eigen::VectorXd& q, const Vector6d& wrench_base,
                                        const Eigen::Vector3d& point_base_m) const;

  struct IkOptions
  {
    int max_iterations = 300;
    double damping = 0.05;  ///< λ of the damped least squares
    double position_tolerance_m = 1e-4;
    double orientation_tolerance_rad = 1e-3;
    double orientation_weight = 0.3;  ///< metres per radian in the error norm
  };
  struct IkResult
  {
    Eigen::VectorXd q;
    bool converged = false;
    int iterations = 0;
    double position_error_m = 0.0;
    double orientation_error_rad = 0.0;
  };
  /// Damped least-squares IK from `seed` to a tool pose (base frame), within joint limits.
  IkResult inverseKinematics(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                             const IkOptions& options) const;
  IkResult inverseKinematics(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed) const
  {
    return inverseKinematics(target, seed, IkOptions());
  }

  /// True when every q_i is within its limits.
  bool withinLimits(const Eigen::VectorXd& q) const;

private:
  std::vector<JointParams> joints_;
  std::vector<LinkInertial> links_;
  Eigen::Vector3d tool_offset_m_;
};

}  // namespace adaptive_bt::sim
