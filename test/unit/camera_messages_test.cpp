// The perception nodelet's reading of camera messages (nodelets/perception/camera_messages.h):
// the principal point moved into perception's pixel convention, padded rows, refusals. No
// master needed.
#include "camera_messages.h"

#include <gtest/gtest.h>

#include <boost/make_shared.hpp>
#include <boost/weak_ptr.hpp>
#include <utility>

namespace adaptive_bt::nodelets
{
namespace
{
sensor_msgs::CameraInfo wristCameraInfo()
{
  sensor_msgs::CameraInfo info;
  info.width = 848;
  info.height = 480;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = { 446.8, 0, 423.5, 0, 433.0, 239.5, 0, 0, 1 };
  return info;
}

TEST(CameraMessages, ThePrincipalPointMovesByHalfAPixel)
{
  perception::CameraIntrinsics k;
  ASSERT_EQ(intrinsicsFromCameraInfo(wristCameraInfo(), k), "");
  EXPECT_EQ(k.width, 848);
  EXPECT_EQ(k.height, 480);
  EXPECT_EQ(k.fx, 446.8);
  EXPECT_EQ(k.fy, 433.0);
  EXPECT_EQ(k.cx, 424.0);  // the centre of an 848 px row, pixel centres at +0.5
  EXPECT_EQ(k.cy, 240.0);
}

TEST(CameraMessages, DistortionAndAMissingCalibrationAreRefused)
{
  perception::CameraIntrinsics k;
  sensor_msgs::CameraInfo distorted = wristCameraInfo();
  distorted.D[0] = -0.05;
  EXPECT_NE(intrinsicsFromCameraInfo(distorted, k).find("distortion"), std::string::npos);
  sensor_msgs::CameraInfo blank;
  EXPECT_NE(intrinsicsFromCameraInfo(blank, k).find("expected a size and positive focal lengths"), std::string::npos);
}

TEST(CameraMessages, AnUnpaddedImageIsReadInPlace)
{
  sensor_msgs::ImagePtr image(new sensor_msgs::Image);
  image->encoding = "mono8";
  image->width = 3;
  image->height = 2;
  image->step = 3;
  image->data = { 1, 2, 3, 4, 5, 6 };
  image->header.stamp = ros::Time(2.25);
  const uint8_t* pixels = image->data.data();
  perception::GrayImage gray;
  ASSERT_EQ(grayFromImage(image, gray), "");
  EXPECT_EQ(gray.data(), pixels) << "the message's pixels, not a copy";
  EXPECT_TRUE(gray.pixels.empty());
  EXPECT_EQ(gray.stamp_s, 2.25);
  // The image keeps the message alive after everyone else has let go of it.
  const boost::weak_ptr<sensor_msgs::Image> watch = image;
  image.reset();
  EXPECT_FALSE(watch.expired());
  EXPECT_TRUE(gray.isBorrowed());
  EXPECT_EQ(std::as_const(gray).at(2, 1), 6);
  EXPECT_EQ(gray.size(), 6u);
  // Writing copies the pixels in first: the message is left as it was, and let go of.
  gray.at(0, 0) = 42;
  EXPECT_FALSE(gray.isBorrowed());
  EXPECT_EQ(gray.pixels, (std::vector<uint8_t> { 42, 2, 3, 4, 5, 6 }));
  EXPECT_TRUE(watch.expired());
}

TEST(CameraMessages, PaddedRowsAreCopiedWithoutTheirPadding)
{
  sensor_msgs::Image image;
  image.encoding = "mono8";
  image.width = 3;
  image.height = 2;
  image.step = 5;
  image.data = { 1, 2, 3, 99, 99, 4, 5, 6, 99, 99 };
  image.header.stamp = ros::Time(7.5);
  perception::GrayImage gray;
  ASSERT_EQ(grayFromImage(boost::make_shared<sensor_msgs::Image>(image), gray), "");
  EXPECT_EQ(gray.width, 3);
  EXPECT_EQ(gray.height, 2);
  EXPECT_EQ(gray.pixels, (std::vector<uint8_t> { 1, 2, 3, 4, 5, 6 }));
  EXPECT_EQ(gray.stamp_s, 7.5);
}

TEST(CameraMessages, OtherEncodingsAndShortImagesAreRefused)
{
  sensor_msgs::Image image;
  image.encoding = "rgb8";
  image.width = 2;
  image.height = 2;
  image.step = 6;
  image.data.assign(12, 0);
  perception::GrayImage gray;
  EXPECT_EQ(grayFromImage(boost::make_shared<sensor_msgs::Image>(image), gray),
            "the image is rgb8; perception reads mono8");
  image.encoding = "mono8";
  image.step = 2;
  image.data.assign(3, 0);
  EXPECT_NE(grayFromImage(boost::make_shared<sensor_msgs::Image>(image), gray).find("do not hold 2 rows of 2 bytes"),
            std::string::npos);
}

}  // namespace
}  // namespace adaptive_bt::nodelets
