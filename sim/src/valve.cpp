#include "adaptive_bt/sim/valve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace adaptive_bt::sim
{
namespace
{
constexpr double kRestRadS = 1e-4;
}

Valve::Valve(const ValveParams& params, double rotation_from_closed_rad) : p_(params)
{
  if (!(p_.turns > 0) || !(p_.tau_run_nm >= 0) || !(p_.tau_tight_nm > 0) || !(p_.seat_contact_rad > 0) ||
      !(p_.handle_radius_m > 0) || !(p_.wall_stiffness_nm_rad > 0) || !(p_.stiffness_scale > 0) || p_.k_break < 1.0 ||
      p_.k_unseat < 1.0)
    throw std::invalid_argument("valve " + p_.name +
                                ": turns, tau_tight_nm, seat_contact_rad, handle_radius_m, wall_stiffness_nm_rad and "
                                "stiffness_scale must be positive, tau_run_nm not negative, k_break and k_unseat >= 1");
  theta_closed_ = 2.0 * M_PI * p_.turns;
  theta_ = std::clamp(theta_closed_ - rotation_from_closed_rad, 0.0, theta_closed_);
  if (theta_ >= theta_closed_ - p_.seat_contact_rad)
  {
    // Starting seated: it was tightened to the seating torque at this angle.
    max_seat_nm_ = seatTorque(theta_);
    broken_away_ = max_seat_nm_ <= p_.tau_run_nm * p_.stiffness_scale;
  }
}

double Valve::seatTorque(double theta) const
{
  const double delta = theta - (theta_closed_ - p_.seat_contact_rad);
  if (delta <= 0.0)
    return 0.0;
  const double d0 = p_.seat_contact_rad / 3.0;
  const double tight = p_.tau_tight_nm * p_.stiffness_scale;
  const double clipped = std::min(delta, p_.seat_contact_rad);
  double tau = tight * (std::exp(clipped / d0) - 1.0) / (std::exp(p_.seat_contact_rad / d0) - 1.0);
  if (theta > theta_closed_)
    tau += p_.wall_stiffness_nm_rad * (theta - theta_closed_);
  return tau;
}

double Valve::torqueAt(double theta_next, double omega) const
{
  const double run = p_.tau_run_nm * p_.stiffness_scale;
  const double moving = std::fabs(omega) > kRestRadS;
  if (!moving)
    return theta_ > theta_closed_ ? -p_.wall_stiffness_nm_rad * (theta_ - theta_closed_) : 0.0;
  const double friction = (at_rest_ ? p_.k_break * run : run) + p_.damping_nm_s * std::fabs(omega);
  if (omega > 0.0)
    return -(friction + seatTorque(theta_next));
  // Opening: a seated valve first needs the unseating torque; the back seat at fully open.
  double tau = friction;
  if (!broken_away_)
    tau = std::max(tau, p_.k_unseat * max_seat_nm_);
  if (theta_next < 0.0)
    tau += p_.wall_stiffness_nm_rad * (-theta_next);
  return tau;
}

void Valve::moveTo(double theta_next, double omega)
{
  const bool moving = std::fabs(omega) > kRestRadS;
  if (moving && omega > 0.0)
  {
    max_seat_nm_ = std::max(max_seat_nm_, seatTorque(theta_next));
    broken_away_ = false;  // whatever it reached must be broken away to open again
  }
  if (moving && omega < 0.0)
  {
    broken_away_ = true;
    if (theta_next < theta_closed_ - p_.seat_contact_rad)
      max_seat_nm_ = 0.0;
  }
  if (!moving && max_seat_nm_ <= p_.tau_run_nm * p_.stiffness_scale)
    broken_away_ = true;
  at_rest_ = !moving;
  theta_ = theta_next;
}

}  // namespace adaptive_bt::sim
