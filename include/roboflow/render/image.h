#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace roboflow::render {

// 8-bit RGB image, row-major, TOP row first, 3 bytes per pixel in R, G, B
// order. Pixel (u, v) is column u (rightwards) of row v (downwards).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 3

  std::array<std::uint8_t, 3> At(int u, int v) const;

  // A CV_8UC3 view of `pixels` (no copy), valid while the image lives and is
  // not resized. Channel order is RGB, not OpenCV's usual BGR: convert with
  // cv::cvtColor(..., cv::COLOR_RGB2BGR) before cv::imwrite or drawing with
  // BGR colours. The const overload's view must not be written to.
  cv::Mat AsMat();
  cv::Mat AsMat() const;
};

// Metric depth image: float32 metres along the camera's optical axis (not
// along the ray), row-major, top row first. Pixels where nothing was drawn
// (only background beyond the far plane) hold kNoSurface.
struct DepthImage {
  static constexpr float kNoSurface = 0.0f;

  int width = 0;
  int height = 0;
  std::vector<float> metres;  // width * height

  float At(int u, int v) const { return metres[static_cast<std::size_t>(v) * width + u]; }
  bool HasSurface(int u, int v) const { return At(u, v) != kNoSurface; }

  // A CV_32FC1 view of `metres` (no copy); the const overload's view must not
  // be written to.
  cv::Mat AsMat();
  cv::Mat AsMat() const;
};

// Per-pixel model geom id (index into mjModel geoms), -1 where no model geom
// was drawn. Ground truth: for tests and reports only, never for perception.
struct SegmentationImage {
  static constexpr int kNoGeom = -1;

  int width = 0;
  int height = 0;
  std::vector<std::int32_t> geom_ids;  // width * height

  int At(int u, int v) const { return geom_ids[static_cast<std::size_t>(v) * width + u]; }
};

// Depth as a colour picture for people: the turbo colour map from red (near)
// to blue (far), black where there is no surface. The range is
// [near_m, far_m]; when far_m <= near_m it is the range of the image's valid
// depths.
RgbImage ColorizeDepth(const DepthImage& depth, float near_m = 0.0f, float far_m = 0.0f);

// Writes the image as a PNG file (libpng, render/png.h). Throws RenderError when
// the image is empty or the file cannot be written.
void WritePng(const RgbImage& image, const std::filesystem::path& path);

}  // namespace roboflow::render
