#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace roboflow::world {

// Every fiducial in a composed world comes from OpenCV's ArUco dictionary
// DICT_4X4_50: 4x4 data bits, ids 0..49. Small bit grids stay decodable in
// the low-resolution head-camera images the perception module works on.
inline constexpr int kMarkerIdCount = 50;
inline constexpr const char* kMarkerDictionaryName = "DICT_4X4_50";

// The marker's geometry as drawn on a texture: the black square (with its
// one-cell black border) spans kMarkerCells cells, surrounded by a white quiet
// zone of one cell on every side, so the textured face is
// kMarkerTextureCells / kMarkerCells times the marker's nominal size.
inline constexpr int kMarkerCells = 6;
inline constexpr int kMarkerTextureCells = 8;

// The side of the textured square for a marker whose black square is `size`.
inline double MarkerTextureSide(double size) {
  return size * kMarkerTextureCells / static_cast<double>(kMarkerCells);
}

// A grayscale (CV_8UC1) image of marker `id` with its white quiet zone,
// kMarkerTextureCells * pixels_per_cell pixels square. Throws
// std::invalid_argument for an id outside 0..kMarkerIdCount-1.
cv::Mat MarkerImage(int id, int pixels_per_cell = 16);

// The image encoded as PNG bytes (deterministic for equal images).
std::string EncodePng(const cv::Mat& image);
// Decodes PNG (or any format OpenCV reads) bytes; an empty Mat if invalid.
cv::Mat DecodeImage(const std::string& bytes);

// The ids of the DICT_4X4_50 markers found in an image (gray or BGR), in
// ascending order, each once.
std::vector<int> DetectMarkerIds(const cv::Mat& image);

}  // namespace roboflow::world
