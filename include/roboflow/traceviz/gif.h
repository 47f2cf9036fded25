#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include "roboflow/render/image.h"
#include "roboflow/traceviz/traceviz_error.h"

// An animated GIF89a writer of our own (LZW, one fixed palette), used for
// trace videos where MP4 cannot be written and wherever a file must be the
// same bytes on every machine: no library, no encoder version, no thread
// count enters it.
namespace roboflow::traceviz {

// The fixed palette: a 6 x 7 x 6 colour cube (6 levels of red and blue, 7 of
// green, to which the eye is most sensitive): 252 colours, padded to 256 with
// black. Index = 42 r + 6 g + b for levels r, b in 0..5 and g in 0..6, level
// value = round(level * 255 / (levels - 1)).
inline constexpr int kGifRedLevels = 6;
inline constexpr int kGifGreenLevels = 7;
inline constexpr int kGifBlueLevels = 6;

// The palette index of every pixel, row-major. With `dither`, an 8 x 8
// Bayer ordered dither (fixed threshold per pixel position, no error
// diffusion, integer arithmetic) softens the banding of 6-7 levels; without
// it each channel goes to its nearest level.
std::vector<std::uint8_t> QuantizeForGif(const render::RgbImage& image, bool dither);
// The colours QuantizeForGif gives, as an image: what a GIF decoder shows.
render::RgbImage GifPaletteImage(const render::RgbImage& image, bool dither);

struct GifOptions {
  int delay_cs = 50;   // display time of each frame, 1/100 s (2..65535)
  bool dither = true;  // ordered dither; off: nearest palette colour
  bool loop = true;    // NETSCAPE2.0 extension: loop forever
};

// Writes frames as they come (memory: two frames of palette indices). Each
// frame after the first stores only the rectangle that changed since the one
// before (a 1 x 1 patch when nothing did), left in place on the canvas, so a
// held frame costs a few bytes and a decoder still counts one frame per
// Add(). Throws TraceImageError for a file that cannot be written, a size of
// 0 or above 65535, bad options, and frames of another size.
class GifWriter {
 public:
  GifWriter(const std::filesystem::path& path, int width, int height, const GifOptions& options = {});
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  void Add(const render::RgbImage& frame);
  // Writes the trailer and closes the file; further Add() calls throw.
  void Close();

  int frames() const { return frames_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  void WriteFrame(int left, int top, int width, int height);
  void Check() const;

  std::filesystem::path path_;
  std::ofstream file_;
  int width_;
  int height_;
  GifOptions options_;
  int frames_ = 0;
  bool closed_ = false;
  std::vector<std::uint8_t> previous_;
  std::vector<std::uint8_t> current_;
};

}  // namespace roboflow::traceviz
