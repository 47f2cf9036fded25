#include "roboflow/render/image.h"

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "roboflow/render/png.h"
#include "roboflow/render/render_error.h"

namespace roboflow::render {
namespace {

using ::testing::HasSubstr;

RgbImage TwoByTwo() {
  RgbImage image;
  image.width = 2;
  image.height = 2;
  // Top-left red, top-right green, bottom-left blue, bottom-right white.
  image.pixels = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  return image;
}

TEST(RgbImageTest, AtIndexesColumnThenRowFromTheTop) {
  const RgbImage image = TwoByTwo();
  EXPECT_EQ(image.At(0, 0), (std::array<std::uint8_t, 3>{255, 0, 0}));
  EXPECT_EQ(image.At(1, 0), (std::array<std::uint8_t, 3>{0, 255, 0}));
  EXPECT_EQ(image.At(0, 1), (std::array<std::uint8_t, 3>{0, 0, 255}));
}

TEST(RgbImageTest, AsMatIsAViewOfThePixels) {
  RgbImage image = TwoByTwo();
  cv::Mat view = image.AsMat();
  EXPECT_EQ(view.rows, 2);
  EXPECT_EQ(view.cols, 2);
  EXPECT_EQ(view.type(), CV_8UC3);
  EXPECT_EQ(view.data, image.pixels.data());
  view.at<cv::Vec3b>(1, 0) = cv::Vec3b(1, 2, 3);
  EXPECT_EQ(image.At(0, 1), (std::array<std::uint8_t, 3>{1, 2, 3}));
  const RgbImage& const_image = image;
  EXPECT_EQ(const_image.AsMat().data, image.pixels.data());
}

TEST(DepthImageTest, AsMatIsAViewOfTheMetres) {
  DepthImage depth;
  depth.width = 3;
  depth.height = 1;
  depth.metres = {0.5f, DepthImage::kNoSurface, 2.0f};
  const cv::Mat view = depth.AsMat();
  EXPECT_EQ(view.type(), CV_32FC1);
  EXPECT_EQ(view.at<float>(0, 2), 2.0f);
  EXPECT_TRUE(depth.HasSurface(0, 0));
  EXPECT_FALSE(depth.HasSurface(1, 0));
}

TEST(ColorizeDepthTest, NearIsWarmFarIsColdNoSurfaceIsBlack) {
  DepthImage depth;
  depth.width = 3;
  depth.height = 1;
  depth.metres = {0.5f, 2.0f, DepthImage::kNoSurface};
  const RgbImage colour = ColorizeDepth(depth);
  ASSERT_EQ(colour.width, 3);
  const auto near = colour.At(0, 0);
  const auto far = colour.At(1, 0);
  EXPECT_GT(near[0], near[2]);
  EXPECT_GT(far[2], far[0]);
  EXPECT_EQ(colour.At(2, 0), (std::array<std::uint8_t, 3>{0, 0, 0}));
  // A fixed range clamps: both are beyond 0.4 m, so both are the far colour.
  const RgbImage clamped = ColorizeDepth(depth, 0.1f, 0.4f);
  EXPECT_EQ(clamped.At(0, 0), clamped.At(1, 0));
}

TEST(WritePngTest, WritesRgbInTheRightChannelOrder) {
  const std::filesystem::path path = std::filesystem::path(testing::TempDir()) / "render_image_test.png";
  WritePng(TwoByTwo(), path);
  const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(bgr.empty());
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255)) << "top-left must be red";
  EXPECT_EQ(bgr.at<cv::Vec3b>(1, 0), cv::Vec3b(255, 0, 0)) << "bottom-left must be blue";
  std::filesystem::remove(path);
}

TEST(WritePngTest, BadTargetsAreClearErrors) {
  try {
    WritePng(TwoByTwo(), "/nonexistent-dir/x.png");
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_THAT(error.what(), HasSubstr("cannot write /nonexistent-dir/x.png: No such file or directory"));
  }
  try {
    WritePng(TwoByTwo(), std::filesystem::path(testing::TempDir()) / "x.jpg");
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_THAT(error.what(), HasSubstr("the file name must end in .png"));
  }
  try {
    WritePng(RgbImage{}, std::filesystem::path(testing::TempDir()) / "empty.png");
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_THAT(error.what(), HasSubstr("the image is empty"));
  }
}

}  // namespace
// libpng with OpenCV's default settings: the bytes cv::imencode writes, so
// trace images and marker textures did not change when imgcodecs left the
// workers' path (render/png.h).
TEST(EncodePngTest, GivesOpenCvsBytesForRgbAndGray) {
  cv::Mat rgb(37, 53, CV_8UC3);
  cv::Mat gray(37, 53, CV_8UC1);
  cv::randu(rgb, 0, 256);
  cv::randu(gray, 0, 256);
  rgb(cv::Rect(0, 0, 20, 10)).setTo(cv::Scalar(10, 200, 30));  // runs, for the RLE strategy
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<unsigned char> expected;
  ASSERT_TRUE(cv::imencode(".png", bgr, expected));
  EXPECT_EQ(EncodePng(rgb.ptr<std::uint8_t>(), rgb.cols, rgb.rows, 3),
            std::string(expected.begin(), expected.end()));
  ASSERT_TRUE(cv::imencode(".png", gray, expected));
  EXPECT_EQ(EncodePng(gray.ptr<std::uint8_t>(), gray.cols, gray.rows, 1),
            std::string(expected.begin(), expected.end()));
  EXPECT_THROW(EncodePng(gray.ptr<std::uint8_t>(), 0, 1, 1), std::runtime_error);
  EXPECT_THROW(EncodePng(gray.ptr<std::uint8_t>(), 1, 1, 4), std::runtime_error);
}

// EncodePng's RGB pixels come back bit for bit (the contact sheet keeps its
// thumbnails so); gray is expanded to RGB; bytes that are no PNG throw.
TEST(DecodePngTest, GivesEncodePngsPixelsBack) {
  cv::Mat rgb(37, 53, CV_8UC3);
  cv::randu(rgb, 0, 256);
  const DecodedPng decoded = DecodePngRgb(EncodePng(rgb.ptr<std::uint8_t>(), rgb.cols, rgb.rows, 3));
  ASSERT_EQ(decoded.width, 53);
  ASSERT_EQ(decoded.height, 37);
  EXPECT_EQ(decoded.rgb, std::vector<std::uint8_t>(rgb.datastart, rgb.dataend));
  const std::uint8_t gray[] = {0, 128, 255, 7};
  const DecodedPng expanded = DecodePngRgb(EncodePng(gray, 2, 2, 1));
  EXPECT_EQ(expanded.rgb, (std::vector<std::uint8_t>{0, 0, 0, 128, 128, 128, 255, 255, 255, 7, 7, 7}));
  try {
    DecodePngRgb("not a png");
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("PNG decoding failed: "), std::string::npos) << error.what();
  }
}

}  // namespace roboflow::render
