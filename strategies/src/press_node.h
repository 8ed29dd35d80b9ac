#pragma once
// Private to the strategies library: one attempt of a ButtonPressStrategy.

#include <Eigen/Geometry>
#include <string>

#include "adaptive_bt/core/tree_node.h"
#include "adaptive_bt/motion_planner.h"
#include "adaptive_bt/perception.h"
#include "gripper_settle.h"

namespace adaptive_bt::strategies
{
class ButtonPressStrategy;

/// Closes the jaws into a pusher, perceives the button, plans and moves to the pre-press pose
/// on its axis, pushes in a straight line until the measured stroke reaches the press stroke (at
/// most the planned maximum push) and retracts in a straight line to the pre-press pose
/// (ButtonPressStrategy has the parameters). SUCCESS when back at the
/// pre-press pose; FAILURE with a noted reason when the button is not found well enough, a
/// plan fails, or a motion does not arrive (e.g. the arm stopped by an overload).
class PressNode : public StatefulActionNode
{
public:
  PressNode(const std::string& name, const NodeConfig& config, ButtonPressStrategy* owner);
  static PortsList providedPorts() { return {}; }

protected:
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override;

private:
  enum class Phase
  {
    CLOSING,
    PERCEIVING,
    PLANNING_APPROACH,
    APPROACHING,
    PLANNING_PUSH,
    PUSHING,
    PLANNING_RETRACT,
    RETRACTING,
  };

  NodeStatus fail(const std::string& why);
  /// The tool at the head's top, pointing into the button, upright.
  static Eigen::Isometry3d uprightAtTop(const Eigen::Isometry3d& device_pose_base);
  /// Plans a straight tool motion to `pose`; the next phase is `planning`.
  NodeStatus requestStraight(const Eigen::Isometry3d& pose, double speed_m_s, Phase planning, const std::string& what);
  /// Polls the plan of `what`; when it is there, starts it and moves to phase `moving`.
  NodeStatus startWhenPlanned(Phase moving, const std::string& what);
  /// Polls the motion of `what`; true when it arrived (FAILURE noted otherwise).
  NodeStatus waitForMotion(const std::string& what, bool& arrived);

  ButtonPressStrategy* owner_;
  Phase phase_ = Phase::CLOSING;
  Eigen::Isometry3d pre_press_ = Eigen::Isometry3d::Identity();  ///< base frame
  Eigen::Isometry3d press_ = Eigen::Isometry3d::Identity();
  GripperSettle settle_;
};

}  // namespace adaptive_bt::strategies
