#include "adaptive_bt/perception/april_tag_detector.h"

#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/tag36h11.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace adaptive_bt::perception
{
/// The library's objects, created and destroyed together.
struct AprilTagDetector::Library
{
  apriltag_family_t* family = nullptr;
  apriltag_detector_t* detector = nullptr;

  Library(const AprilTagDetectorOptions& o)
  {
    family = tag36h11_create();
    detector = apriltag_detector_create();
    if (!family || !detector)
    {
      release();
      throw std::runtime_error("AprilTagDetector: the apriltag library could not create its detector");
    }
    apriltag_detector_add_family_bits(detector, family, o.max_corrected_bits);
    detector->nthreads = o.nthreads;
    detector->quad_decimate = float(o.quad_decimate);
    detector->quad_sigma = float(o.quad_sigma);
    detector->refine_edges = o.refine_edges;
    detector->decode_sharpening = o.decode_sharpening;
    detector->qtp.min_white_black_diff = o.min_white_black_diff;
  }
  ~Library() { release(); }
  void release()
  {
    if (detector)
      apriltag_detector_destroy(detector);
    if (family)
      tag36h11_destroy(family);
    detector = nullptr;
    family = nullptr;
  }
};

namespace
{
/// Destroys a detection list however detect() leaves.
struct DetectionList
{
  zarray_t* list;
  ~DetectionList()
  {
    if (list)
      apriltag_detections_destroy(list);
  }
};

/// estimate_tag_pose allocates R and t as matd_t; Debian's library exports no matd_destroy,
/// and a matd_t is one calloc'd block, so free() releases it (SIM_PARAMS.md §3, pitfall 1).
struct PoseMatrices
{
  apriltag_pose_t pose { nullptr, nullptr };
  ~PoseMatrices()
  {
    std::free(pose.R);
    std::free(pose.t);
  }
};
}  // namespace

AprilTagDetector::AprilTagDetector(const AprilTagDetectorOptions& options)
    : options_(options), library_(std::make_unique<Library>(options))
{
  if (options.nthreads < 1 || !(options.quad_decimate >= 1.0) || options.max_corrected_bits < 0 ||
      options.max_corrected_bits > 3 || !(options.max_relative_pose_error > 0.0))
    throw std::invalid_argument(
        "AprilTagDetector: expected nthreads >= 1, quad_decimate >= 1, max_corrected_bits in 0..3 and "
        "max_relative_pose_error > 0");
}

AprilTagDetector::~AprilTagDetector() = default;

std::vector<TagObservation> AprilTagDetector::detect(const GrayImage& image, const CameraIntrinsics& intrinsics,
                                                     const TagSizeFn& tag_size_m)
{
  if (image.width != intrinsics.width || image.height != intrinsics.height ||
      image.size() != size_t(image.width) * size_t(image.height))
    throw std::invalid_argument("AprilTagDetector::detect: the image is " + std::to_string(image.width) + " x " +
                                std::to_string(image.height) + " with " + std::to_string(image.size()) +
                                " pixels; the camera's intrinsics are for " + std::to_string(intrinsics.width) + " x " +
                                std::to_string(intrinsics.height));
  // image_u8_t's fields are const: it can only be initialised. The library reads, never writes.
  image_u8_t wrapped { image.width, image.height, image.width, const_cast<uint8_t*>(image.data()) };
  DetectionList detections { apriltag_detector_detect(library_->detector, &wrapped) };

  // The library's corner coordinates put a pixel's centre at +0.5, as ours do (checked on
  // rendered tags: with the other convention every pose came out 0.45 px off).
  const double pixel_offset = 0.0;
  std::vector<TagObservation> out;
  for (int i = 0; i < zarray_size(detections.list); ++i)
  {
    apriltag_detection_t* det = nullptr;
    zarray_get(detections.list, i, &det);
    if (det->decision_margin < options_.min_decision_margin)
      continue;
    const double size_m = tag_size_m ? tag_size_m(det->id) : 0.0;
    if (!(size_m > 0.0))
      continue;
    apriltag_detection_info_t info {
      det, size_m, intrinsics.fx, intrinsics.fy, intrinsics.cx - pixel_offset, intrinsics.cy - pixel_offset
    };
    PoseMatrices m;
    const double error = estimate_tag_pose(&info, &m.pose);
    if (!m.pose.R || !m.pose.t || !(error <= options_.max_relative_pose_error * size_m * size_m))
      continue;
    TagObservation tag;
    tag.id = det->id;
    tag.hamming = det->hamming;
    tag.decision_margin = det->decision_margin;
    tag.pose_error = error;
    Eigen::Matrix3d r;
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col)
        r(row, col) = MATD_EL(m.pose.R, row, col);
    tag.pose_camera.linear() = r;
    tag.pose_camera.translation() =
        Eigen::Vector3d(MATD_EL(m.pose.t, 0, 0), MATD_EL(m.pose.t, 1, 0), MATD_EL(m.pose.t, 2, 0));
    out.push_back(tag);
  }
  std::sort(out.begin(), out.end(), [](const TagObservation& a, const TagObservation& b) { return a.id < b.id; });
  return out;
}

}  // namespace adaptive_bt::perception
