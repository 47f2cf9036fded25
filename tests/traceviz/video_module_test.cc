// OpenCV's videoio (and the ~240 libraries it brings) is loaded only when a
// process writes an MP4: this test binary, like roboflow, does not link it.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "roboflow/traceviz/video.h"

namespace roboflow::traceviz {
namespace {

bool Mapped(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    if (line.find(library) != std::string::npos) return true;
  }
  return false;
}

render::RgbImage Gray(int value) {
  render::RgbImage image;
  image.width = 32;
  image.height = 24;
  image.pixels.assign(static_cast<std::size_t>(32 * 24 * 3), static_cast<std::uint8_t>(value));
  return image;
}

TEST(VideoModuleTest, VideoLibrariesAreLoadedOnlyForAnMp4) {
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("video_module_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  EXPECT_FALSE(Mapped("libopencv_videoio"));
  EXPECT_FALSE(Mapped("libavcodec"));
  {
    VideoOptions options;
    options.format = VideoFormat::kGif;
    TraceVideoWriter gif(scratch / "gif", options);
    gif.Push(Gray(10), 0.0);
    EXPECT_EQ(gif.Close().format, VideoFormat::kGif);
  }
  EXPECT_FALSE(Mapped("libopencv_videoio"));
  VideoOptions options;
  options.format = VideoFormat::kMp4;
  TraceVideoWriter mp4(scratch / "mp4", options);
  mp4.Push(Gray(10), 0.0);
  mp4.Push(Gray(200), 0.5);
  const VideoSummary summary = mp4.Close();
  EXPECT_EQ(summary.format, VideoFormat::kMp4);
  EXPECT_EQ(summary.frames, 2);
  EXPECT_GT(std::filesystem::file_size(summary.path), 0u);
  EXPECT_TRUE(Mapped("libroboflow_mp4.so"));
  EXPECT_TRUE(Mapped("libopencv_videoio"));
  std::filesystem::remove_all(scratch);
}

}  // namespace
}  // namespace roboflow::traceviz
