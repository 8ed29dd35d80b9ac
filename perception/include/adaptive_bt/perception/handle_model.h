#pragma once

#include <algorithm>
#include <cmath>

namespace adaptive_bt::perception
{
/// What a device's handle looks like, in the device frame's x–y plane (the handle's plane,
/// origin at the hub, +x the handle's direction at angle 0).
struct HandleModel
{
  enum class Kind
  {
    NONE,   ///< nothing to measure an angle on (an e-stop's round head)
    T_BAR,  ///< a bar through the hub, along +x at angle 0
    WHEEL,  ///< a rim on `spokes` spokes, the first along +x at angle 0
  };
  Kind kind = Kind::NONE;
  double radius_m = 0.0;  ///< T-bar: half its length; wheel: the rim's outer radius
  double width_m = 0.0;   ///< T-bar: the bar's diameter; wheel: the width of the rim and the spokes
  int spokes = 0;         ///< wheel only
  /// Whether the handle shows brighter than what lies behind it (bare metal on a painted body).
  bool brighter_than_background = true;

  /// The turn after which the handle looks the same: π for a T-bar, 2π/N for a wheel of N
  /// spokes, 0 when there is no angle to measure.
  double symmetryRad() const
  {
    switch (kind)
    {
      case Kind::T_BAR:
        return M_PI;
      case Kind::WHEEL:
        return spokes > 0 ? 2.0 * M_PI / spokes : 0.0;
      case Kind::NONE:
        return 0.0;
    }
    return 0.0;
  }
  /// How many times the handle repeats itself in one turn (0: no angle).
  int order() const { return kind == Kind::T_BAR ? 2 : kind == Kind::WHEEL ? spokes : 0; }
};

/// How far apart two angles are when angles `period` apart look the same (a handle's
/// symmetry): in [0, period / 2].
inline double angleDistanceModulo(double a_rad, double b_rad, double period_rad)
{
  double d = std::fmod(a_rad - b_rad, period_rad);
  if (d < 0.0)
    d += period_rad;
  return std::min(d, period_rad - d);
}

}  // namespace adaptive_bt::perception
