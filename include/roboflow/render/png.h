#pragma once

#include <cstdint>
#include <string>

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

}  // namespace roboflow::render
