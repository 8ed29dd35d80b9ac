// The handle angle by rotation-invariant template matching, over the full circle, with the
// handle's symmetry: a T-bar modulo π, a three-spoke wheel modulo 2π/3.

#include <gtest/gtest.h>

#include <cmath>

#include "adaptive_bt/perception/handle_angle_estimator.h"
#include "adaptive_bt/sim_camera/wrist_camera_renderer.h"
#include "perception_test_scenes.h"

namespace adaptive_bt
{
namespace
{
using perception::HandleAngleEstimator;
using perception::HandleModel;

struct Case
{
  std::string scene;
  double symmetry_rad;
};

class HandleAngleTest : public ::testing::TestWithParam<Case>
{
protected:
  void SetUp() override
  {
    scene_ = test::shippedScene(GetParam().scene);
    devices_ = sim::sceneDevices(scene_);
    ASSERT_FALSE(devices_.empty());
    device_ = devices_.front();
    camera_ = std::make_unique<sim::WristCameraRenderer>(scene_.camera, scene_.seed);
    estimator_ = std::make_unique<HandleAngleEstimator>(device_.handle);
  }
  /// The camera `distance_m` out along the device axis, tilted by `tilt_rad` about the
  /// device's y axis, looking at the hub.
  Eigen::Vector3d eye(double distance_m, double tilt_rad) const
  {
    const Eigen::Isometry3d& d = device_.world_T_device;
    const Eigen::Vector3d dir = Eigen::AngleAxisd(tilt_rad, d.linear().col(1)) * d.linear().col(2);
    return d.translation() + distance_m * dir;
  }
  perception::HandleAngleMeasurement measure(double angle_rad, double distance_m, double tilt_rad, bool noisy,
                                             uint64_t frame = 0)
  {
    const auto snapshot = test::deviceSnapshot(devices_, eye(distance_m, tilt_rad),
                                               device_.world_T_device.translation(), angle_rad, frame);
    const auto image = noisy ? camera_->render(snapshot) : camera_->renderClean(snapshot);
    const Eigen::Isometry3d camera_T_device = snapshot.world_T_camera.inverse() * device_.world_T_device;
    return estimator_->estimate(image, camera_->intrinsics(), camera_T_device);
  }

  sim::SceneConfig scene_;
  std::vector<sim::SceneDevice> devices_;
  sim::SceneDevice device_;
  std::unique_ptr<sim::WristCameraRenderer> camera_;
  std::unique_ptr<HandleAngleEstimator> estimator_;
};

TEST_P(HandleAngleTest, TheSymmetryIsTheHandles)
{
  EXPECT_NEAR(estimator_->model().symmetryRad(), GetParam().symmetry_rad, 1e-12);
}

TEST_P(HandleAngleTest, CleanHeadOnViewsOverTheFullCircleGiveTheAngleModuloTheSymmetry)
{
  const double sym = GetParam().symmetry_rad;
  double worst = 0.0;
  for (int i = 0; i < 72; ++i)
  {
    const double truth = 2.0 * M_PI * i / 72 + 0.013;  // off the bins
    const auto m = measure(truth, 0.4, 0.0, false);
    ASSERT_TRUE(m.measured) << "at " << truth << " rad: " << m.message;
    EXPECT_NEAR(m.symmetry_rad, sym, 1e-12);
    EXPECT_GE(m.angle_rad, 0.0);
    EXPECT_LT(m.angle_rad, sym);
    const double err = perception::angleDistanceModulo(m.angle_rad, truth, sym);
    worst = std::max(worst, err);
    EXPECT_LT(err * 180 / M_PI, 1.0) << "true " << truth << " rad, measured " << m.angle_rad << " modulo " << sym;
    EXPECT_GT(m.score, 0.5);
  }
  RecordProperty("worst_error_deg", std::to_string(worst * 180 / M_PI));
}

TEST_P(HandleAngleTest, NoisyObliqueViewsOverTheFullCircle)
{
  const double sym = GetParam().symmetry_rad;
  for (int i = 0; i < 36; ++i)
  {
    const double truth = 2.0 * M_PI * i / 36 + 0.05;
    const double tilt = (i % 2 ? 1 : -1) * 0.5;
    const double distance = 0.35 + 0.3 * (i % 4) / 3.0;
    const auto m = measure(truth, distance, tilt, true, uint64_t(i));
    ASSERT_TRUE(m.measured) << "at " << truth << " rad: " << m.message;
    EXPECT_LT(perception::angleDistanceModulo(m.angle_rad, truth, sym) * 180 / M_PI, 3.0)
        << "true " << truth << " rad, measured " << m.angle_rad << " at " << distance << " m, tilt " << tilt;
  }
}

TEST_P(HandleAngleTest, AHandleOutOfViewIsNotMeasuredAndSaysSo)
{
  const auto snapshot =
      test::deviceSnapshot(devices_, eye(0.4, 0.0), device_.world_T_device * Eigen::Vector3d(0.0, 0.3, 0.0), 0.3);
  const auto image = camera_->renderClean(snapshot);
  const auto m =
      estimator_->estimate(image, camera_->intrinsics(), snapshot.world_T_camera.inverse() * device_.world_T_device);
  EXPECT_FALSE(m.measured);
  EXPECT_NE(m.message.find("not wholly in view"), std::string::npos) << m.message;
}

INSTANTIATE_TEST_SUITE_P(Valves, HandleAngleTest,
                         ::testing::Values(Case { "needle_valve.yaml", M_PI },
                                           Case { "globe_valve.yaml", 2.0 * M_PI / 3.0 }),
                         [](const auto& info) { return info.param.scene.substr(0, info.param.scene.find('.')); });

TEST(HandleAngleEstimatorTest, AHandleWithoutAnAngleIsRefused)
{
  HandleModel round;
  EXPECT_THROW(HandleAngleEstimator { round }, std::invalid_argument);
  HandleModel bar { HandleModel::Kind::T_BAR, 0.0275, 0.0, 0, true };
  EXPECT_THROW(HandleAngleEstimator { bar }, std::invalid_argument);
}

TEST(HandleAngleEstimatorTest, AUniformImageIsNotMeasured)
{
  HandleModel bar { HandleModel::Kind::T_BAR, 0.0275, 0.0126, 0, true };
  HandleAngleEstimator estimator(bar);
  const auto k = perception::CameraIntrinsics::fromFieldOfView(848, 480, 1.5184, 1.0123);
  perception::GrayImage grey(848, 480, 128);
  Eigen::Isometry3d camera_T_device = Eigen::Isometry3d::Identity();
  camera_T_device.translation() = Eigen::Vector3d(0, 0, 0.4);
  const auto m = estimator.estimate(grey, k, camera_T_device);
  EXPECT_FALSE(m.measured);
  EXPECT_NE(m.message.find("uniform"), std::string::npos) << m.message;
}

}  // namespace
}  // namespace adaptive_bt
