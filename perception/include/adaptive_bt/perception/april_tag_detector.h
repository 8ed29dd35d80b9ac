#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "adaptive_bt/perception.h"
#include "adaptive_bt/perception/camera_intrinsics.h"
#include "adaptive_bt/perception/gray_image.h"

namespace adaptive_bt::perception
{
/// Settings of Debian's apriltag detector (SIM_PARAMS.md §3: on 2 cores one thread and a
/// decimation of 2 are fastest).
struct AprilTagDetectorOptions
{
  int nthreads = 1;
  double quad_decimate = 2.0;
  double quad_sigma = 0.0;
  /// A 4 × 4 tile whose grey levels span less than this is not segmented (the library's
  /// default is 5). Sensor noise of a few grey levels spans more than 5 in every tile, and
  /// segmenting that noise made detection 8 times slower; a tag's black-to-white step is
  /// well above 25 even in dim light.
  int min_white_black_diff = 25;
  bool refine_edges = true;
  double decode_sharpening = 0.25;
  int max_corrected_bits = 1;         ///< bit errors the decoder may correct (the library's default is 2)
  double min_decision_margin = 25.0;  ///< weaker decodes are dropped as unreliable
  /// The pose estimator's object-space error over the tag's size squared, above which a
  /// detection is dropped as a gross outlier: a tag partly hidden (by a handle in front of it)
  /// can decode well with its quad cut, and its pose centimetres off. On rendered views
  /// whole tags stayed below 1.6e-3; cut ones spread from 1.7e-4 to 3e-2, so this catches
  /// only the worst of them: keep tags where handles cannot hide them.
  double max_relative_pose_error = 5e-3;
};

/// tag36h11 detection and pose with Debian's libapriltag (kept private to this class).
///
/// detect() finds every tag36h11 tag in an image and estimates the pose of those whose size
/// it is told (estimate_tag_pose, the library's only exported pose estimator). Tags of
/// unknown size are left out: without a size a pose has no scale. So are weak decodes and
/// poses that fit their corners badly (see the options).
///
/// Threading: one thread at a time per instance (the library keeps per-detector state).
class AprilTagDetector
{
public:
  /// The edge of the tag's black square in metres for an id; ≤ 0 for an id not to report.
  using TagSizeFn = std::function<double(int id)>;

  explicit AprilTagDetector(const AprilTagDetectorOptions& options = {});
  ~AprilTagDetector();
  AprilTagDetector(const AprilTagDetector&) = delete;
  AprilTagDetector& operator=(const AprilTagDetector&) = delete;

  /// The tags in `image` (of `intrinsics`' size), poses in the camera's optical frame, sorted
  /// by id. Throws std::invalid_argument when the image and the intrinsics disagree in size.
  std::vector<TagObservation> detect(const GrayImage& image, const CameraIntrinsics& intrinsics,
                                     const TagSizeFn& tag_size_m);

  const AprilTagDetectorOptions& options() const { return options_; }

private:
  struct Library;
  AprilTagDetectorOptions options_;
  std::unique_ptr<Library> library_;
};

}  // namespace adaptive_bt::perception
