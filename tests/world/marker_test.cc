#include "roboflow/world/marker.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace roboflow::world {
namespace {

TEST(MarkerTest, ImagesDecodeBackToTheirIds) {
  for (int id : {0, 7, 23, 49}) {
    const cv::Mat image = MarkerImage(id, 12);
    EXPECT_EQ(image.rows, kMarkerTextureCells * 12);
    EXPECT_EQ(image.cols, kMarkerTextureCells * 12);
    EXPECT_EQ(image.at<unsigned char>(0, 0), 255);  // white quiet zone
    EXPECT_EQ(image.at<unsigned char>(12, 12), 0);  // black border
    // Through PNG and back, embedded in a larger white image as a camera would see it.
    const cv::Mat decoded = DecodeImage(EncodePng(image));
    ASSERT_FALSE(decoded.empty());
    cv::Mat scene(400, 400, CV_8UC1, cv::Scalar(200));
    cv::Mat resized;
    cv::resize(decoded, resized, {160, 160}, 0, 0, cv::INTER_NEAREST);
    resized.copyTo(scene(cv::Rect(100, 120, 160, 160)));
    EXPECT_EQ(DetectMarkerIds(scene), std::vector<int>{id});
  }
}

TEST(MarkerTest, PngIsDeterministic) { EXPECT_EQ(EncodePng(MarkerImage(5)), EncodePng(MarkerImage(5))); }

TEST(MarkerTest, RejectsIdsOutsideTheDictionary) {
  try {
    MarkerImage(50);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "marker id 50 is outside 0..49 of DICT_4X4_50");
  }
  EXPECT_THROW(MarkerImage(-1), std::invalid_argument);
  EXPECT_TRUE(DecodeImage("").empty());
  EXPECT_TRUE(DetectMarkerIds(cv::Mat(100, 100, CV_8UC3, cv::Scalar(255, 255, 255))).empty());
}

TEST(MarkerTest, TextureSideIncludesTheQuietZone) { EXPECT_DOUBLE_EQ(MarkerTextureSide(0.06), 0.08); }

}  // namespace
}  // namespace roboflow::world
