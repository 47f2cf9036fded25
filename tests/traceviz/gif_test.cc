#include "roboflow/traceviz/gif.h"

#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "roboflow/traceviz/overlay.h"
#include "scratch.h"

namespace roboflow::traceviz {
namespace {

using ::testing::HasSubstr;
using testing::ReadBytes;
using testing::ScratchDir;
using testing::SolidImage;

// Decodes every frame with FFmpeg (through OpenCV), an implementation
// independent of ours, as RGB images.
std::vector<render::RgbImage> DecodeAll(const std::filesystem::path& path) {
  cv::VideoCapture capture(path.string(), cv::CAP_FFMPEG);
  EXPECT_TRUE(capture.isOpened()) << path;
  std::vector<render::RgbImage> frames;
  cv::Mat bgr;
  while (capture.read(bgr)) {
    render::RgbImage image;
    image.width = bgr.cols;
    image.height = bgr.rows;
    image.pixels.resize(static_cast<std::size_t>(bgr.cols) * bgr.rows * 3);
    cv::cvtColor(bgr, image.AsMat(), cv::COLOR_BGR2RGB);
    frames.push_back(std::move(image));
  }
  return frames;
}

render::RgbImage Noise(int width, int height, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  render::RgbImage image = SolidImage(width, height, {0, 0, 0});
  for (auto& byte : image.pixels) byte = static_cast<std::uint8_t>(random() & 0xFF);
  return image;
}

render::RgbImage Gradient(int width, int height, int phase) {
  render::RgbImage image = SolidImage(width, height, {0, 0, 0});
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(v) * width + u) * 3];
      p[0] = static_cast<std::uint8_t>((u * 255) / std::max(1, width - 1));
      p[1] = static_cast<std::uint8_t>((v * 255) / std::max(1, height - 1));
      p[2] = static_cast<std::uint8_t>((phase * 40) & 0xFF);
    }
  }
  return image;
}

TEST(GifTest, NearestLevelsWithoutDither) {
  const auto black = QuantizeForGif(SolidImage(2, 2, {0, 0, 0}), false);
  EXPECT_EQ(black, std::vector<std::uint8_t>(4, 0));
  const auto white = QuantizeForGif(SolidImage(1, 1, {255, 255, 255}), false);
  EXPECT_EQ(white[0], 251);  // 42 * 5 + 6 * 6 + 5
  // 128 is level 3 of 6 in red and blue (153), level 3 of 7 in green (128).
  EXPECT_EQ(GifPaletteImage(SolidImage(1, 1, {128, 128, 128}), false).At(0, 0), (Rgb{153, 128, 153}));
  EXPECT_EQ(GifPaletteImage(SolidImage(1, 1, {255, 0, 102}), false).At(0, 0), (Rgb{255, 0, 102}));
}

TEST(GifTest, OrderedDitherKeepsTheMeanColour) {
  const render::RgbImage grey = SolidImage(64, 64, {100, 100, 100});
  const render::RgbImage dithered = GifPaletteImage(grey, true);
  const render::RgbImage nearest = GifPaletteImage(grey, false);
  double sum[3] = {0, 0, 0};
  for (std::size_t i = 0; i < dithered.pixels.size(); ++i) sum[i % 3] += dithered.pixels[i];
  for (double& s : sum) s /= 64.0 * 64.0;
  EXPECT_NEAR(sum[0], 100.0, 2.0);
  EXPECT_NEAR(sum[1], 100.0, 2.0);
  EXPECT_NEAR(sum[2], 100.0, 2.0);
  // Without dither the flat grey goes to one level, 102 in red (level 2).
  EXPECT_EQ(nearest.At(10, 10)[0], 102);
}

// Frames of every kind: full first frame, a held (identical) frame, a frame
// where only a small patch changed, and a frame where everything changed.
TEST(GifTest, DecodesToTheQuantizedFramesInOrder) {
  const ScratchDir scratch;
  const auto path = scratch / "frames.gif";
  std::vector<render::RgbImage> frames;
  frames.push_back(Gradient(48, 36, 0));
  frames.push_back(frames.back());
  render::RgbImage patched = frames.back();
  for (int v = 10; v < 14; ++v) {
    for (int u = 20; u < 30; ++u) {
      std::uint8_t* p = &patched.pixels[(static_cast<std::size_t>(v) * 48 + u) * 3];
      p[0] = 255;
      p[1] = 255;
      p[2] = 255;
    }
  }
  frames.push_back(patched);
  frames.push_back(Gradient(48, 36, 3));
  frames.push_back(SolidImage(48, 36, {0, 0, 0}));
  {
    GifWriter writer(path, 48, 36);
    for (const auto& frame : frames) writer.Add(frame);
    EXPECT_EQ(writer.frames(), 5);
    writer.Close();
  }
  const std::vector<render::RgbImage> decoded = DecodeAll(path);
  ASSERT_EQ(decoded.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    ASSERT_EQ(decoded[i].width, 48);
    ASSERT_EQ(decoded[i].height, 36);
    EXPECT_EQ(decoded[i].pixels, GifPaletteImage(frames[i], true).pixels) << "frame " << i;
  }
}

// Random colours fill the LZW table many times over: codes widen to 12 bits
// and the table is cleared repeatedly.
TEST(GifTest, LzwRoundTripsNoiseThroughTableClears) {
  const ScratchDir scratch;
  const auto path = scratch / "noise.gif";
  GifOptions options;
  options.dither = false;
  const render::RgbImage a = Noise(200, 150, 1);
  const render::RgbImage b = Noise(200, 150, 2);
  {
    GifWriter writer(path, 200, 150, options);
    writer.Add(a);
    writer.Add(b);
    writer.Close();
  }
  const auto decoded = DecodeAll(path);
  ASSERT_EQ(decoded.size(), 2u);
  EXPECT_EQ(decoded[0].pixels, GifPaletteImage(a, false).pixels);
  EXPECT_EQ(decoded[1].pixels, GifPaletteImage(b, false).pixels);
}

TEST(GifTest, SameFramesGiveTheSameBytes) {
  const ScratchDir scratch;
  for (const char* name : {"a.gif", "b.gif"}) {
    GifWriter writer(scratch / name, 64, 48);
    for (int i = 0; i < 4; ++i) writer.Add(Gradient(64, 48, i));
    writer.Close();
  }
  const auto a = ReadBytes(scratch / "a.gif");
  ASSERT_GT(a.size(), 800u);
  EXPECT_EQ(a, ReadBytes(scratch / "b.gif"));
  EXPECT_EQ(std::string(a.begin(), a.begin() + 6), "GIF89a");
  EXPECT_EQ(a.back(), 0x3B);
}

TEST(GifTest, HeldFramesCostAFewBytes) {
  const ScratchDir scratch;
  std::uintmax_t sizes[2] = {0, 0};
  for (int held = 0; held < 2; ++held) {
    const auto path = scratch / ("held" + std::to_string(held) + ".gif");
    GifWriter writer(path, 64, 48);
    const render::RgbImage frame = Gradient(64, 48, 1);
    for (int i = 0; i < 1 + held * 10; ++i) writer.Add(frame);
    writer.Close();
    sizes[held] = std::filesystem::file_size(path);
  }
  EXPECT_LT(sizes[1] - sizes[0], 10u * 30u) << "ten held frames";
}

TEST(GifTest, BadInputsAreRefusedWithTheReason) {
  const ScratchDir scratch;
  try {
    GifWriter writer(scratch / "zero.gif", 0, 10);
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("GIF size must be 1..65535 pixels per side, got 0x10"));
  }
  GifOptions fast;
  fast.delay_cs = 1;
  try {
    GifWriter writer(scratch / "fast.gif", 10, 10, fast);
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("GIF frame delay must be 2..65535 hundredths of a second"));
  }
  try {
    GifWriter writer(scratch / "missing" / "x.gif", 10, 10);
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("cannot write GIF"));
    EXPECT_THAT(error.what(), HasSubstr("No such file or directory"));
  }
  GifWriter writer(scratch / "sizes.gif", 10, 10);
  writer.Add(SolidImage(10, 10, {1, 2, 3}));
  try {
    writer.Add(SolidImage(12, 10, {1, 2, 3}));
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("GIF frame 1 is 12x10 but"));
    EXPECT_THAT(error.what(), HasSubstr("is 10x10; every frame must have the same size"));
  }
  writer.Close();
  try {
    writer.Add(SolidImage(10, 10, {1, 2, 3}));
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("is already closed"));
  }
}

}  // namespace
}  // namespace roboflow::traceviz
