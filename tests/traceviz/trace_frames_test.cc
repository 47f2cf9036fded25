#include "roboflow/traceviz/trace_frames.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scratch.h"

namespace roboflow::traceviz {
namespace {

using ::testing::HasSubstr;

TEST(TraceFramesTest, CaptionComesFromTheTraceRecord) {
  interpreter::TraceRecord record;
  record.step = 7;
  record.graph = "lib.pick";
  record.node = "grasp";
  record.output = "success";
  record.sim_start = 3.0;
  record.sim_end = 5.25;
  const FrameCaption caption = CaptionFromTrace("tidy", record, *record.sim_end, "head");
  EXPECT_EQ(caption.program, "tidy");
  EXPECT_EQ(caption.graph, "lib.pick");
  EXPECT_EQ(caption.node, "grasp");
  EXPECT_EQ(caption.output, "success");
  EXPECT_DOUBLE_EQ(caption.sim_time, 5.25);
  EXPECT_EQ(caption.step, 7);
  EXPECT_EQ(caption.camera, "head");
  record.output.reset();  // a call: no output of its own
  EXPECT_EQ(CaptionFromTrace("tidy", record, 3.0, "observer").output, "");
}

TEST(TraceFramesTest, FileNamesAreNumberedAndPathSafe) {
  EXPECT_EQ(TraceImageFileName(3, "main", "pick_cup", "head"), "0003_main_pick_cup_head.png");
  EXPECT_EQ(TraceImageFileName(12345, "lib.pick/sub", "n 1", "observer"),
            "12345_lib-pick-sub_n-1_observer.png");
  try {
    TraceImageFileName(-1, "g", "n", "head");
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("trace image number must be >= 0, got -1"));
  }
  try {
    TraceImageFileName(0, "g", "n", "");
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("needs a camera"));
  }
}

TEST(TraceFramesTest, PngErrorsAreTraceImageErrors) {
  const testing::ScratchDir scratch;
  const render::RgbImage image = testing::SolidImage(4, 4, {1, 2, 3});
  try {
    WriteTracePng(image, scratch / "image.jpg");
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("the file name must end in .png"));
  }
  try {
    WriteTracePng(image, scratch / "missing" / "image.png");
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("cannot write"));
  }
  try {
    WriteTracePng(render::RgbImage{}, scratch / "empty.png");
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("the trace image is empty"));
  }
  WriteTracePng(image, scratch / "ok.png");
  EXPECT_TRUE(std::filesystem::exists(scratch / "ok.png"));
}

}  // namespace
}  // namespace roboflow::traceviz
