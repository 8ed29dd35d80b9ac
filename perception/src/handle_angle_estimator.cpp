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

/// A polar grid over the handle's ring and the template drawn on it.
struct PolarGrid
{
  int angle_bins = 0;
  std::vector<double> radii_m;
  std::vector<double> cos_theta, sin_theta;
  cv::Mat spectrum;  ///< the template's DFT, per row
  double norm = 0.0;
};

PolarGrid makeGrid(const HandleModel& model, int angle_bins, int radial_bins, double inner_fraction,
                   double outer_fraction)
{
  PolarGrid g;
  // A whole number of bins per symmetric sector, so the folding below is exact.
  const int order = model.order();
  g.angle_bins = order * ((angle_bins + order - 1) / order);
  for (int j = 0; j < radial_bins; ++j)
    g.radii_m.push_back((inner_fraction + (outer_fraction - inner_fraction) * (j + 0.5) / radial_bins) *
                        model.radius_m);
  for (int k = 0; k < g.angle_bins; ++k)
  {
    g.cos_theta.push_back(std::cos(2.0 * M_PI * k / g.angle_bins));
    g.sin_theta.push_back(std::sin(2.0 * M_PI * k / g.angle_bins));
  }
  // The template, each cell's coverage from 4 × 4 samples (the bar's edges fall between bins).
  cv::Mat polar(radial_bins, g.angle_bins, CV_32F);
  const int s = 4;
  const double dr = (outer_fraction - inner_fraction) * model.radius_m / radial_bins;
  for (int j = 0; j < polar.rows; ++j)
    for (int k = 0; k < polar.cols; ++k)
    {
      int inside = 0;
      for (int a = 0; a < s; ++a)
        for (int b = 0; b < s; ++b)
        {
          const double theta = 2.0 * M_PI * (k + (a + 0.5) / s - 0.5) / g.angle_bins;
          const double r = g.radii_m[size_t(j)] + dr * ((b + 0.5) / s - 0.5);
          inside += onHandle(model, r * std::cos(theta), r * std::sin(theta));
        }
      const float coverage = float(inside) / float(s * s);
      polar.at<float>(j, k) = model.brighter_than_background ? coverage : -coverage;
    }
  removeRowMeans(polar);
  g.norm = cv::norm(polar);
  cv::dft(polar, g.spectrum, cv::DFT_ROWS | cv::DFT_COMPLEX_OUTPUT);
  return g;
}

/// One match of the grid's template around `centre_m` (device x, y).
struct Match
{
  bool ok = false;
  double score = -2.0;
  double angle_rad = 0.0;
  std::string why;
};

Match matchAt(const PolarGrid& g, const HandleModel& model, const cv::Mat& source, const CameraIntrinsics& k,
              const Eigen::Isometry3d& camera_T_device, const Eigen::Vector2d& centre_m)
{
  Match m;
  // Where each polar cell of the handle's plane lands in the image (remap's convention puts a
  // pixel's centre on integers, ours at +0.5).
  const int rows = int(g.radii_m.size());
  cv::Mat map_x(rows, g.angle_bins, CV_32F), map_y(rows, g.angle_bins, CV_32F);
  const Eigen::Matrix3d& r = camera_T_device.linear();
  const Eigen::Vector3d origin = camera_T_device * Eigen::Vector3d(centre_m.x(), centre_m.y(), 0.0);
  for (int kk = 0; kk < g.angle_bins; ++kk)
  {
    const Eigen::Vector3d dir = r.col(0) * g.cos_theta[size_t(kk)] + r.col(1) * g.sin_theta[size_t(kk)];
    for (int j = 0; j < rows; ++j)
    {
      const Eigen::Vector3d p = origin + g.radii_m[size_t(j)] * dir;
      if (p.z() <= 1e-3)
      {
        m.why = "the handle lies behind the camera";
        return m;
      }
      const Eigen::Vector2d uv = k.project(p);
      if (!k.contains(uv, 1.0))
      {
        m.why = "the handle is not wholly in view";
        return m;
      }
      map_x.at<float>(j, kk) = float(uv.x() - 0.5);
      map_y.at<float>(j, kk) = float(uv.y() - 0.5);
    }
  }
  cv::Mat polar_u8, polar;
  cv::remap(source, polar_u8, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  polar_u8.convertTo(polar, CV_32F);
  removeRowMeans(polar);
  const double norm = cv::norm(polar);
  if (norm < 1e-6)
  {
    m.why = "the handle's region is uniform";
    return m;
  }
  // Circular correlation at every shift: per row, spectrum(image) · conj(spectrum(template)).
  cv::Mat spectrum, product, correlation, summed;
  cv::dft(polar, spectrum, cv::DFT_ROWS | cv::DFT_COMPLEX_OUTPUT);
  cv::mulSpectrums(spectrum, g.spectrum, product, cv::DFT_ROWS, /*conjB=*/true);
  cv::idft(product, correlation, cv::DFT_ROWS | cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
  cv::reduce(correlation, summed, 0, cv::REDUCE_SUM, CV_64F);
  // The symmetry, explicitly: average the N shifts that look alike, then search one sector.
  const int order = model.order();
  const int sector = g.angle_bins / order;
  std::vector<double> folded(size_t(sector), 0.0);
  for (int kk = 0; kk < g.angle_bins; ++kk)
    folded[size_t(kk % sector)] += summed.at<double>(0, kk) / (order * norm * g.norm);
  int best = 0;
  for (int kk = 1; kk < sector; ++kk)
    if (folded[size_t(kk)] > folded[size_t(best)])
      best = kk;
  // Sub-bin peak from a parabola through the best bin and its (circular) neighbours.
  const double left = folded[size_t((best + sector - 1) % sector)];
  const double mid = folded[size_t(best)];
  const double right = folded[size_t((best + 1) % sector)];
  const double curvature = left - 2.0 * mid + right;
  const double offset = curvature < 0.0 ? std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5) : 0.0;
  const double symmetry = model.symmetryRad();
  m.ok = true;
  m.score = mid;
  m.angle_rad = std::fmod(2.0 * M_PI * (best + offset) / g.angle_bins + symmetry, symmetry);
  return m;
}
}  // namespace

struct HandleAngleEstimator::Template
{
  HandleModel model;
  HandleAngleOptions options;
  PolarGrid coarse;  ///< for the hub search
  PolarGrid fine;    ///< for the angle
};

HandleAngleEstimator::HandleAngleEstimator(const HandleModel& model, const HandleAngleOptions& options)
    : template_(std::make_unique<Template>())
{
  if (model.order() < 1 || !(model.radius_m > 0.0) || !(model.width_m > 0.0))
    throw std::invalid_argument(
        "HandleAngleEstimator: the handle needs an angle to measure: a T-bar or a wheel with spokes, a positive "
        "radius and width");
  if (options.angle_bins < 8 || options.radial_bins < 2 ||
      !(options.inner_radius_fraction >= 0.0 && options.inner_radius_fraction < options.outer_radius_fraction) ||
      !(options.hub_search_radius_m >= 0.0))
    throw std::invalid_argument(
        "HandleAngleEstimator: expected angle_bins >= 8, radial_bins >= 2, 0 <= inner_radius_fraction < "
        "outer_radius_fraction and hub_search_radius_m >= 0");
  Template& t = *template_;
  t.model = model;
  t.options = options;
  t.coarse = makeGrid(model, std::max(8, options.angle_bins / 3), std::max(2, options.radial_bins / 3),
                      options.inner_radius_fraction, options.outer_radius_fraction);
  t.fine = makeGrid(model, options.angle_bins, options.radial_bins, options.inner_radius_fraction,
                    options.outer_radius_fraction);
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
  if (image.empty() || image.size() != size_t(image.width) * size_t(image.height))
  {
    m.message = "the image is empty or its pixel count does not match its size";
    return m;
  }
  const cv::Mat source(image.height, image.width, CV_8U, const_cast<uint8_t*>(image.data()));
  // The hub, coarse to fine: a 5 × 5 lattice over the search radius, then a 5 × 5 lattice a
  // quarter as wide around the best, both on the coarse grid; then 3 × 3 on the fine grid.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Match best;
  if (t.options.hub_search_radius_m <= 0.0)
    best = matchAt(t.fine, t.model, source, intrinsics, camera_T_device, centre);
  else
  {
    struct Stage
    {
      const PolarGrid* grid;
      int half;
      double step_m;
    };
    const double step = t.options.hub_search_radius_m / 2.0;
    const Stage stages[] = { { &t.coarse, 2, step }, { &t.coarse, 2, step / 4.0 }, { &t.fine, 1, step / 10.0 } };
    Match stage_best;
    for (const Stage& stage : stages)
    {
      const Eigen::Vector2d around = centre;
      stage_best = Match();
      for (int i = -stage.half; i <= stage.half; ++i)
        for (int j = -stage.half; j <= stage.half; ++j)
        {
          const Eigen::Vector2d c = around + stage.step_m * Eigen::Vector2d(i, j);
          const Match m_c = matchAt(*stage.grid, t.model, source, intrinsics, camera_T_device, c);
          if (m_c.ok && m_c.score > stage_best.score)
          {
            stage_best = m_c;
            centre = c;
          }
          else if (!m_c.ok && stage_best.why.empty())
            stage_best.why = m_c.why;
        }
      if (!stage_best.ok)
        break;
    }
    best = stage_best;
    if (best.ok)
      m.hub_offset_m = centre;
  }
  if (!best.ok)
  {
    m.message = best.why;
    return m;
  }
  m.score = best.score;
  m.angle_rad = best.angle_rad;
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
