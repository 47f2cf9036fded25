#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

// PNG encoding through libpng itself, not OpenCV's imgcodecs: the first
// cv::imwrite / cv::imencode of a process initialises every codec OpenCV
// was built with, GDAL's ~200 drivers among them (GDALAllRegister), which
// cost each batch worker ~8 MB of resident memory and a noticeable part of
// its start (docs/batch.md "Lean workers"). The settings are OpenCV's
// defaults (sub filter, zlib level 1, Z_RLE), so the bytes are the ones
// cv::imwrite wrote before.
namespace roboflow::render {

// `pixels`: `height` rows of `width` * `channels` bytes, top row first;
// channels 1 (gray) or 3 (RGB). Throws std::runtime_error if libpng fails.
std::string EncodePng(const std::uint8_t* pixels, int width, int height, int channels);

// The RGB pixels of PNG `bytes` (any PNG libpng reads; gray is expanded),
// `height` rows of `width` * 3 bytes, top row first: EncodePng's input back,
// bit for bit, for an RGB image. Throws std::runtime_error when the bytes are
// not a PNG.
struct DecodedPng {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};
DecodedPng DecodePngRgb(std::string_view bytes);

}  // namespace roboflow::render
