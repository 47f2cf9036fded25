#include "roboflow/traceviz/overlay.h"

#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/render/offscreen_renderer.h"
#include "roboflow/traceviz/trace_frames.h"
#include "scratch.h"

namespace roboflow::traceviz {
namespace {

using ::testing::HasSubstr;
using testing::ReadBytes;
using testing::ScratchDir;
using testing::SolidImage;

// A camera at the origin looking along world +x, image 320 x 240, fovy 60:
// world +z is image up, world +y image left.
render::CameraView ForwardCamera(int width = 320, int height = 240) {
  render::CameraView camera;
  camera.intrinsics = render::CameraIntrinsics::FromFovy(60.0, width, height);
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = Eigen::Vector3d(0, -1, 0);  // camera x: right
  R_WC.col(1) = Eigen::Vector3d(0, 0, 1);   // camera y: up
  R_WC.col(2) = Eigen::Vector3d(-1, 0, 0);  // camera looks along -z = world +x
  camera.X_WC.linear() = R_WC;
  return camera;
}

FrameCaption SampleCaption() {
  FrameCaption caption;
  caption.program = "tidy_table";
  caption.graph = "main";
  caption.node = "pick_cup";
  caption.output = "success";
  caption.sim_time = 12.5;
  caption.step = 4;
  caption.camera = "head";
  return caption;
}

int CountDifferentPixels(const render::RgbImage& a, const render::RgbImage& b, int v_begin, int v_end) {
  int different = 0;
  for (int v = v_begin; v < v_end; ++v) {
    for (int u = 0; u < a.width; ++u) different += a.At(u, v) != b.At(u, v) ? 1 : 0;
  }
  return different;
}

TEST(OverlayTest, CaptionLinesSayProgramNodeOutputAndTime) {
  const auto lines = CaptionLines(SampleCaption());
  EXPECT_EQ(lines[0], "tidy_table  main/pick_cup");
  EXPECT_EQ(lines[1], "step 4  output: success  t = 12.50 s  [head]");
  FrameCaption none;
  none.graph = "g";
  none.node = "call_it";
  const auto bare = CaptionLines(none);
  EXPECT_EQ(bare[0], "g/call_it");
  EXPECT_EQ(bare[1], "output: -  t = 0.00 s");
}

TEST(OverlayTest, NonAsciiCaptionTextBecomesQuestionMarks) {
  FrameCaption caption;
  caption.graph = "caf\xc3\xa9";
  caption.node = "n";
  EXPECT_EQ(CaptionLines(caption)[0], std::string("caf") + "??" + "/n");
}

TEST(OverlayTest, CaptionIsDrawnInTheBandOnly) {
  const render::RgbImage plain = SolidImage(320, 240, {120, 160, 200});
  const render::RgbImage captioned = DrawCaption(plain, SampleCaption());
  ASSERT_EQ(captioned.width, 320);
  ASSERT_EQ(captioned.height, 240);
  const int band = CaptionBandHeight(240);
  ASSERT_GT(band, 10);
  ASSERT_LT(band, 120);
  EXPECT_EQ(CountDifferentPixels(plain, captioned, 0, 240 - band), 0) << "nothing above the band changes";
  // The whole band is darkened, and the text is brighter than the band.
  EXPECT_EQ(CountDifferentPixels(plain, captioned, 240 - band, 240), 320 * band);
  int text_pixels = 0;
  for (int v = 240 - band; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) text_pixels += captioned.At(u, v)[0] > 200 ? 1 : 0;
  }
  EXPECT_GT(text_pixels, 100) << "white caption text is drawn";
}

TEST(OverlayTest, DifferentCaptionsDrawDifferentText) {
  const render::RgbImage plain = SolidImage(320, 240, {90, 90, 90});
  FrameCaption other = SampleCaption();
  other.output = "not_found";
  const render::RgbImage a = DrawCaption(plain, SampleCaption());
  const render::RgbImage b = DrawCaption(plain, other);
  const render::RgbImage a_again = DrawCaption(plain, SampleCaption());
  const int band = CaptionBandHeight(240);
  EXPECT_GT(CountDifferentPixels(a, b, 240 - band, 240), 20);
  EXPECT_EQ(a.pixels, a_again.pixels) << "the same caption draws the same pixels";
}

TEST(OverlayTest, LongCaptionIsShortenedToFit) {
  FrameCaption caption = SampleCaption();
  caption.node = std::string(300, 'n');
  const render::RgbImage captioned = DrawCaption(SolidImage(160, 120, {0, 0, 0}), caption);
  // The right-most columns of the first line stay free: the text was cut, not
  // drawn past the edge.
  const int band_top = 120 - CaptionBandHeight(120);
  int last_bright_column = -1;
  for (int v = band_top; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      if (captioned.At(u, v)[0] > 100) last_bright_column = std::max(last_bright_column, u);
    }
  }
  EXPECT_GT(last_bright_column, 100);
  EXPECT_LT(last_bright_column, 159);
}

TEST(OverlayTest, FromPoseCornersFollowTheBitOrder) {
  Eigen::Isometry3d X_WBox = Eigen::Isometry3d::Identity();
  X_WBox.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  const OverlayBox box = OverlayBox::FromPose(X_WBox, {0.2, 0.4, 0.6}, "cup", true);
  EXPECT_TRUE(box.corners_W[0].isApprox(Eigen::Vector3d(0.9, 1.8, 2.7)));
  EXPECT_TRUE(box.corners_W[1].isApprox(Eigen::Vector3d(1.1, 1.8, 2.7)));
  EXPECT_TRUE(box.corners_W[2].isApprox(Eigen::Vector3d(0.9, 2.2, 2.7)));
  EXPECT_TRUE(box.corners_W[4].isApprox(Eigen::Vector3d(0.9, 1.8, 3.3)));
  EXPECT_TRUE(box.corners_W[7].isApprox(Eigen::Vector3d(1.1, 2.2, 3.3)));
  EXPECT_EQ(box.label, "cup");
  EXPECT_TRUE(box.matched);
}

// Every edge of the box, sampled along its length, is drawn in the box's
// colour exactly where CameraView::Project puts it.
TEST(OverlayTest, BoxEdgesLandWhereTheCameraProjectsThem) {
  const render::CameraView camera = ForwardCamera();
  Eigen::Isometry3d X_WBox = Eigen::Isometry3d::Identity();
  X_WBox.translation() = Eigen::Vector3d(1.5, 0.1, -0.05);
  X_WBox.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const std::vector<OverlayBox> boxes = {OverlayBox::FromPose(X_WBox, {0.3, 0.2, 0.25}, "", true)};
  render::RgbImage image = SolidImage(320, 240, {0, 0, 0});
  const OverlayStyle style;
  DrawBoxes(image, camera, boxes, style);
  int checked = 0;
  for (int i = 0; i < 8; ++i) {
    for (const int bit : {1, 2, 4}) {
      if ((i & bit) != 0) continue;
      const Eigen::Vector3d& a = boxes[0].corners_W[static_cast<std::size_t>(i)];
      const Eigen::Vector3d& b = boxes[0].corners_W[static_cast<std::size_t>(i | bit)];
      for (const double t : {0.2, 0.35, 0.5, 0.65, 0.8}) {
        const auto uvz = camera.Project(a + t * (b - a));
        ASSERT_TRUE(uvz.has_value());
        const int u = static_cast<int>(std::lround(uvz->x()));
        const int v = static_cast<int>(std::lround(uvz->y()));
        ASSERT_TRUE(u >= 0 && u < 320 && v >= 0 && v < 240) << "the test box must be in view";
        EXPECT_EQ(image.At(u, v), style.matched_rgb) << "edge " << i << "-" << (i | bit) << " at t " << t;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 60);
  // Pixels well away from every edge stay untouched: the box's projected
  // centre and the image corners.
  const auto centre = camera.Project(X_WBox.translation());
  ASSERT_TRUE(centre.has_value());
  EXPECT_EQ(image.At(static_cast<int>(std::lround(centre->x())), static_cast<int>(std::lround(centre->y()))),
            (Rgb{0, 0, 0}));
  EXPECT_EQ(image.At(0, 0), (Rgb{0, 0, 0}));
}

int CountColour(const render::RgbImage& image, const Rgb& colour) {
  int count = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) count += image.At(u, v) == colour ? 1 : 0;
  }
  return count;
}

TEST(OverlayTest, MatchedAndUnmatchedBoxesHaveTheirColoursAndLabels) {
  const render::CameraView camera = ForwardCamera();
  Eigen::Isometry3d X_left = Eigen::Isometry3d::Identity();
  X_left.translation() = Eigen::Vector3d(2.0, 0.4, -0.2);
  Eigen::Isometry3d X_right = Eigen::Isometry3d::Identity();
  X_right.translation() = Eigen::Vector3d(2.0, -0.4, -0.2);
  const OverlayStyle style;
  const std::vector<OverlayBox> unlabelled = {OverlayBox::FromPose(X_left, {0.2, 0.2, 0.2}, "", true),
                                              OverlayBox::FromPose(X_right, {0.2, 0.2, 0.2}, "", false)};
  const std::vector<OverlayBox> labelled = {
      OverlayBox::FromPose(X_left, {0.2, 0.2, 0.2}, "cup", true),
      OverlayBox::FromPose(X_right, {0.2, 0.2, 0.2}, "object 2", false)};
  render::RgbImage plain = SolidImage(320, 240, {0, 0, 0});
  render::RgbImage tagged = plain;
  DrawBoxes(plain, camera, unlabelled, style);
  DrawBoxes(tagged, camera, labelled, style);
  // The matched box is in the left half (world +y), the unmatched in the right.
  int matched_left = 0, unmatched_right = 0, stray = 0;
  for (int v = 0; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) {
      const Rgb rgb = plain.At(u, v);
      if (rgb == style.matched_rgb) (u < 160 ? matched_left : stray)++;
      if (rgb == style.unmatched_rgb) (u >= 160 ? unmatched_right : stray)++;
    }
  }
  EXPECT_GT(matched_left, 100);
  EXPECT_GT(unmatched_right, 100);
  EXPECT_EQ(stray, 0);
  // A label is a filled tag of the box's colour with dark text in it.
  EXPECT_GT(CountColour(tagged, style.matched_rgb), CountColour(plain, style.matched_rgb) + 100);
  EXPECT_GT(CountColour(tagged, style.unmatched_rgb), CountColour(plain, style.unmatched_rgb) + 100);
}

TEST(OverlayTest, MatchedBoxesAreDrawnOverUnmatchedOnes) {
  const render::CameraView camera = ForwardCamera();
  Eigen::Isometry3d X_WBox = Eigen::Isometry3d::Identity();
  X_WBox.translation() = Eigen::Vector3d(2.0, 0.0, 0.0);
  // The same box twice, the unmatched one last in the list.
  const std::vector<OverlayBox> boxes = {OverlayBox::FromPose(X_WBox, {0.3, 0.3, 0.3}, "", true),
                                         OverlayBox::FromPose(X_WBox, {0.3, 0.3, 0.3}, "", false)};
  render::RgbImage image = SolidImage(320, 240, {0, 0, 0});
  const OverlayStyle style;
  DrawBoxes(image, camera, boxes, style);
  EXPECT_GT(CountColour(image, style.matched_rgb), 100);
  EXPECT_EQ(CountColour(image, style.unmatched_rgb), 0);
}

TEST(OverlayTest, BoxAcrossTheCameraPlaneDrawsOnlyItsVisiblePart) {
  const render::CameraView camera = ForwardCamera();
  Eigen::Isometry3d X_across = Eigen::Isometry3d::Identity();
  X_across.translation() = Eigen::Vector3d(0.0, 0.0, -0.3);  // straddles x = 0, below the axis
  Eigen::Isometry3d X_behind = Eigen::Isometry3d::Identity();
  X_behind.translation() = Eigen::Vector3d(-2.0, 0.0, 0.0);
  const std::vector<OverlayBox> behind = {OverlayBox::FromPose(X_behind, {0.5, 0.5, 0.5}, "behind", false)};
  render::RgbImage untouched = SolidImage(320, 240, {5, 5, 5});
  DrawBoxes(untouched, camera, behind, {});
  EXPECT_EQ(CountColour(untouched, {5, 5, 5}), 320 * 240) << "a box behind the camera draws nothing";

  const std::vector<OverlayBox> across = {OverlayBox::FromPose(X_across, {1.0, 0.4, 0.2}, "", false)};
  render::RgbImage image = SolidImage(320, 240, {5, 5, 5});
  DrawBoxes(image, camera, across, {});
  EXPECT_GT(CountColour(image, OverlayStyle{}.unmatched_rgb), 50) << "its front part is drawn";
}

TEST(OverlayTest, HeadOverlayDrawsBoxesUnderTheCaption) {
  const render::CameraView camera = ForwardCamera();
  Eigen::Isometry3d X_WBox = Eigen::Isometry3d::Identity();
  X_WBox.translation() = Eigen::Vector3d(1.5, 0.0, 0.0);
  const std::vector<OverlayBox> boxes = {OverlayBox::FromPose(X_WBox, {0.3, 0.3, 0.3}, "cup", true)};
  const render::RgbImage plain = SolidImage(320, 240, {60, 60, 60});
  const render::RgbImage head = DrawHeadOverlay(plain, camera, boxes, SampleCaption());
  render::RgbImage boxes_only = plain;
  DrawBoxes(boxes_only, camera, boxes);
  const render::RgbImage expected = DrawCaption(boxes_only, SampleCaption());
  EXPECT_EQ(head.pixels, expected.pixels);
  EXPECT_EQ(DrawObserverOverlay(plain, SampleCaption()).pixels, DrawCaption(plain, SampleCaption()).pixels);
}

TEST(OverlayTest, MalformedInputsAreRefusedWithTheReason) {
  render::RgbImage empty;
  try {
    DrawCaption(empty, SampleCaption());
    FAIL() << "an empty image must be refused";
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("the image to caption is empty (0x0 pixels)"));
  }
  render::RgbImage short_buffer = SolidImage(10, 10, {0, 0, 0});
  short_buffer.pixels.resize(20);
  try {
    DrawCaption(short_buffer, SampleCaption());
    FAIL() << "a short buffer must be refused";
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("claims 10x10 pixels but holds 20 bytes instead of 300"));
  }
  render::RgbImage image = SolidImage(160, 120, {0, 0, 0});
  try {
    DrawBoxes(image, ForwardCamera(320, 240), {});
    FAIL() << "a camera of another size must be refused";
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("the camera view is 320x240 but the image is 160x120"));
  }
  OverlayStyle thick;
  thick.box_thickness = 0;
  try {
    DrawBoxes(image, ForwardCamera(160, 120), {}, thick);
    FAIL() << "a zero thickness must be refused";
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("box thickness must be 1..64 pixels, got 0"));
  }
}

// A table top with two blocks seen through a named camera: rendering,
// projection and overlay together, twice, give the same PNG bytes.
constexpr const char* kSceneXml = R"(
<mujoco model="traceviz_overlay">
  <visual>
    <global offwidth="320" offheight="240"/>
  </visual>
  <worldbody>
    <light pos="0.5 -0.5 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.6 0.6 0.6 1"/>
    <geom name="red" type="box" pos="1 0.15 0.05" size="0.05 0.05 0.05" rgba="0.9 0.1 0.1 1"/>
    <geom name="blue" type="box" pos="1 -0.2 0.04" size="0.04 0.06 0.04" rgba="0.1 0.1 0.9 1"/>
    <camera name="head" pos="0 0 0.5" xyaxes="0 -1 0 0.45 0 0.89" fovy="50"/>
  </worldbody>
</mujoco>
)";

TEST(OverlayTest, RenderedHeadOverlayIsTheSameBytesTwice) {
  const ScratchDir scratch;
  core::ModelPtr model = core::LoadModelFromXml(kSceneXml);
  core::DataPtr data = core::MakeData(model.get());
  mj_forward(model.get(), data.get());
  std::vector<std::vector<char>> files;
  for (int run = 0; run < 2; ++run) {
    render::OffscreenRenderer renderer(*model);
    const render::RgbdFrame frame = renderer.Render(*data, render::NamedCamera{"head"}, {320, 240});
    Eigen::Isometry3d X_red = Eigen::Isometry3d::Identity();
    X_red.translation() = Eigen::Vector3d(1.0, 0.15, 0.05);
    Eigen::Isometry3d X_blue = Eigen::Isometry3d::Identity();
    X_blue.translation() = Eigen::Vector3d(1.0, -0.2, 0.04);
    const std::vector<OverlayBox> boxes = {OverlayBox::FromPose(X_red, {0.1, 0.1, 0.1}, "red_block", true),
                                           OverlayBox::FromPose(X_blue, {0.08, 0.12, 0.08}, "", false)};
    const render::RgbImage head = DrawHeadOverlay(frame.rgb, frame.camera, boxes, SampleCaption());
    // The red block's top front corner is outlined in the matched colour.
    const auto corner = frame.camera.Project(boxes[0].corners_W[4]);
    ASSERT_TRUE(corner.has_value());
    EXPECT_EQ(head.At(static_cast<int>(std::lround(corner->x())), static_cast<int>(std::lround(corner->y()))),
              OverlayStyle{}.matched_rgb);
    const auto path = scratch / ("head_" + std::to_string(run) + ".png");
    WriteTracePng(head, path);
    files.push_back(ReadBytes(path));
  }
  ASSERT_GT(files[0].size(), 1000u);
  EXPECT_EQ(files[0], files[1]);
}

}  // namespace
}  // namespace roboflow::traceviz
