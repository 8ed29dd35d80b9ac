#include "adaptive_bt/sim/estop.h"

#include <algorithm>
#include <stdexcept>

namespace adaptive_bt::sim
{
EStop::EStop(const EStopParams& params, bool latched) : p_(params), latched_(latched)
{
  if (!(p_.latch_at_m > 0) || !(p_.stop_at_m > p_.latch_at_m) || !(p_.k_n_per_m >= 0) || !(p_.snap_drop > 0) ||
      p_.snap_drop > 1 || !(p_.reset_angle_rad > 0))
    throw std::invalid_argument("estop " + p_.name +
                                ": need 0 < latch_at_m < stop_at_m, k_n_per_m >= 0, 0 < snap_drop <= 1, "
                                "reset_angle_rad > 0");
  if (latched_)
    stroke_m_ = p_.latch_at_m;
}

double EStop::pushForceAt(double x) const
{
  if (x <= 0.0)
    return 0.0;
  double f = p_.preload_n + p_.k_n_per_m * std::min(x, p_.stop_at_m);
  if (latched_ || x >= p_.latch_at_m)
    f *= p_.snap_drop;
  if (x > p_.stop_at_m)
    f += p_.end_stop_stiffness_n_per_m * (x - p_.stop_at_m);
  return f;
}

void EStop::press(double x)
{
  if (x >= p_.latch_at_m && !latched_)
  {
    latched_ = true;
    ++latch_count_;
  }
  // A latched head stays down at the latch; a released one follows the presser up.
  stroke_m_ = latched_ ? std::max(p_.latch_at_m, std::max(0.0, x)) : std::max(0.0, x);
}

double EStop::twistTorqueAt(double angle) const
{
  if (!latched_ || angle <= 0.0)
    return 0.0;
  return p_.tau_reset_nm + p_.twist_k_nm_rad * angle;
}

void EStop::twistTo(double angle)
{
  twist_rad_ = latched_ ? std::max(0.0, angle) : 0.0;
  if (latched_ && twist_rad_ >= p_.reset_angle_rad)
  {
    latched_ = false;
    twist_rad_ = 0.0;
    stroke_m_ = 0.0;
  }
}

}  // namespace adaptive_bt::sim
