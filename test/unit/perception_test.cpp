// The tag detector on images of the synthetic wrist camera: clean and noisy, several ids and
// poses, tags partly out of view, seen from behind, of unknown size.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "adaptive_bt/perception/april_tag_detector.h"
#include "adaptive_bt/sim_camera/wrist_camera_renderer.h"
#include "perception_test_scenes.h"

namespace adaptive_bt
{
namespace
{
using perception::AprilTagDetector;
using sim::AprilTagSpec;

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

class TagDetectorTest : public ::testing::Test
{
protected:
  sim::WristCameraParams params_;
  sim::WristCameraRenderer camera_ { params_, 7 };
  AprilTagDetector detector_;

  std::vector<TagObservation> detect(const perception::GrayImage& image, double size_m = 0.04)
  {
    return detector_.detect(image, camera_.intrinsics(), [size_m](int) { return size_m; });
  }

  /// Every tag found with its id and within the tolerances; returns the largest position error.
  double expectFound(const std::vector<AprilTagSpec>& tags, const std::vector<TagObservation>& seen, double tol_m,
                     double tol_rad)
  {
    double worst = 0.0;
    for (const auto& tag : tags)
    {
      const TagObservation* match = nullptr;
      for (const auto& s : seen)
        if (s.id == tag.id)
          match = &s;
      if (!match)
      {
        ADD_FAILURE() << "tag " << tag.id << " at " << tag.pose_world.translation().transpose() << " not detected";
        continue;
      }
      const double err = (match->pose_camera.translation() - tag.pose_world.translation()).norm();
      worst = std::max(worst, err);
      EXPECT_LT(err, tol_m) << "tag " << tag.id << " position " << match->pose_camera.translation().transpose()
                            << ", truly " << tag.pose_world.translation().transpose();
      EXPECT_LT(angleBetween(match->pose_camera.linear(), tag.pose_world.linear()), tol_rad) << "tag " << tag.id;
      EXPECT_EQ(match->hamming, 0) << "tag " << tag.id;
      EXPECT_GT(match->decision_margin, 50.0) << "tag " << tag.id;
    }
    return worst;
  }
};

std::vector<AprilTagSpec> fiveTags()
{
  return {
    test::tagFacingCamera(0, 0.04, { -0.15, -0.08, 0.45 }, 0.0),
    test::tagFacingCamera(3, 0.04, { 0.0, 0.0, 0.35 }, 0.35, 0.5),
    test::tagFacingCamera(17, 0.04, { 0.16, 0.07, 0.50 }, -0.5, -1.0),
    test::tagFacingCamera(300, 0.04, { -0.12, 0.10, 0.60 }, 0.2, 2.0),
    test::tagFacingCamera(586, 0.04, { 0.20, -0.10, 0.55 }, -0.25, 3.0),
  };
}

TEST_F(TagDetectorTest, CleanImageGivesEveryTagItsIdAndPose)
{
  const auto tags = fiveTags();
  const auto seen = detect(camera_.renderClean(test::tagsOnlySnapshot(tags)));
  EXPECT_EQ(seen.size(), tags.size());
  const double worst = expectFound(tags, seen, 0.003, 0.06);
  RecordProperty("worst_position_error_mm", std::to_string(worst * 1e3));
}

TEST_F(TagDetectorTest, NoisyBlurredUnevenlyLitImagesStillGiveEveryTag)
{
  const auto tags = fiveTags();
  for (uint64_t frame = 0; frame < 6; ++frame)
  {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const auto seen = detect(camera_.render(test::tagsOnlySnapshot(tags, frame)));
    EXPECT_EQ(seen.size(), tags.size());
    expectFound(tags, seen, 0.006, 0.12);
  }
}

TEST_F(TagDetectorTest, ABorrowedImageIsReadInPlaceAndDetectedAsTheOwnedOne)
{
  // What the perception nodelet does with a ROS message: the detector reads pixels another
  // object owns, which the image keeps alive.
  const auto tags = fiveTags();
  auto owner = std::make_shared<perception::GrayImage>(camera_.render(test::tagsOnlySnapshot(tags, 2)));
  const std::uint8_t* pixels = owner->pixels.data();
  perception::GrayImage borrowed =
      perception::GrayImage::borrow(owner->width, owner->height, pixels, owner, owner->stamp_s);
  const auto expected = detect(*owner);
  const std::weak_ptr<perception::GrayImage> watch = owner;
  owner.reset();
  ASSERT_FALSE(watch.expired()) << "the borrowed image keeps its owner alive";
  EXPECT_EQ(borrowed.data(), pixels);
  const auto seen = detect(borrowed);
  ASSERT_EQ(seen.size(), expected.size());
  for (size_t k = 0; k < seen.size(); ++k)
  {
    EXPECT_EQ(seen[k].id, expected[k].id);
    EXPECT_TRUE(seen[k].pose_camera.isApprox(expected[k].pose_camera, 1e-12));
  }
  // A write copies the pixels in and lets the owner go.
  borrowed.at(0, 0) = 0;
  EXPECT_FALSE(borrowed.isBorrowed());
  EXPECT_EQ(borrowed.size(), size_t(borrowed.width) * size_t(borrowed.height));
  EXPECT_TRUE(watch.expired());
}

TEST_F(TagDetectorTest, NoiseChangesWithTheFrameAndRepeatsForTheSameFrame)
{
  const auto tags = fiveTags();
  const auto a = camera_.render(test::tagsOnlySnapshot(tags, 1));
  const auto b = camera_.render(test::tagsOnlySnapshot(tags, 1));
  const auto c = camera_.render(test::tagsOnlySnapshot(tags, 2));
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_NE(a.pixels, c.pixels);
}

TEST_F(TagDetectorTest, TagsPartlyOutOfViewAreNotReportedAndTheOthersAre)
{
  // At 0.4 m the image's half-width is 0.4 * tan(43.5°) = 0.38 m: one tag straddles the right
  // edge, one the bottom edge, one is inside.
  const auto& k = camera_.intrinsics();
  const double half_w = 0.4 * (k.width / 2.0) / k.fx, half_h = 0.4 * (k.height / 2.0) / k.fy;
  const std::vector<AprilTagSpec> tags {
    test::tagFacingCamera(5, 0.04, { half_w, 0.0, 0.4 }, 0.0),
    test::tagFacingCamera(6, 0.04, { 0.0, half_h - 0.005, 0.4 }, 0.0),
    test::tagFacingCamera(7, 0.04, { -0.1, -0.05, 0.4 }, 0.0),
  };
  for (uint64_t frame = 0; frame < 3; ++frame)
  {
    const auto seen = detect(camera_.render(test::tagsOnlySnapshot(tags, frame)));
    ASSERT_EQ(seen.size(), 1u) << "frame " << frame;
    EXPECT_EQ(seen[0].id, 7);
    expectFound({ tags[2] }, seen, 0.005, 0.1);
  }
}

TEST_F(TagDetectorTest, ATagSeenFromBehindIsNotDetected)
{
  // Turned by π about its y axis: its z (into the tag) points at the camera.
  const auto seen =
      detect(camera_.renderClean(test::tagsOnlySnapshot({ test::tagFacingCamera(9, 0.04, { 0, 0, 0.4 }, M_PI) })));
  EXPECT_TRUE(seen.empty());
}

TEST_F(TagDetectorTest, TagsOfUnknownSizeAreLeftOut)
{
  const auto tags = fiveTags();
  const auto seen = detector_.detect(camera_.renderClean(test::tagsOnlySnapshot(tags)), camera_.intrinsics(),
                                     [](int id) { return id == 17 ? 0.04 : 0.0; });
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].id, 17);
}

TEST_F(TagDetectorTest, TheTagSizeScalesThePose)
{
  // The same image read as an 8 cm tag: twice as far.
  const std::vector<AprilTagSpec> tags { test::tagFacingCamera(3, 0.04, { 0.02, 0.01, 0.4 }, 0.0) };
  const auto seen = detect(camera_.renderClean(test::tagsOnlySnapshot(tags)), 0.08);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_NEAR(seen[0].pose_camera.translation().z(), 0.8, 0.01);
}

TEST_F(TagDetectorTest, AnImageOfTheWrongSizeIsRefusedWithBothSizes)
{
  perception::GrayImage small(320, 240, 128);
  try
  {
    detect(small);
    FAIL() << "expected std::invalid_argument";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("320 x 240"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("848 x 480"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace adaptive_bt
