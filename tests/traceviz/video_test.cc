#include "roboflow/traceviz/video.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "roboflow/core/mujoco.h"
#include "roboflow/render/offscreen_renderer.h"
#include "roboflow/traceviz/overlay.h"
#include "scratch.h"

namespace roboflow::traceviz {
namespace {

using ::testing::HasSubstr;
using testing::ReadBytes;
using testing::ScratchDir;
using testing::SolidImage;

struct Decoded {
  int reported_frames = 0;  // CAP_PROP_FRAME_COUNT
  std::vector<render::RgbImage> frames;
};

Decoded DecodeAll(const std::filesystem::path& path) {
  Decoded decoded;
  cv::VideoCapture capture(path.string(), cv::CAP_FFMPEG);
  EXPECT_TRUE(capture.isOpened()) << path;
  decoded.reported_frames = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT));
  cv::Mat bgr;
  while (capture.read(bgr)) {
    render::RgbImage image = SolidImage(bgr.cols, bgr.rows, {0, 0, 0});
    cv::cvtColor(bgr, image.AsMat(), cv::COLOR_BGR2RGB);
    decoded.frames.push_back(std::move(image));
  }
  return decoded;
}

// A frame that says which one it is: a bright block whose position moves
// with `i` on a colour that changes with it.
render::RgbImage Numbered(int i, int width = 64, int height = 48) {
  render::RgbImage image = SolidImage(
      width, height, {static_cast<std::uint8_t>(30 + 10 * i), 90, static_cast<std::uint8_t>(200 - 10 * i)});
  cv::rectangle(image.AsMat(), cv::Rect((4 * i) % (width - 12), 10, 12, 12), cv::Scalar(250, 250, 250),
                cv::FILLED);
  return image;
}

double MeanAbsDiff(const render::RgbImage& a, const render::RgbImage& b, int width, int height) {
  double sum = 0.0;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      for (int c = 0; c < 3; ++c) sum += std::abs(int(a.At(u, v)[c]) - int(b.At(u, v)[c]));
    }
  }
  return sum / (3.0 * width * height);
}

VideoOptions GifOnly(double period) {
  VideoOptions options;
  options.format = VideoFormat::kGif;
  options.sample_period_s = period;
  return options;
}

TEST(VideoTest, FrameCountFollowsTheSimTimeRate) {
  const ScratchDir scratch;
  // 21 frames, 0.1 s apart, sampled every 0.5 s: samples at 0, 0.5, ..., 2.0,
  // each showing the frame pushed at that time. The times are sums of 0.1, as
  // a stepping loop would make them (0.1 * 5 != 0.5 exactly).
  TraceVideoWriter writer(scratch / "video", GifOnly(0.5));
  double t = 0.0;
  for (int i = 0; i <= 20; ++i) {
    writer.Push(Numbered(i), t);
    t += 0.1;
  }
  const VideoSummary summary = writer.Close();
  EXPECT_EQ(summary.frames, 5);
  EXPECT_EQ(summary.format, VideoFormat::kGif);
  EXPECT_EQ(summary.codec, "gif");
  EXPECT_EQ(summary.path, scratch / "video.gif");
  EXPECT_DOUBLE_EQ(summary.fps, 2.0);
  EXPECT_DOUBLE_EQ(summary.first_sample_time, 0.0);
  EXPECT_DOUBLE_EQ(summary.last_sample_time, 2.0);
  const Decoded decoded = DecodeAll(summary.path);
  ASSERT_EQ(decoded.frames.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(decoded.frames[static_cast<std::size_t>(k)].pixels,
              GifPaletteImage(Numbered(5 * k), true).pixels)
        << "sample " << k << " shows frame " << 5 * k;
  }
}

TEST(VideoTest, SparseFramesAreHeldAndTheLastIsAlwaysShown) {
  const ScratchDir scratch;
  TraceVideoWriter writer(scratch / "held.gif", GifOnly(0.25));
  writer.Push(Numbered(0), 10.0);
  writer.Push(Numbered(1), 11.2);
  EXPECT_EQ(writer.frames_written(), 5);  // samples 10.0 .. 11.0 show frame 0
  const VideoSummary summary = writer.Close();
  // ceil(1.2 / 0.25) + 1 = 6: the sample at 11.25 shows the last frame.
  EXPECT_EQ(summary.frames, 6);
  EXPECT_DOUBLE_EQ(summary.last_sample_time, 11.25);
  const Decoded decoded = DecodeAll(summary.path);
  ASSERT_EQ(decoded.frames.size(), 6u);
  const auto first = GifPaletteImage(Numbered(0), true).pixels;
  for (int k = 0; k < 5; ++k) EXPECT_EQ(decoded.frames[static_cast<std::size_t>(k)].pixels, first);
  EXPECT_EQ(decoded.frames[5].pixels, GifPaletteImage(Numbered(1), true).pixels);
}

TEST(VideoTest, DenseFramesAreDroppedToHoldTheRate) {
  const ScratchDir scratch;
  VideoOptions options = GifOnly(1.0);
  options.playback_fps = 5.0;
  TraceVideoWriter writer(scratch / "dense", options);
  for (int i = 0; i <= 300; ++i) writer.Push(Numbered(i % 7), 0.01 * i);  // 3 s at 100 Hz
  const VideoSummary summary = writer.Close();
  EXPECT_EQ(summary.frames, 4);
  EXPECT_DOUBLE_EQ(summary.fps, 5.0);  // delay 20 cs
  EXPECT_EQ(DecodeAll(summary.path).frames.size(), 4u);
}

TEST(VideoTest, OneFrameMakesAOneFrameVideo) {
  const ScratchDir scratch;
  TraceVideoWriter writer(scratch / "one", GifOnly(0.5));
  writer.Push(Numbered(3), 4.0);
  EXPECT_EQ(writer.Close().frames, 1);
}

TEST(VideoTest, Mp4WorksWithH264OnThisMachine) {
  const ScratchDir scratch;
  EXPECT_TRUE(Mp4Available("avc1", scratch.path())) << "OpenCV's FFmpeg backend cannot write H.264";
  EXPECT_TRUE(Mp4Available("mp4v", scratch.path())) << "OpenCV's FFmpeg backend cannot write MPEG-4";
  EXPECT_FALSE(Mp4Available("zzzz", scratch.path()));
  EXPECT_TRUE(std::filesystem::is_empty(scratch.path())) << "probes leave no files";
}

TEST(VideoTest, Mp4ReopensWithTheExpectedFrameCountAndFrames) {
  const ScratchDir scratch;
  VideoOptions options;
  options.format = VideoFormat::kMp4;
  options.sample_period_s = 0.5;
  TraceVideoWriter writer(scratch / "video.mp4", options);
  for (int i = 0; i <= 6; ++i) writer.Push(Numbered(i), 0.5 * i);
  const VideoSummary summary = writer.Close();
  EXPECT_EQ(summary.format, VideoFormat::kMp4);
  EXPECT_EQ(summary.codec, "avc1");
  EXPECT_EQ(summary.path, scratch / "video.mp4");
  EXPECT_EQ(summary.frames, 7);
  EXPECT_EQ(summary.width, 64);
  EXPECT_EQ(summary.height, 48);
  const Decoded decoded = DecodeAll(summary.path);
  EXPECT_EQ(decoded.reported_frames, 7);
  ASSERT_EQ(decoded.frames.size(), 7u);
  for (int i = 0; i <= 6; ++i) {
    const auto& frame = decoded.frames[static_cast<std::size_t>(i)];
    ASSERT_EQ(frame.width, 64);
    ASSERT_EQ(frame.height, 48);
    // Lossy, but each frame is clearly its own (neighbours differ by > 10).
    EXPECT_LT(MeanAbsDiff(frame, Numbered(i), 64, 48), 6.0) << "frame " << i;
  }
}

// libx264 and FFmpeg's MP4 muxer write no time stamps or random ids: on one
// machine the same frames give the same file.
TEST(VideoTest, Mp4OfTheSameFramesIsTheSameBytes) {
  const ScratchDir scratch;
  VideoOptions options;
  options.format = VideoFormat::kMp4;
  for (const char* name : {"a", "b"}) {
    TraceVideoWriter writer(scratch / name, options);
    for (int i = 0; i < 5; ++i) writer.Push(Numbered(i), 0.5 * i);
    EXPECT_EQ(writer.Close().frames, 5);
  }
  const auto a = ReadBytes(scratch / "a.mp4");
  ASSERT_GT(a.size(), 500u);
  EXPECT_EQ(a, ReadBytes(scratch / "b.mp4"));
}

TEST(VideoTest, Mp4PadsOddSizesToEven) {
  const ScratchDir scratch;
  VideoOptions options;
  options.format = VideoFormat::kMp4;
  TraceVideoWriter writer(scratch / "odd", options);
  writer.Push(Numbered(1, 63, 47), 0.0);
  const VideoSummary summary = writer.Close();
  EXPECT_EQ(summary.width, 64);
  EXPECT_EQ(summary.height, 48);
  const Decoded decoded = DecodeAll(summary.path);
  ASSERT_EQ(decoded.frames.size(), 1u);
  EXPECT_EQ(decoded.frames[0].width, 64);
  EXPECT_EQ(decoded.frames[0].height, 48);
  EXPECT_LT(MeanAbsDiff(decoded.frames[0], Numbered(1, 63, 47), 63, 47), 6.0);
}

TEST(VideoTest, AutoFallsBackToGifWhenNoMp4CodecOpens) {
  const ScratchDir scratch;
  VideoOptions options;
  options.mp4_fourccs = {"zzzz"};
  TraceVideoWriter writer(scratch / "video.mp4", options);
  writer.Push(Numbered(0), 0.0);
  writer.Push(Numbered(1), 0.5);
  const VideoSummary summary = writer.Close();
  EXPECT_EQ(summary.format, VideoFormat::kGif);
  EXPECT_EQ(summary.path, scratch / "video.gif");
  EXPECT_FALSE(std::filesystem::exists(scratch / "video.mp4"));
  EXPECT_EQ(DecodeAll(summary.path).frames.size(), 2u);
}

TEST(VideoTest, Mp4OnlyWithoutACodecIsAnError) {
  const ScratchDir scratch;
  VideoOptions options;
  options.format = VideoFormat::kMp4;
  options.mp4_fourccs = {"zzzz"};
  TraceVideoWriter writer(scratch / "video", options);
  try {
    writer.Push(Numbered(0), 0.0);
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("cannot open an MP4 writer for"));
    EXPECT_THAT(error.what(), HasSubstr("with codecs zzzz"));
  }
}

TEST(VideoTest, GifVideoOfTheSameFramesIsTheSameBytes) {
  const ScratchDir scratch;
  for (const char* name : {"a", "b"}) {
    TraceVideoWriter writer(scratch / name, GifOnly(0.5));
    for (int i = 0; i < 6; ++i) writer.Push(Numbered(i), 0.3 * i);
    writer.Close();
  }
  EXPECT_EQ(ReadBytes(scratch / "a.gif"), ReadBytes(scratch / "b.gif"));
}

TEST(VideoTest, BadInputsAreRefusedWithTheReason) {
  const ScratchDir scratch;
  auto expect_error = [](auto&& action, const std::string& text) {
    try {
      action();
      ADD_FAILURE() << "expected an error containing: " << text;
    } catch (const TraceImageError& error) {
      EXPECT_THAT(error.what(), HasSubstr(text));
    }
  };
  expect_error([&] { TraceVideoWriter(scratch / "v", GifOnly(0.0)); },
               "video sample period must be a positive number of seconds, got 0");
  expect_error([&] { TraceVideoWriter(scratch / "missing" / "v", GifOnly(0.5)); },
               "folder " + (scratch / "missing").string() + " does not exist");
  {
    TraceVideoWriter writer(scratch / "empty", GifOnly(0.5));
    expect_error([&] { writer.Close(); }, "no frames were pushed to video");
  }
  EXPECT_FALSE(std::filesystem::exists(scratch / "empty.gif"));
  {
    TraceVideoWriter writer(scratch / "sizes", GifOnly(0.5));
    writer.Push(Numbered(0), 0.0);
    expect_error([&] { writer.Push(Numbered(0, 32, 24), 1.0); },
                 "video frame 1 is 32x24 but the video is 64x48");
    expect_error([&] { writer.Push(Numbered(0), -1.0); },
                 "video frame 1 has sim time -1.000000 s, before the previous frame's 0.000000 s");
    expect_error([&] { writer.Push(Numbered(0), std::numeric_limits<double>::quiet_NaN()); },
                 "video frame 1 has sim time nan; it must be finite");
    expect_error([&] { writer.Push(render::RgbImage{}, 2.0); }, "video frame 1 is empty");
  }
  {
    VideoOptions options = GifOnly(0.001);
    options.max_frames = 100;
    TraceVideoWriter writer(scratch / "jump", options);
    writer.Push(Numbered(0), 0.0);
    expect_error([&] { writer.Push(Numbered(1), 3600.0); }, "would exceed 100 frames");
  }
}

// OpenCV's video writer (FFmpeg, GStreamer linked in) must not bring libEGL
// into a process that renders with OSMesa, and rendering must still work
// after a video was written.
TEST(VideoTest, RenderingProcessWithVideoWriterLoadsNoEgl) {
  const ScratchDir scratch;
  core::ModelPtr model =
      core::LoadModelFromXml("<mujoco><worldbody><geom size='1 1 0.1' type='plane'/></worldbody></mujoco>");
  core::DataPtr data = core::MakeData(model.get());
  mj_forward(model.get(), data.get());
  render::OffscreenRenderer renderer(*model);
  const render::RgbImage before = renderer.RenderRgb(*data, render::DefaultFreeCamera{}, {64, 48});
  VideoOptions options;
  options.format = VideoFormat::kMp4;
  TraceVideoWriter writer(scratch / "video", options);
  writer.Push(before, 0.0);
  writer.Push(renderer.RenderRgb(*data, render::DefaultFreeCamera{}, {64, 48}), 0.5);
  EXPECT_EQ(writer.Close().codec, "avc1");
  const render::RgbImage after = renderer.RenderRgb(*data, render::DefaultFreeCamera{}, {64, 48});
  EXPECT_EQ(before.pixels, after.pixels);
  std::ifstream maps("/proc/self/maps");
  ASSERT_TRUE(maps.is_open());
  std::string line;
  bool osmesa = false;
  bool avcodec = false;
  while (std::getline(maps, line)) {
    EXPECT_THAT(line, ::testing::Not(HasSubstr("libEGL")));
    EXPECT_THAT(line, ::testing::Not(HasSubstr("opencv_highgui")));
    osmesa = osmesa || line.find("libOSMesa") != std::string::npos;
    avcodec = avcodec || line.find("libavcodec") != std::string::npos;
  }
  EXPECT_TRUE(osmesa);
  EXPECT_TRUE(avcodec) << "the check is only meaningful with FFmpeg loaded";
}

}  // namespace
}  // namespace roboflow::traceviz
