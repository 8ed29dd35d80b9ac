#pragma once

#include <string>

namespace adaptive_bt::sim
{
/// A multi-turn valve (needle or globe), from its YAML (SIM_PARAMS.md §2.3–2.4).
/// \code
///   name: needle_valve_NLS012
///   handle: T_bar | handwheel
///   handle_radius_m: 0.0275     lever of a grasp at the handle's end (T-bar half length, wheel radius)
///   handle_width_m: 0.0126      what the camera sees of it: the T-bar's diameter, a wheel's rim and spokes
///   spokes: 3                   a wheel's spokes (a T-bar: unused)
///   turns: 5                    fully open to closed
///   tau_run_nm: 0.15            running (packing) torque
///   k_break: 1.5                stiction: breakaway from rest = k_break * tau_run
///   seat_contact_deg: 30        seat engagement begins this far before closed
///   tau_tight_nm: 2.0           seating torque at closed
///   k_unseat: 1.2               opening a seated valve needs k_unseat * the seating torque reached
///   damping_nm_s: 0.01
///   wall_stiffness_nm_rad: 500  beyond closed (and before fully open): a stiff wall
///   stiffness_scale: 1          scales tau_run, tau_tight (the authors' "stiff" = 5)
/// \endcode
struct ValveParams
{
  std::string name = "valve";
  std::string handle = "T_bar";
  double handle_radius_m = 0.0275;
  double handle_width_m = 0.0126;
  int spokes = 3;
  double turns = 5.0;
  double tau_run_nm = 0.15;
  double k_break = 1.5;
  double seat_contact_rad = 0.5236;
  double tau_tight_nm = 2.0;
  double k_unseat = 1.2;
  double damping_nm_s = 0.01;
  double wall_stiffness_nm_rad = 500.0;
  double stiffness_scale = 1.0;
};

/// Torque a valve stem applies to its handle. The handle angle θ (rad) grows in the closing
/// direction from 0 (fully open) to closedAngle(). A threaded stem does not backdrive: at rest
/// it applies no torque except the elastic wall when pressed beyond closed.
///
/// Coupling is quasi-static: the simulator proposes the next handle angle from the arm's
/// motion, asks torqueAt() what the valve would resist with, and commits with moveTo() only if
/// the arm can deliver it — stable at any wall stiffness and step.
class Valve
{
public:
  explicit Valve(const ValveParams& params, double rotation_from_closed_rad = 3.14);

  const ValveParams& params() const { return p_; }
  double angle() const { return theta_; }
  double closedAngle() const { return theta_closed_; }
  /// Rotation still needed to close (≥ 0 while not closed).
  double rotationToClosed() const { return theta_closed_ - theta_; }
  /// The seating torque was reached (the paper's "tight").
  bool isTight() const { return max_seat_nm_ >= 0.95 * p_.tau_tight_nm * p_.stiffness_scale; }
  double maxSeatingTorqueNm() const { return max_seat_nm_; }

  /// Torque (about the closing direction) the valve applies when the handle goes from the
  /// current angle to `theta_next` at `omega_rad_s`: negative resists closing, positive
  /// resists opening. Does not change the state.
  double torqueAt(double theta_next, double omega_rad_s) const;
  /// Commits a motion to `theta_next`.
  void moveTo(double theta_next, double omega_rad_s);

  /// Seating torque alone at θ (0 before seat contact), for tests and plots.
  double seatTorque(double theta) const;

private:
  ValveParams p_;
  double theta_closed_;
  double theta_;
  double max_seat_nm_ = 0.0;
  bool at_rest_ = true;
  bool broken_away_ = true;  // opening a seated valve must break away first
};

}  // namespace adaptive_bt::sim
