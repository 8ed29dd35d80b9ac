#pragma once

#include <string>

namespace adaptive_bt::sim
{
/// A push-lock, turn-to-reset emergency stop (IDEC HW1X), SIM_PARAMS.md §2.2–2.4.
/// \code
///   name: estop_IDEC_HW1X_BV411R
///   head_dia_m: 0.040
///   preload_n: 10
///   k_n_per_m: 8000           push force = preload + k * stroke   (54 N at the latch)
///   latch_at_m: 0.0055        latches down here (datasheet minimum stroke for direct opening)
///   stop_at_m: 0.010          hard end stop (datasheet maximum stroke)
///   snap_drop: 0.6            after the latch the force drops by this factor
///   end_stop_stiffness_n_per_m: 200000
///   reset_angle_deg: 60       twisting the latched head this far releases it
///   tau_reset_nm: 0.4         torque to twist it, plus twist_k_nm_rad * angle
///   twist_k_nm_rad: 0.5
/// \endcode
struct EStopParams
{
  std::string name = "estop";
  double head_dia_m = 0.040;
  double preload_n = 10.0;
  double k_n_per_m = 8000.0;
  double latch_at_m = 0.0055;
  double stop_at_m = 0.010;
  double snap_drop = 0.6;
  double end_stop_stiffness_n_per_m = 2e5;
  double reset_angle_rad = 1.0472;
  double tau_reset_nm = 0.4;
  double twist_k_nm_rad = 0.5;
};

class EStop
{
public:
  explicit EStop(const EStopParams& params, bool latched = false);
  const EStopParams& params() const { return p_; }

  bool isLatched() const { return latched_; }
  double stroke() const { return stroke_m_; }
  double twist() const { return twist_rad_; }
  int latchCount() const { return latch_count_; }

  /// Force (N, ≥ 0, pushing the presser back out) at stroke `x_m` (0 = released height).
  double pushForceAt(double x_m) const;
  /// The presser is at stroke x (< 0: not touching). Latches at latch_at_m.
  void press(double x_m);
  /// Torque (N·m, resisting) to hold the head twisted by `angle_rad` (only a latched head turns).
  double twistTorqueAt(double angle_rad) const;
  /// The head is twisted to `angle_rad`; past reset_angle_rad a latched button releases.
  void twistTo(double angle_rad);

private:
  EStopParams p_;
  bool latched_;
  double stroke_m_ = 0.0;
  double twist_rad_ = 0.0;
  int latch_count_ = 0;
};

}  // namespace adaptive_bt::sim
