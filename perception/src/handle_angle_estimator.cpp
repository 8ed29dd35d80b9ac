#include "adaptive_bt/perception/handle_angle_estimator.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace adaptive_bt::perception
{
namespace
{
/// Whether a point of the handle's plane (device frame, metres) lies on the handle at angle 0.
bool onHandle(const HandleModel& h, double x, double y)
{
  const double half_width = 0.5 * h.width_m;
  if (h.kind == HandleModel::Kind::T_BAR)
    return std::abs(x) <= h.radius_m && std::abs(y) <= half_width;
  // A wheel: a spoke from the hub along each multiple of 2π/N (the rim is round and left out).
  for (int k = 0; k < h.spokes; ++k)
  {
    const double a = 2.0 * M_PI * k / h.spokes;
    const double along = std::cos(a) * x + std::sin(a) * y;
    const double across = -std::sin(a) * x + std::cos(a) * y;
    if (along >= 0.0 && along <= h.radius_m && std::abs(across) <= half_width)
      return true;
  }
  return false;
}

/// Removes each row's mean (a ring of constant radius): what is round carries no angle.
void removeRowMeans(cv::Mat& m)
{
  for (int r = 0; r < m.rows; ++r)
  {
    cv::Mat row = m.row(r);
    row -= cv::mean(row)[0];
  }
}
}  // namespace

struct HandleAngleEstimator::Template
{
  HandleModel model;
  HandleAngleOptions options;
  int angle_bins = 0;
  std::vector<double> radii_m;
  cv::Mat spectrum;  ///< the template's DFT, per row
  double norm = 0.0;
};

HandleAngleEstimator::HandleAngleEstimator(const HandleModel& model, const HandleAngleOptions& options)
    : template_(std::make_unique<Template>())
{
  if (model.order() < 1 || !(model.radius_m > 0.0) || !(model.width_m > 0.0))
    throw std::invalid_argument(
        "HandleAngleEstimator: the handle needs an angle to measure: a T-bar or a wheel with spokes, a positive "
        "radius and width");
  if (options.angle_bins < 8 || options.radial_bins < 2 ||
      !(options.inner_radius_fraction >= 0.0 && options.inner_radius_fraction < options.outer_radius_fraction))
    throw std::invalid_argument(
        "HandleAngleEstimator: expected angle_bins >= 8, radial_bins >= 2 and 0 <= inner_radius_fraction < "
        "outer_radius_fraction");
  Template& t = *template_;
  t.model = model;
  t.options = options;
  // A whole number of bins per symmetric sector, so the folding below is exact.
  const int order = model.order();
  t.angle_bins = order * ((options.angle_bins + order - 1) / order);
  for (int j = 0; j < options.radial_bins; ++j)
  {
    const double f = options.inner_radius_fraction +
                     (options.outer_radius_fraction - options.inner_radius_fraction) * (j + 0.5) / options.radial_bins;
    t.radii_m.push_back(f * model.radius_m);
  }
  // The template on the polar grid, each cell's coverage from 4 × 4 samples (the bar's edges
  // fall between bins).
  cv::Mat polar(options.radial_bins, t.angle_bins, CV_32F);
  const int s = 4;
  const double dr =
      (options.outer_radius_fraction - options.inner_radius_fraction) * model.radius_m / options.radial_bins;
  for (int j = 0; j < polar.rows; ++j)
    for (int k = 0; k < polar.cols; ++k)
    {
      int inside = 0;
      for (int a = 0; a < s; ++a)
        for (int b = 0; b < s; ++b)
        {
          const double theta = 2.0 * M_PI * (k + (a + 0.5) / s - 0.5) / t.angle_bins;
          const double r = t.radii_m[j] + dr * ((b + 0.5) / s - 0.5);
          inside += onHandle(model, r * std::cos(theta), r * std::sin(theta));
        }
      const float coverage = float(inside) / float(s * s);
      polar.at<float>(j, k) = model.brighter_than_background ? coverage : -coverage;
    }
  removeRowMeans(polar);
  t.norm = cv::norm(polar);
  cv::dft(polar, t.spectrum, cv::DFT_ROWS | cv::DFT_COMPLEX_OUTPUT);
}

HandleAngleEstimator::~HandleAngleEstimator() = default;
HandleAngleEstimator::HandleAngleEstimator(HandleAngleEstimator&&) noexcept = default;
HandleAngleEstimator& HandleAngleEstimator::operator=(HandleAngleEstimator&&) noexcept = default;

const HandleModel& HandleAngleEstimator::model() const
{
  return template_->model;
}

HandleAngleMeasurement HandleAngleEstimator::estimate(const GrayImage& image, const CameraIntrinsics& intrinsics,
                                                      const Eigen::Isometry3d& camera_T_device) const
{
  const Template& t = *template_;
  HandleAngleMeasurement m;
  m.symmetry_rad = t.model.symmetryRad();
  if (image.empty() || image.pixels.size() != size_t(image.width) * size_t(image.height))
  {
    m.message = "the image is empty or its pixel count does not match its size";
    return m;
  }
  // Where each polar cell of the handle's plane lands in the image (remap's convention puts a
  // pixel's centre on integers, ours at +0.5).
  const int rows = int(t.radii_m.size());
  cv::Mat map_x(rows, t.angle_bins, CV_32F), map_y(rows, t.angle_bins, CV_32F);
  for (int k = 0; k < t.angle_bins; ++k)
  {
    const double theta = 2.0 * M_PI * k / t.angle_bins;
    const Eigen::Vector3d dir(std::cos(theta), std::sin(theta), 0.0);
    for (int j = 0; j < rows; ++j)
    {
      const Eigen::Vector3d p = camera_T_device * (t.radii_m[size_t(j)] * dir);
      if (p.z() <= 1e-3)
      {
        m.message = "the handle lies behind the camera";
        return m;
      }
      const Eigen::Vector2d uv = intrinsics.project(p);
      if (!intrinsics.contains(uv, 1.0))
      {
        m.message = "the handle is not wholly in view";
        return m;
      }
      map_x.at<float>(j, k) = float(uv.x() - 0.5);
      map_y.at<float>(j, k) = float(uv.y() - 0.5);
    }
  }
  const cv::Mat source(image.height, image.width, CV_8U, const_cast<uint8_t*>(image.pixels.data()));
  cv::Mat polar_u8, polar;
  cv::remap(source, polar_u8, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  polar_u8.convertTo(polar, CV_32F);
  removeRowMeans(polar);
  const double norm = cv::norm(polar);
  if (norm < 1e-6)
  {
    m.message = "the handle's region is uniform";
    return m;
  }
  // Circular correlation at every shift: per row, spectrum(image) · conj(spectrum(template)).
  cv::Mat spectrum, product, correlation;
  cv::dft(polar, spectrum, cv::DFT_ROWS | cv::DFT_COMPLEX_OUTPUT);
  cv::mulSpectrums(spectrum, t.spectrum, product, cv::DFT_ROWS, /*conjB=*/true);
  cv::idft(product, correlation, cv::DFT_ROWS | cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
  cv::Mat summed;
  cv::reduce(correlation, summed, 0, cv::REDUCE_SUM, CV_64F);
  // The symmetry, explicitly: average the N shifts that look alike, then search one sector.
  const int order = t.model.order();
  const int sector = t.angle_bins / order;
  std::vector<double> folded(size_t(sector), 0.0);
  for (int k = 0; k < t.angle_bins; ++k)
    folded[size_t(k % sector)] += summed.at<double>(0, k) / (order * norm * t.norm);
  int best = 0;
  for (int k = 1; k < sector; ++k)
    if (folded[size_t(k)] > folded[size_t(best)])
      best = k;
  // Sub-bin peak from a parabola through the best bin and its (circular) neighbours.
  const double left = folded[size_t((best + sector - 1) % sector)];
  const double mid = folded[size_t(best)];
  const double right = folded[size_t((best + 1) % sector)];
  const double curvature = left - 2.0 * mid + right;
  const double offset = curvature < 0.0 ? std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5) : 0.0;
  m.score = mid;
  double angle = 2.0 * M_PI * (best + offset) / t.angle_bins;
  angle = std::fmod(angle + m.symmetry_rad, m.symmetry_rad);
  m.angle_rad = angle;
  if (m.score < t.options.min_score)
  {
    m.message = "the best handle match scores " + std::to_string(m.score) + ", below the minimum " +
                std::to_string(t.options.min_score);
    return m;
  }
  m.measured = true;
  return m;
}

}  // namespace adaptive_bt::perception
