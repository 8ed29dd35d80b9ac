#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "adaptive_bt/perception/camera_intrinsics.h"
#include "adaptive_bt/perception/gray_image.h"
#include "adaptive_bt/perception/handle_model.h"

namespace adaptive_bt::perception
{
struct HandleAngleOptions
{
  int angle_bins = 360;                 ///< samples per turn (rounded up to a multiple of the handle's order)
  int radial_bins = 24;                 ///< samples across the ring
  double inner_radius_fraction = 0.35;  ///< the ring starts this far out (of the handle's radius): the hub is round
  double outer_radius_fraction = 1.0;   ///< and ends here (a wheel's rim is left out: it is round too)
  double min_score = 0.3;               ///< a weaker match is reported as not measured
  /// The hub is searched for within this distance (in the handle's plane) of where the device
  /// pose puts it: the pose comes from a tag 10–20 cm away, and a tag's rotation is its
  /// least certain part (several degrees near head-on), so the hub may be 1–3 cm off.
  /// 0: trust the pose.
  double hub_search_radius_m = 0.03;
};

/// The handle's angle from one image, modulo its symmetry.
struct HandleAngleMeasurement
{
  bool measured = false;
  double angle_rad = 0.0;     ///< in [0, symmetry_rad)
  double symmetry_rad = 0.0;  ///< the model's symmetry (0: nothing measured)
  double score = 0.0;         ///< the template match's normalised correlation, −1…1
  /// Where the hub was found, in the handle's plane (device x, y), relative to where the
  /// device pose put it.
  Eigen::Vector2d hub_offset_m = Eigen::Vector2d::Zero();
  std::string message;  ///< why not measured
};

/// Rotation-invariant template matching of a handle (OpenCV, private to this class).
///
/// The image is resampled on a polar grid around the hub in the handle's plane, through the
/// device pose the tags gave (so the view is rectified: a tilted handle becomes a head-on
/// one, and a rotation becomes a shift along the angle axis). A template drawn from the
/// handle model at angle 0 on the same grid is correlated with it at every shift at once
/// (OpenCV's DFT, per ring; each ring's mean is removed first, so round parts such as the hub
/// and the rim and smooth lighting drop out). The symmetry is explicit: the correlation is
/// averaged over the handle's N identical positions before the peak is taken, which
/// sub-bin interpolation refines, and the angle comes out modulo 2π/N.
///
/// The hub itself is searched for around where the pose puts it, coarse to fine: the match
/// score on a coarse polar grid over a 5 × 5 lattice of centres, again on a finer lattice
/// around the best, then on the full grid around that; the best centre gives the angle.
///
/// Threading: estimate() is const and keeps no state; any number of threads may call it.
class HandleAngleEstimator
{
public:
  /// Throws std::invalid_argument for a handle without an angle (Kind::NONE) or without size.
  explicit HandleAngleEstimator(const HandleModel& model, const HandleAngleOptions& options = {});
  ~HandleAngleEstimator();
  HandleAngleEstimator(HandleAngleEstimator&&) noexcept;
  HandleAngleEstimator& operator=(HandleAngleEstimator&&) noexcept;

  /// The handle's angle in `image`, given the device frame in the camera's optical frame.
  /// Not measured (with the reason) when the ring leaves the image, lies behind the camera,
  /// or the best match scores below min_score.
  HandleAngleMeasurement estimate(const GrayImage& image, const CameraIntrinsics& intrinsics,
                                  const Eigen::Isometry3d& camera_T_device) const;

  const HandleModel& model() const;

private:
  struct Template;
  std::unique_ptr<Template> template_;
};

}  // namespace adaptive_bt::perception
