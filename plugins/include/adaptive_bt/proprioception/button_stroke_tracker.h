#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace adaptive_bt::proprioception
{
/// A push button (an e-stop) as the robot knows it: where its cap is, which way is out, and the
/// numbers of its datasheet. Everything in the arm's base frame.
struct ButtonGeometry
{
  Eigen::Vector3d cap_base = Eigen::Vector3d::Zero();        ///< the released head's top centre
  Eigen::Vector3d axis_out_base = Eigen::Vector3d::UnitZ();  ///< unit, pointing out of the button
  double head_radius_m = 0.02;
  double latch_at_m = 0.0055;       ///< the head latches down at this stroke
  double reset_angle_rad = 1.0472;  ///< a latched head twisted this far releases
  /// How far past the latch depth (the reset angle) the measurement must go before the robot
  /// believes the latch (the release): the measurement's own error, so that a latch believed is
  /// one that happened. With none, a reading a hair past the depth from joint noise alone
  /// "latched" a head that was still short of it, and a task condition ended the push there.
  double latch_margin_m = 0.0;
  double reset_margin_rad = 0.0;
};

/// The button's stroke and latch measured the way the robot can: from the tool's position
/// along the button's axis (forward kinematics of the measured joint angles), not from the
/// device. While the tool presses the head (within its radius, below the cap) the stroke is
/// how far below the cap the tool is; a stroke reaching the latch depth latches the button,
/// which then stays down at the latch when the tool leaves. A latched button releases when
/// the held head has been twisted by the reset angle (the tool's rotation about the axis while
/// the gripper holds it, positive about +axis_out); the twist starts from zero at each grasp.
/// Call update() once per new joint-state reading.
class ButtonStrokeTracker
{
public:
  ButtonStrokeTracker(const ButtonGeometry& geometry, bool latched_at_start)
      : g_(geometry), latched_(latched_at_start), stroke_m_(latched_at_start ? geometry.latch_at_m : 0.0)
  {
    g_.axis_out_base.normalize();
  }

  /// `tool_base`: the tool frame from the measured joints; `holding`: the gripper reports a
  /// grasp (only a grasp at the head twists it).
  void update(const Eigen::Isometry3d& tool_base, bool holding)
  {
    const Eigen::Vector3d d = tool_base.translation() - g_.cap_base;
    const double along_m = d.dot(g_.axis_out_base);
    const double radial_m = (d - along_m * g_.axis_out_base).norm();
    const bool at_head = radial_m < g_.head_radius_m;
    const double pressed_m = at_head && along_m < 0.0 ? -along_m : 0.0;
    if (pressed_m >= g_.latch_at_m + g_.latch_margin_m)
      latched_ = true;
    const Eigen::Quaterniond tool(tool_base.linear());
    if (holding && at_head && holding_)
    {
      const Eigen::Quaterniond delta = tool * last_tool_.conjugate();
      const double angle = 2.0 * std::atan2(delta.vec().dot(g_.axis_out_base), delta.w());
      twist_rad_ = std::max(0.0, twist_rad_ + std::atan2(std::sin(angle), std::cos(angle)));
    }
    else if (!(holding && at_head))
      twist_rad_ = 0.0;
    holding_ = holding && at_head;
    last_tool_ = tool;
    if (latched_ && twist_rad_ >= g_.reset_angle_rad + g_.reset_margin_rad)
    {
      latched_ = false;
      twist_rad_ = 0.0;
    }
    stroke_m_ = latched_ ? std::max(g_.latch_at_m, pressed_m) : pressed_m;
  }

  /// Where the button is now in the base frame (the base may have moved since the start).
  void setPlacement(const Eigen::Vector3d& cap_base, const Eigen::Vector3d& axis_out_base)
  {
    g_.cap_base = cap_base;
    g_.axis_out_base = axis_out_base.normalized();
  }
  const ButtonGeometry& geometry() const { return g_; }

  double strokeM() const { return stroke_m_; }
  bool latched() const { return latched_; }
  double twistRad() const { return twist_rad_; }

private:
  ButtonGeometry g_;
  bool latched_;
  double stroke_m_;
  double twist_rad_ = 0.0;
  bool holding_ = false;
  Eigen::Quaterniond last_tool_ = Eigen::Quaterniond::Identity();
};

}  // namespace adaptive_bt::proprioception
