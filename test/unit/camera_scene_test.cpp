// The wrist camera's scene section, its pose on the arm, and the devices as the camera and
// perception see them.

#include "adaptive_bt/sim_camera/camera_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "adaptive_bt/sim/scene.h"

namespace adaptive_bt
{
namespace
{
namespace fs = std::filesystem;

std::string writeScene(const std::string& name, const std::string& yaml)
{
  const fs::path path = fs::temp_directory_path() / ("abt_camera_scene_test_" + name + ".yaml");
  std::ofstream(path) << yaml;
  return path.string();
}

std::string loadError(const std::string& name, const std::string& yaml)
{
  try
  {
    sim::loadScene(writeScene(name, yaml));
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
  return "";
}

TEST(CameraSceneTest, WithoutACameraSectionTheSceneHasTheZ1sWristCamera)
{
  const sim::SceneConfig scene = sim::loadScene(writeScene("no_camera", "seed: 3\n"));
  const sim::WristCameraParams& c = scene.camera;
  EXPECT_EQ(c.parent, "link06");
  EXPECT_EQ(c.width_px, 848);
  EXPECT_EQ(c.height_px, 480);
  EXPECT_NEAR(c.h_fov_rad, 87.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(c.v_fov_rad, 58.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.rate_hz, 15.0);
  EXPECT_TRUE(c.xyz_m.isApprox(Eigen::Vector3d(0.175, 0.0, 0.05)));
  const auto k = sim::cameraIntrinsics(c);
  EXPECT_NEAR(k.fx, 424.0 / std::tan(43.5 * M_PI / 180.0), 1e-9);
  EXPECT_NEAR(k.fy, 240.0 / std::tan(29.0 * M_PI / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, 424.0);
  EXPECT_DOUBLE_EQ(k.cy, 240.0);
}

TEST(CameraSceneTest, EveryShippedSceneCarriesTheCameraItUses)
{
  // The scene file, not the code's defaults, says which camera a run uses: each shipped scene
  // writes its whole camera section, and it is the one the scene loads.
  for (const char* name : { "needle_valve", "globe_valve", "estop", "groceries" })
  {
    const std::string path = std::string(ABT_SOURCE_DIR) + "/config/scenes/" + name + ".yaml";
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string yaml = text.str();
    const size_t section = yaml.find("\ncamera:\n");
    ASSERT_NE(section, std::string::npos) << path << " has no camera: section";
    for (const char* key :
         { "parent:", "xyz:", "rpy:", "width:", "height:", "h_fov_deg:", "v_fov_deg:", "rate_hz:", "processing_s:",
           "min_range_m:", "noise_sigma_grey:", "blur_sigma_px:", "gain:", "offset_grey:", "gradient:" })
      EXPECT_NE(yaml.find(std::string("  ") + key, section), std::string::npos) << path << ": camera lacks " << key;
    // The section is read: changing its width changes the loaded camera.
    std::string edited = yaml;
    edited.replace(edited.find("  width: 848", section), 12, "  width: 640");
    // (Beside a link to the devices, which the scene names relative to its own directory.)
    const fs::path dir = fs::temp_directory_path() / "abt_camera_scene_test_shipped";
    fs::create_directories(dir / "scenes");
    if (!fs::exists(fs::symlink_status(dir / "devices")))
      fs::create_directory_symlink(fs::path(ABT_SOURCE_DIR) / "config/devices", dir / "devices");
    const fs::path edited_path = dir / "scenes" / (std::string(name) + ".yaml");
    std::ofstream(edited_path) << edited;
    EXPECT_EQ(sim::loadScene(edited_path.string()).camera.width_px, 640) << path;
    EXPECT_EQ(sim::loadScene(path).camera.width_px, 848) << path;
  }
}

TEST(CameraSceneTest, ACameraSectionMakesAnotherCamera)
{
  const sim::SceneConfig scene = sim::loadScene(writeScene("other", R"(
camera:
  parent: link05
  xyz: [0.1, 0.0, 0.02]
  width: 640
  height: 400
  h_fov_deg: 69
  v_fov_deg: 45
  rate_hz: 30
  processing_s: 0.01
  noise_sigma_grey: [0, 0]
  gain: [1, 1]
)"));
  EXPECT_EQ(scene.camera.parent, "link05");
  EXPECT_EQ(scene.camera.parentFrameIndex(), 5);
  EXPECT_EQ(scene.camera.width_px, 640);
  EXPECT_EQ(scene.camera.height_px, 400);
  EXPECT_NEAR(scene.camera.h_fov_rad, 69.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(scene.camera.rate_hz, 30.0);
  EXPECT_DOUBLE_EQ(scene.camera.processing_s, 0.01);
  EXPECT_DOUBLE_EQ(scene.camera.noise_sigma_grey[1], 0.0);
  EXPECT_DOUBLE_EQ(scene.camera.blur_sigma_px[1], 1.0);  // not given: the default
}

TEST(CameraSceneTest, ABadCameraSectionIsRefusedSayingWhatIsWrong)
{
  std::string e = loadError("unknown", "camera: {widht: 640}\n");
  EXPECT_NE(e.find("camera"), std::string::npos) << e;
  EXPECT_NE(e.find("'widht'"), std::string::npos) << e;
  e = loadError("parent", "camera: {parent: link09}\n");
  EXPECT_NE(e.find("link00 ... link06"), std::string::npos) << e;
  EXPECT_NE(e.find("link09"), std::string::npos) << e;
  e = loadError("range", "camera: {blur_sigma_px: [2, 1]}\n");
  EXPECT_NE(e.find("'blur_sigma_px' must be [min, max]"), std::string::npos) << e;
  e = loadError("fov", "camera: {h_fov_deg: 190}\n");
  EXPECT_NE(e.find("below 180"), std::string::npos) << e;
}

TEST(CameraSceneTest, TheOpticalFrameLooksAlongTheParentLinksX)
{
  const sim::WristCameraParams c;
  const Eigen::Isometry3d t = c.parentToOptical();
  EXPECT_TRUE(t.linear().col(2).isApprox(Eigen::Vector3d::UnitX()));   // forward
  EXPECT_TRUE(t.linear().col(0).isApprox(-Eigen::Vector3d::UnitY()));  // right
  EXPECT_TRUE(t.linear().col(1).isApprox(-Eigen::Vector3d::UnitZ()));  // down
  EXPECT_TRUE(t.translation().isApprox(c.xyz_m));
}

TEST(CameraSceneTest, TheCameraRidesOnLink06)
{
  const sim::ArmModel arm = sim::ArmModel::z1();
  const sim::WristCameraParams c;
  Eigen::VectorXd q(6);
  q << 0.3, 1.5, -1.0, -0.54, 0.2, 0.4;
  const Eigen::Isometry3d expected = arm.frames(q)[5] * c.parentToOptical();
  EXPECT_TRUE(sim::cameraInArmBase(arm, c, q).isApprox(expected));
}

TEST(CameraSceneTest, TheNeedleValvesFrameIsMarkedByItsTag)
{
  const sim::SceneConfig scene = sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/needle_valve.yaml");
  const auto devices = sim::sceneDevices(scene);
  ASSERT_EQ(devices.size(), 1u);
  const sim::SceneDevice& d = devices.front();
  EXPECT_EQ(d.name, "needle_valve");
  EXPECT_EQ(d.handle.kind, perception::HandleModel::Kind::T_BAR);
  EXPECT_DOUBLE_EQ(d.handle.radius_m, 0.0275);
  EXPECT_DOUBLE_EQ(d.handle.width_m, 0.0126);
  EXPECT_TRUE(d.world_T_device.translation().isApprox(Eigen::Vector3d(0.85, 0.0, 0.95)));
  EXPECT_TRUE(d.world_T_device.linear().col(2).isApprox(-Eigen::Vector3d::UnitX()));  // the valve's axis
  // +x is the tag's x (the robot's right: world −y), so angle 0 is the handle horizontal.
  EXPECT_TRUE(d.world_T_device.linear().col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-4));
  EXPECT_NEAR(d.wall_depth_m, 0.07, 1e-9);
  const auto models = sim::deviceModels(devices);
  ASSERT_EQ(models.front().tags.size(), 1u);
  EXPECT_EQ(models.front().tags.front().id, 3);
  EXPECT_TRUE(
      models.front().tags.front().device_T_tag.translation().isApprox(Eigen::Vector3d(-0.12, 0.0, -0.07), 1e-4));
}

TEST(CameraSceneTest, TheGlobeValveHasAThreeSpokeWheel)
{
  const auto devices =
      sim::sceneDevices(sim::loadScene(std::string(ABT_SOURCE_DIR) + "/config/scenes/globe_valve.yaml"));
  ASSERT_EQ(devices.size(), 1u);
  EXPECT_EQ(devices.front().handle.kind, perception::HandleModel::Kind::WHEEL);
  EXPECT_EQ(devices.front().handle.spokes, 3);
  EXPECT_NEAR(devices.front().handle.symmetryRad(), 2.0 * M_PI / 3.0, 1e-12);
}

}  // namespace
}  // namespace adaptive_bt
