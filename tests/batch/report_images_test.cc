// The report's thumbnails, now through libpng and libjpeg (not OpenCV's
// imgcodecs): a PNG trace image becomes a small JPEG of the same picture,
// read back here with OpenCV's own decoder.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>

#include "report_parts.h"

namespace roboflow::batch::report {
namespace {

std::string DecodeBase64(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  int bits = 0;
  unsigned value = 0;
  for (char c : text) {
    if (c == '=') break;
    value = (value << 6) | static_cast<unsigned>(alphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<char>((value >> bits) & 0xff));
    }
  }
  return bytes;
}

TEST(ReportImagesTest, ThumbnailIsASmallJpegOfThePicture) {
  const std::filesystem::path png =
      std::filesystem::temp_directory_path() / ("thumbnail_test_" + std::to_string(::getpid()) + ".png");
  // 400x300: left half orange, right half blue (BGR for cv::imwrite).
  cv::Mat picture(300, 400, CV_8UC3, cv::Scalar(20, 120, 230));
  picture(cv::Rect(200, 0, 200, 300)).setTo(cv::Scalar(200, 60, 10));
  ASSERT_TRUE(cv::imwrite(png.string(), picture));
  const std::optional<std::string> uri = ThumbnailDataUri(png, 200);
  std::filesystem::remove(png);
  ASSERT_TRUE(uri.has_value());
  const std::string prefix = "data:image/jpeg;base64,";
  ASSERT_EQ(uri->substr(0, prefix.size()), prefix);
  const std::string jpeg = DecodeBase64(uri->substr(prefix.size()));
  const cv::Mat thumbnail =
      cv::imdecode(std::vector<unsigned char>(jpeg.begin(), jpeg.end()), cv::IMREAD_COLOR);
  ASSERT_FALSE(thumbnail.empty());
  EXPECT_EQ(thumbnail.cols, 200);
  EXPECT_EQ(thumbnail.rows, 150);
  const cv::Vec3b left = thumbnail.at<cv::Vec3b>(75, 50);
  const cv::Vec3b right = thumbnail.at<cv::Vec3b>(75, 150);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(left[c], picture.at<cv::Vec3b>(150, 100)[c], 6) << c;
    EXPECT_NEAR(right[c], picture.at<cv::Vec3b>(150, 300)[c], 6) << c;
  }
}

TEST(ReportImagesTest, NoThumbnailOfAMissingOrBrokenFile) {
  const std::filesystem::path broken =
      std::filesystem::temp_directory_path() / ("thumbnail_broken_" + std::to_string(::getpid()) + ".png");
  EXPECT_FALSE(ThumbnailDataUri(broken, 200).has_value());
  {
    std::FILE* file = std::fopen(broken.c_str(), "w");
    ASSERT_NE(file, nullptr);
    std::fputs("not a png", file);
    std::fclose(file);
  }
  EXPECT_FALSE(ThumbnailDataUri(broken, 200).has_value());
  std::filesystem::remove(broken);
}

}  // namespace
}  // namespace roboflow::batch::report
