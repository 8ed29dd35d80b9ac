#include "adaptive_bt/sim_camera/wrist_camera_renderer.h"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>

namespace adaptive_bt::sim
{
/// The library's tag family: only its codes and bit layout are read (never the detector's
/// instance: the library lets each user keep its own).
struct WristCameraRenderer::Family
{
  apriltag_family_t* family = tag36h11_create();
  ~Family()
  {
    if (family)
      tag36h11_destroy(family);
  }
};

namespace
{
// Grey levels as drawn before the frame's lighting (0–255).
constexpr float kTagWhite = 235.0f;
constexpr float kTagBlack = 25.0f;
constexpr float kTagBack = 200.0f;
constexpr float kWall = 150.0f;
constexpr float kBody = 70.0f;
constexpr float kHandle = 215.0f;
constexpr float kEStopHead = 95.0f;   // red, in grey
constexpr float kEStopBody = 185.0f;  // yellow, in grey
constexpr int kSamples = 3;           // per pixel and axis

struct Clutter
{
  double u, v, half_w, half_h, c, s;
  float grey;
};

/// One flat shape in its own plane (local x, y; the plane's normal is local z).
struct Layer
{
  enum class Shape
  {
    WALL,
    RECT,
    DISC,
    TBAR,
    WHEEL,
    TAG,
  };
  Shape shape = Shape::RECT;
  Eigen::Isometry3d camera_T_plane = Eigen::Isometry3d::Identity();
  double extent_m = 0.0;  ///< |x|, |y| within this bound the shape
  float grey = 0.0f;
  double a = 0.0, b = 0.0;  ///< RECT/TBAR half sizes, DISC radius, WHEEL radius and width
  int spokes = 0;
  std::array<bool, 100> white {};  ///< TAG: its 10 × 10 cells
  double cell_m = 0.0;
  bool back_facing = false;  ///< TAG seen from behind
  const std::vector<Clutter>* clutter = nullptr;
  double depth_m = 0.0;

  bool shade(double x, double y, float& out) const
  {
    switch (shape)
    {
      case Shape::WALL:
        if (std::abs(x) > extent_m || std::abs(y) > extent_m)
          return false;
        out = grey;
        for (const auto& c : *clutter)
        {
          const double dx = x - c.u, dy = y - c.v;
          if (std::abs(c.c * dx + c.s * dy) <= c.half_w && std::abs(-c.s * dx + c.c * dy) <= c.half_h)
            out = c.grey;
        }
        return true;
      case Shape::RECT:
      case Shape::TBAR:
        if (std::abs(x) > a || std::abs(y) > b)
          return false;
        out = grey;
        return true;
      case Shape::DISC:
        if (x * x + y * y > a * a)
          return false;
        out = grey;
        return true;
      case Shape::WHEEL:
      {
        const double r = std::sqrt(x * x + y * y);
        if (r > a)
          return false;
        bool on = r >= a - b || r <= 1.5 * b;
        for (int k = 0; k < spokes && !on; ++k)
        {
          const double ang = 2.0 * M_PI * k / spokes;
          const double along = std::cos(ang) * x + std::sin(ang) * y;
          const double across = -std::sin(ang) * x + std::cos(ang) * y;
          on = along >= 0.0 && std::abs(across) <= 0.5 * b;
        }
        if (!on)
          return false;
        out = grey;
        return true;
      }
      case Shape::TAG:
      {
        const int ix = int(std::floor(x / cell_m + 5.0));
        const int iy = int(std::floor(y / cell_m + 5.0));
        if (ix < 0 || iy < 0 || ix > 9 || iy > 9)
          return false;
        out = back_facing ? kTagBack : white[size_t(iy * 10 + ix)] ? kTagWhite : kTagBlack;
        return true;
      }
    }
    return false;
  }
};

/// The 10 × 10 cells of a tag36h11 code as apriltag_to_image draws them: the white margin,
/// the black border, then the code's bits, most significant first (SIM_PARAMS.md §3).
std::array<bool, 100> tagCells(const apriltag_family_t& f, int id)
{
  if (id < 0 || uint32_t(id) >= f.ncodes)
    throw std::invalid_argument("camera: tag id " + std::to_string(id) + " is not a tag36h11 id (0 to " +
                                std::to_string(f.ncodes - 1) + ")");
  const int total = f.total_width;                             // 10
  const int border = (f.total_width - f.width_at_border) / 2;  // 1
  std::array<bool, 100> cells {};
  for (int y = 0; y < total; ++y)
    for (int x = 0; x < total; ++x)
      cells[size_t(y * total + x)] = x < border || y < border || x >= total - border || y >= total - border;
  const uint64_t code = f.codes[id];
  for (uint32_t i = 0; i < f.nbits; ++i)
    if (code & (uint64_t(1) << (f.nbits - 1 - i)))
      cells[size_t((f.bit_y[i] + border) * total + f.bit_x[i] + border)] = true;
  return cells;
}

uint64_t mix(uint64_t a, uint64_t b)
{
  uint64_t z = a * 0x9E3779B97F4A7C15ull + b + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double uniform(std::mt19937_64& rng, const std::array<double, 2>& range)
{
  return range[0] + (range[1] - range[0]) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

/// Printed clutter on a device's wall, fixed for the scene seed: kept clear of the device
/// itself (walls near valves are kept plain), so it shares edges with neither tags nor handle.
std::vector<Clutter> wallClutter(uint64_t seed, double keep_clear_m)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-0.4, 0.4), size(0.01, 0.05), angle(0.0, M_PI), grey(40.0, 230.0);
  std::vector<Clutter> out;
  for (int tries = 0; tries < 200 && out.size() < 16; ++tries)
  {
    Clutter c;
    c.u = pos(rng);
    c.v = pos(rng);
    c.half_w = size(rng);
    c.half_h = size(rng);
    const double a = angle(rng);
    c.c = std::cos(a);
    c.s = std::sin(a);
    c.grey = float(grey(rng));
    if (std::hypot(c.u, c.v) - std::hypot(c.half_w, c.half_h) < keep_clear_m)
      continue;
    out.push_back(c);
  }
  return out;
}

Eigen::Isometry3d offsetAlongZ(const Eigen::Isometry3d& frame, double dz)
{
  Eigen::Isometry3d t = frame;
  t.translation() += dz * frame.linear().col(2);
  return t;
}
}  // namespace

WristCameraRenderer::WristCameraRenderer(const WristCameraParams& params, uint64_t scene_seed)
    : params_(params),
      intrinsics_(cameraIntrinsics(params)),
      scene_seed_(scene_seed),
      family_(std::make_unique<Family>())
{
  if (!family_->family)
    throw std::runtime_error("WristCameraRenderer: the apriltag library could not create tag36h11");
}

WristCameraRenderer::~WristCameraRenderer() = default;

perception::GrayImage WristCameraRenderer::render(const CameraSnapshot& snapshot) const
{
  return draw(snapshot, true);
}

perception::GrayImage WristCameraRenderer::renderClean(const CameraSnapshot& snapshot) const
{
  return draw(snapshot, false);
}

perception::GrayImage WristCameraRenderer::draw(const CameraSnapshot& snapshot, bool effects) const
{
  const auto& k = intrinsics_;
  const Eigen::Isometry3d camera_T_world = snapshot.world_T_camera.inverse();
  std::vector<std::vector<Clutter>> clutter(snapshot.devices.size());
  std::vector<Layer> walls, layers;

  auto addTag = [&](const AprilTagSpec& tag)
  {
    Layer l;
    l.shape = Layer::Shape::TAG;
    l.camera_T_plane = camera_T_world * tag.pose_world;
    l.cell_m = tag.size_m / family_->family->width_at_border;
    l.extent_m = 5.0 * l.cell_m;
    l.white = tagCells(*family_->family, tag.id);
    // The tag's z points into it: from the front the camera lies on its −z side.
    l.back_facing = l.camera_T_plane.linear().col(2).dot(l.camera_T_plane.translation()) < 0.0;
    layers.push_back(l);
  };

  for (size_t i = 0; i < snapshot.devices.size(); ++i)
  {
    const SceneDevice& d = snapshot.devices[i];
    if (d.kind == SceneDevice::Kind::ITEM)
    {
      // No item body is modelled: what the camera sees of an item is its tags.
      for (const auto& tag : d.tags)
        addTag(tag);
      continue;
    }
    const Eigen::Isometry3d camera_T_device = camera_T_world * d.world_T_device;
    const double reach_m = d.kind == SceneDevice::Kind::VALVE ? d.handle.radius_m : d.head_radius_m;
    clutter[i] = wallClutter(mix(scene_seed_, i + 1), reach_m + 0.04);
    Layer wall;
    wall.shape = Layer::Shape::WALL;
    wall.camera_T_plane = offsetAlongZ(camera_T_device, -d.wall_depth_m);
    wall.extent_m = 0.45;
    wall.grey = kWall;
    wall.clutter = &clutter[i];
    walls.push_back(wall);

    Layer body;
    body.shape = Layer::Shape::RECT;
    body.camera_T_plane = offsetAlongZ(camera_T_device, -std::min(d.body_depth_m, d.wall_depth_m));
    body.a = d.body_half_m.x();
    body.b = d.body_half_m.y();
    body.extent_m = std::max(body.a, body.b);
    body.grey = d.kind == SceneDevice::Kind::ESTOP ? kEStopBody : kBody;
    layers.push_back(body);

    if (d.kind == SceneDevice::Kind::ESTOP)
    {
      Layer head;
      head.shape = Layer::Shape::DISC;
      head.camera_T_plane = offsetAlongZ(camera_T_device, -snapshot.push_m[i]);
      head.a = d.head_radius_m;
      head.extent_m = head.a;
      head.grey = kEStopHead;
      layers.push_back(head);
    }
    else
    {
      Layer handle;
      handle.camera_T_plane =
          camera_T_device * Eigen::AngleAxisd(snapshot.handle_angle_rad[i], Eigen::Vector3d::UnitZ());
      handle.grey = kHandle;
      handle.extent_m = d.handle.radius_m;
      if (d.handle.kind == perception::HandleModel::Kind::WHEEL)
      {
        handle.shape = Layer::Shape::WHEEL;
        handle.a = d.handle.radius_m;
        handle.b = d.handle.width_m;
        handle.spokes = d.handle.spokes;
      }
      else
      {
        handle.shape = Layer::Shape::TBAR;
        handle.a = d.handle.radius_m;
        handle.b = 0.5 * d.handle.width_m;
      }
      layers.push_back(handle);
    }
    for (const auto& tag : d.tags)
      addTag(tag);
  }
  for (const auto& tag : snapshot.loose_tags)
    addTag(tag);
  for (auto& l : layers)
    l.depth_m = l.camera_T_plane.translation().z();
  // Farthest first; walls before everything (the tags lie on them).
  std::stable_sort(layers.begin(), layers.end(), [](const Layer& a, const Layer& b) { return a.depth_m > b.depth_m; });
  layers.insert(layers.begin(), walls.begin(), walls.end());

  cv::Mat canvas(k.height, k.width, CV_32F);
  std::vector<double> across(size_t(k.width));
  for (int x = 0; x < k.width; ++x)
    across[size_t(x)] = 18.0 * std::sin(x / 97.0 + 0.7);
  for (int y = 0; y < k.height; ++y)
  {
    float* row = canvas.ptr<float>(y);
    const double down = std::cos(y / 131.0 + 0.3);
    for (int x = 0; x < k.width; ++x)
      row[x] = float(60.0 + across[size_t(x)] * down);
  }

  const double near_m = params_.min_range_m;
  for (const Layer& l : layers)
  {
    const Eigen::Matrix3d& r = l.camera_T_plane.linear();
    const Eigen::Vector3d& p0 = l.camera_T_plane.translation();
    const Eigen::Vector3d n = r.col(2);
    const double n_dot_p0 = n.dot(p0);
    if (std::abs(n_dot_p0) < 1e-9)
      continue;  // seen edge-on
    // The pixels the shape may cover: its square's corners projected, or the whole image when
    // a corner lies behind the near plane.
    int x0 = 0, y0 = 0, x1 = k.width, y1 = k.height;
    bool all_front = true;
    double umin = 1e18, vmin = 1e18, umax = -1e18, vmax = -1e18;
    for (int c = 0; c < 4; ++c)
    {
      const Eigen::Vector3d corner =
          l.camera_T_plane * Eigen::Vector3d((c & 1 ? 1 : -1) * l.extent_m, (c & 2 ? 1 : -1) * l.extent_m, 0.0);
      if (corner.z() < near_m)
      {
        all_front = false;
        break;
      }
      const Eigen::Vector2d uv = k.project(corner);
      umin = std::min(umin, uv.x());
      umax = std::max(umax, uv.x());
      vmin = std::min(vmin, uv.y());
      vmax = std::max(vmax, uv.y());
    }
    if (all_front)
    {
      x0 = std::max(0, int(std::floor(umin)) - 1);
      y0 = std::max(0, int(std::floor(vmin)) - 1);
      x1 = std::min(k.width, int(std::ceil(umax)) + 1);
      y1 = std::min(k.height, int(std::ceil(vmax)) + 1);
    }
    // One sample at every pixel corner; a pixel whose four corners agree is taken as uniform,
    // the others (edges) get kSamples × kSamples samples.
    auto sampleAt = [&](double u, double v, float& grey)
    {
      const Eigen::Vector3d d = k.ray(u, v);
      const double denom = n.dot(d);
      if (std::abs(denom) < 1e-12)
        return false;
      const double depth = n_dot_p0 / denom;  // the ray's z = 1, so this is the point's z
      if (depth < near_m)
        return false;
      const Eigen::Vector3d local = depth * d - p0;
      return l.shade(r.col(0).dot(local), r.col(1).dot(local), grey);
    };
    const int gw = x1 - x0 + 1, gh = y1 - y0 + 1;
    if (gw < 2 || gh < 2)
      continue;
    std::vector<float> corner_grey(size_t(gw) * size_t(gh), 0.0f);
    std::vector<uint8_t> corner_hit(size_t(gw) * size_t(gh), 0);
    for (int j = 0; j < gh; ++j)
      for (int i = 0; i < gw; ++i)
      {
        const size_t c = size_t(j) * size_t(gw) + size_t(i);
        corner_hit[c] = sampleAt(x0 + i, y0 + j, corner_grey[c]) ? 1 : 0;
      }
    const double inv = 1.0 / kSamples;
    for (int y = y0; y < y1; ++y)
    {
      float* row = canvas.ptr<float>(y);
      for (int x = x0; x < x1; ++x)
      {
        const size_t c00 = size_t(y - y0) * size_t(gw) + size_t(x - x0), c10 = c00 + 1, c01 = c00 + size_t(gw),
                     c11 = c01 + 1;
        const int corners_hit = corner_hit[c00] + corner_hit[c10] + corner_hit[c01] + corner_hit[c11];
        if (corners_hit == 0)
          continue;  // (shapes are many pixels wide: one that misses all four corners misses the pixel)
        if (corners_hit == 4 && corner_grey[c00] == corner_grey[c10] && corner_grey[c00] == corner_grey[c01] &&
            corner_grey[c00] == corner_grey[c11])
        {
          row[x] = corner_grey[c00];
          continue;
        }
        int hits = 0;
        float sum = 0.0f;
        for (int sy = 0; sy < kSamples; ++sy)
          for (int sx = 0; sx < kSamples; ++sx)
          {
            float grey;
            if (sampleAt(x + (sx + 0.5) * inv, y + (sy + 0.5) * inv, grey))
            {
              ++hits;
              sum += grey;
            }
          }
        if (hits > 0)
        {
          const float cover = float(hits) * float(inv * inv);
          row[x] = row[x] * (1.0f - cover) + sum * float(inv * inv);
        }
      }
    }
  }

  if (effects)
  {
    std::mt19937_64 rng(mix(scene_seed_, snapshot.frame_index));
    const double gain = uniform(rng, params_.gain);
    const double offset = uniform(rng, params_.offset_grey);
    const double gradient = uniform(rng, params_.gradient);
    const double direction = uniform(rng, { 0.0, 2.0 * M_PI });
    const double blur = uniform(rng, params_.blur_sigma_px);
    const double noise = uniform(rng, params_.noise_sigma_grey);
    const double gx = gradient * std::cos(direction) / (0.5 * k.width);
    const double gy = gradient * std::sin(direction) / (0.5 * k.width);
    for (int y = 0; y < k.height; ++y)
    {
      float* row = canvas.ptr<float>(y);
      for (int x = 0; x < k.width; ++x)
        row[x] = float(row[x] * gain * (1.0 + gx * (x - k.cx) + gy * (y - k.cy)) + offset);
    }
    if (blur > 0.05)
      cv::GaussianBlur(canvas, canvas, cv::Size(0, 0), blur);
    if (noise > 0.0)
    {
      cv::Mat grain(canvas.size(), CV_32F);
      cv::RNG cv_rng(rng());
      cv_rng.fill(grain, cv::RNG::NORMAL, 0.0, noise);
      canvas += grain;
    }
  }
  perception::GrayImage image(k.width, k.height);
  image.stamp_s = snapshot.time_s;
  cv::Mat out(k.height, k.width, CV_8U, image.pixels.data());
  canvas.convertTo(out, CV_8U);  // rounds and saturates to 0–255
  return image;
}

}  // namespace adaptive_bt::sim
