// perception_eval: accuracy of tag detection and handle angles over random views of the
// shipped valves, drawn with the synthetic wrist camera.
//
//   perception_eval [--n N] [--seed S] [--verbose] [--save-view K FILE.pgm]
//
// Each view picks a valve (the needle valve's T-bar and the globe valve's wheel in turn, from
// config/scenes/), a handle angle, and a camera 0.3–0.5 m ("near", half the views) or
// 0.5–0.7 m ("far") from the valve's tag, up to 40° off the valve's axis, rolled at random,
// aimed at a point up to 0.12 m off the middle of tag and hub (so tags leave the image now and
// then). Then it renders the image (noise, blur and lighting from the seed) and runs the
// DevicePerceiver on it.
//
// Prints one figure per line:
//   tag_pos_err_mm_p95_near X   95th percentile of |t_est − t_true| over tags detected near
//   tag_pos_err_mm_p95_far X    the same far
//   handle_angle_err_deg_p95 Y  over views whose handle ring is wholly in view; a handle in
//                               view but not measured counts as the worst error (symmetry / 2)
//   detection_rate Z            tags detected / tags wholly in view and facing the camera
// --verbose adds counts and every poor view on stderr; --save-view writes view K's image (a
// binary PGM) to look at. Exit status 0, or 2 for bad arguments or an unwritable file.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "adaptive_bt/perception/device_perceiver.h"
#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/sim_camera/camera_scene.h"
#include "adaptive_bt/sim_camera/wrist_camera_renderer.h"

#ifndef ABT_SOURCE_DIR
#define ABT_SOURCE_DIR "."
#endif

using namespace adaptive_bt;

namespace
{
const char* const kUsage =
    "usage: perception_eval [--n N] [--seed S] [--by-distance] [--verbose] [--save-view K FILE.pgm]\n"
    "Renders N random views of the shipped valves (default 200, seed 1) and prints the tag\n"
    "position error (95th percentile, near and far), the handle angle error and the detection rate.\n"
    "--by-distance adds each figure for the near (0.3-0.5 m) and far (0.5-0.7 m) views, the device\n"
    "axis error and the number of detections of an id the view's device does not have.\n";

double percentile95(std::vector<double> v)
{
  if (v.empty())
    return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t rank = size_t(std::ceil(0.95 * double(v.size())));
  return v[std::max<size_t>(rank, 1) - 1];
}

/// A device of one shipped scene with its camera and perceiver.
struct Bench
{
  sim::SceneConfig scene;
  std::vector<sim::SceneDevice> devices;
  std::unique_ptr<sim::WristCameraRenderer> camera;
  std::unique_ptr<perception::DevicePerceiver> perceiver;
};

Bench makeBench(const std::string& file, uint64_t seed)
{
  Bench b;
  b.scene = sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/" + file);
  b.devices = sim::sceneDevices(b.scene);
  b.camera = std::make_unique<sim::WristCameraRenderer>(b.scene.camera, seed);
  b.perceiver = std::make_unique<perception::DevicePerceiver>(sim::deviceModels(b.devices), b.camera->intrinsics());
  return b;
}

/// Whether the line of sight from the camera to `point_world` crosses the device's handle
/// (the whole disc it sweeps, so this errs on the side of "hidden") or its body.
bool hiddenByDevice(const sim::SceneDevice& d, const Eigen::Vector3d& camera_world, const Eigen::Vector3d& point_world)
{
  const Eigen::Isometry3d device_T_world = d.world_T_device.inverse();
  const Eigen::Vector3d a = device_T_world * camera_world, b = device_T_world * point_world;
  auto crossing = [&](double plane_z, Eigen::Vector2d& at)
  {
    if ((a.z() - plane_z) * (b.z() - plane_z) >= 0.0)
      return false;
    const double s = (plane_z - a.z()) / (b.z() - a.z());
    at = (a + s * (b - a)).head<2>();
    return true;
  };
  Eigen::Vector2d at;
  if (crossing(0.0, at) && at.norm() <= d.handle.radius_m)
    return true;
  return crossing(-d.body_depth_m, at) && std::abs(at.x()) <= d.body_half_m.x() &&
         std::abs(at.y()) <= d.body_half_m.y();
}

/// The tag wholly in the image (its white margin too), facing the camera and not hidden
/// behind the device.
bool tagInView(const sim::AprilTagSpec& tag, const sim::SceneDevice& d, const Eigen::Isometry3d& world_T_camera,
               const perception::CameraIntrinsics& k)
{
  const Eigen::Isometry3d camera_T_tag = world_T_camera.inverse() * tag.pose_world;
  if (camera_T_tag.linear().col(2).dot(camera_T_tag.translation()) <= 0.0)
    return false;
  const double half = 0.5 * tag.size_m * 10.0 / 8.0;
  for (int c = 0; c < 5; ++c)
  {
    const Eigen::Vector3d local =
        c == 4 ? Eigen::Vector3d::Zero() : Eigen::Vector3d((c & 1 ? 1 : -1) * half, (c & 2 ? 1 : -1) * half, 0.0);
    const Eigen::Vector3d p = camera_T_tag * local;
    if (p.z() <= 0.0 || !k.contains(k.project(p), 1.0) ||
        hiddenByDevice(d, world_T_camera.translation(), tag.pose_world * local))
      return false;
  }
  return true;
}

/// The handle's ring wholly in the image.
bool handleInView(const sim::SceneDevice& d, const Eigen::Isometry3d& camera_T_world,
                  const perception::CameraIntrinsics& k)
{
  for (int i = 0; i < 72; ++i)
  {
    const double a = 2.0 * M_PI * i / 72;
    const Eigen::Vector3d p =
        camera_T_world *
        (d.world_T_device * Eigen::Vector3d(d.handle.radius_m * std::cos(a), d.handle.radius_m * std::sin(a), 0.0));
    if (p.z() <= 0.0 || !k.contains(k.project(p), 2.0))
      return false;
  }
  return true;
}
}  // namespace

int main(int argc, char** argv)
{
  int n = 200;
  uint64_t seed = 1;
  bool verbose = false, by_distance = false;
  int save_view = -1;
  std::string save_path;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](const char* name) -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << "perception_eval: " << name << " needs a value\n" << kUsage;
        std::exit(2);
      }
      return argv[++i];
    };
    try
    {
      if (arg == "--n")
        n = std::stoi(value("--n"));
      else if (arg == "--seed")
        seed = std::stoull(value("--seed"));
      else if (arg == "--by-distance")
        by_distance = true;
      else if (arg == "--verbose")
        verbose = true;
      else if (arg == "--save-view")
      {
        save_view = std::stoi(value("--save-view"));
        save_path = value("--save-view");
      }
      else if (arg == "--help" || arg == "-h")
      {
        std::cout << kUsage;
        return 0;
      }
      else
      {
        std::cerr << "perception_eval: unknown argument '" << arg << "'\n" << kUsage;
        return 2;
      }
    }
    catch (const std::exception&)
    {
      std::cerr << "perception_eval: '" << argv[i] << "' is not a number\n" << kUsage;
      return 2;
    }
  }
  if (n < 1)
  {
    std::cerr << "perception_eval: --n must be at least 1\n" << kUsage;
    return 2;
  }

  std::vector<Bench> benches;
  try
  {
    benches.push_back(makeBench("needle_valve.yaml", seed));
    benches.push_back(makeBench("globe_valve.yaml", seed));
  }
  catch (const std::exception& e)
  {
    std::cerr << "perception_eval: " << e.what() << "\n";
    return 2;
  }

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> err_near_mm, err_far_mm, angle_err_deg;
  int tags_in_view = 0, tags_detected = 0, handles_in_view = 0, handles_missed = 0, false_ids = 0;
  // The same per band, [0] near and [1] far: the targets hold at both distances.
  std::array<std::vector<double>, 2> angle_err_deg_by_band, axis_err_deg_by_band;
  std::array<int, 2> tags_in_view_by_band {}, tags_detected_by_band {};
  for (int view = 0; view < n; ++view)
  {
    Bench& b = benches[size_t(view % 2)];
    const sim::SceneDevice& d = b.devices.front();
    const bool near = (view / 2) % 2 == 0;
    const double distance = near ? 0.3 + 0.2 * unit(rng) : 0.5 + 0.2 * unit(rng);
    const double off_axis = 40.0 * M_PI / 180.0 * std::sqrt(unit(rng));
    const double azimuth = 2.0 * M_PI * unit(rng);
    const double roll = 2.0 * M_PI * unit(rng) - M_PI;
    const double angle = 2.0 * M_PI * unit(rng);
    const double aim_r = 0.12 * std::sqrt(unit(rng)), aim_a = 2.0 * M_PI * unit(rng);

    const Eigen::Matrix3d& axes = d.world_T_device.linear();
    const Eigen::Vector3d dir =
        std::cos(off_axis) * axes.col(2) +
        std::sin(off_axis) * (std::cos(azimuth) * axes.col(0) + std::sin(azimuth) * axes.col(1));
    // The distance is the tag's: the camera stands `distance` from the device's tag, and aims
    // between the tag and the hub, off by up to 12 cm.
    const Eigen::Vector3d hub = d.world_T_device.translation();
    const Eigen::Vector3d tag_centre = d.tags.front().pose_world.translation();
    const Eigen::Vector3d aim =
        0.5 * (hub + tag_centre) + aim_r * (std::cos(aim_a) * axes.col(0) + std::sin(aim_a) * axes.col(1));
    sim::CameraSnapshot snapshot;
    snapshot.frame_index = uint64_t(view);
    snapshot.world_T_camera = sim::opticalFrameLookingAt(tag_centre + distance * dir, aim) *
                              Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ());
    snapshot.devices = b.devices;
    snapshot.handle_angle_rad.assign(b.devices.size(), angle);
    snapshot.push_m.assign(b.devices.size(), 0.0);
    const perception::GrayImage image = b.camera->render(snapshot);
    if (view == save_view)
    {
      FILE* f = std::fopen(save_path.c_str(), "wb");
      if (!f)
      {
        std::cerr << "perception_eval: cannot write " << save_path << "\n";
        return 2;
      }
      std::fprintf(f, "P5\n%d %d\n255\n", image.width, image.height);
      std::fwrite(image.pixels.data(), 1, image.pixels.size(), f);
      std::fclose(f);
    }

    const Eigen::Isometry3d camera_T_world = snapshot.world_T_camera.inverse();
    const auto& k = b.camera->intrinsics();
    const auto tags = b.perceiver->detectTags(image, d.name);
    for (const auto& seen : tags)
    {
      bool known = false;
      for (const auto& t : d.tags)
        known = known || t.id == seen.id;
      false_ids += known ? 0 : 1;
    }
    for (const auto& tag : d.tags)
    {
      const TagObservation* match = nullptr;
      for (const auto& seen : tags)
        if (seen.id == tag.id)
          match = &seen;
      const bool in_view = tagInView(tag, d, snapshot.world_T_camera, k);
      tags_in_view += in_view ? 1 : 0;
      tags_in_view_by_band[near ? 0 : 1] += in_view ? 1 : 0;
      if (in_view && match)
      {
        ++tags_detected;
        ++tags_detected_by_band[near ? 0 : 1];
      }
      if (verbose && in_view && !match)
        std::fprintf(stderr, "view %d (%s, %.2f m, %.0f deg off axis): tag %d in view, not detected\n", view,
                     d.name.c_str(), distance, off_axis * 180 / M_PI, tag.id);
      if (match)
      {
        const double err_mm =
            1e3 * (match->pose_camera.translation() - (camera_T_world * tag.pose_world).translation()).norm();
        (near ? err_near_mm : err_far_mm).push_back(err_mm);
        if (verbose && err_mm > 0.0)
          std::fprintf(
              stderr, "view %d (%s, %.2f m, %.0f deg off axis): tag %d error %.1f mm%s, margin %.0f, pose error %.2g\n",
              view, d.name.c_str(), distance, off_axis * 180 / M_PI, tag.id, err_mm,
              in_view ? "" : " (not wholly in view)", match->decision_margin, match->pose_error);
      }
    }
    const DeviceObservation obs = b.perceiver->observe(d.name, tags, image, Eigen::Isometry3d::Identity());
    if (handleInView(d, camera_T_world, k) && obs.found)
    {
      ++handles_in_view;
      const double sym = d.handle.symmetryRad();
      const double err_deg = obs.handle_symmetry_rad > 0.0
                                 ? perception::angleDistanceModulo(obs.handle_angle_rad, angle, sym) * 180.0 / M_PI
                                 : 0.5 * sym * 180.0 / M_PI;
      handles_missed += obs.handle_symmetry_rad > 0.0 ? 0 : 1;
      angle_err_deg.push_back(err_deg);
      angle_err_deg_by_band[near ? 0 : 1].push_back(err_deg);
      // The device's axis (its +z, along which the strategies approach) as perceived.
      const Eigen::Vector3d true_axis = (camera_T_world * d.world_T_device).linear().col(2);
      const double axis_cos = std::clamp(obs.pose_base.linear().col(2).dot(true_axis), -1.0, 1.0);
      axis_err_deg_by_band[near ? 0 : 1].push_back(std::acos(axis_cos) * 180.0 / M_PI);
      if (verbose && err_deg > 3.0)
        std::fprintf(stderr, "view %d (%s, %.2f m, %.0f deg off axis): handle error %.1f deg; %s\n", view,
                     d.name.c_str(), distance, off_axis * 180 / M_PI, err_deg, obs.message.c_str());
    }
  }
  std::printf("tag_pos_err_mm_p95_near %.2f\n", percentile95(err_near_mm));
  std::printf("tag_pos_err_mm_p95_far %.2f\n", percentile95(err_far_mm));
  std::printf("handle_angle_err_deg_p95 %.2f\n", percentile95(angle_err_deg));
  std::printf("detection_rate %.4f\n", tags_in_view > 0 ? double(tags_detected) / tags_in_view : std::nan(""));
  if (by_distance)
    for (int band = 0; band < 2; ++band)
    {
      const char* suffix = band == 0 ? "near" : "far";
      std::printf("handle_angle_err_deg_p95_%s %.2f\n", suffix, percentile95(angle_err_deg_by_band[size_t(band)]));
      std::printf("detection_rate_%s %.4f\n", suffix,
                  tags_in_view_by_band[size_t(band)] > 0
                      ? double(tags_detected_by_band[size_t(band)]) / tags_in_view_by_band[size_t(band)]
                      : std::nan(""));
      std::printf("device_axis_err_deg_p95_%s %.2f\n", suffix, percentile95(axis_err_deg_by_band[size_t(band)]));
    }
  if (by_distance)
    std::printf("false_id_detections %d\n", false_ids);
  if (verbose)
    std::fprintf(stderr,
                 "views %d; tags in view %d, detected %d; tag errors near %zu, far %zu; handles in view with the "
                 "device found %d, not measured %d; detections of an id not in the view's scene %d\n",
                 n, tags_in_view, tags_detected, err_near_mm.size(), err_far_mm.size(), handles_in_view, handles_missed,
                 false_ids);
  return 0;
}
