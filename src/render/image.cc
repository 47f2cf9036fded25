#include "roboflow/render/image.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "roboflow/render/png.h"
#include "roboflow/render/render_error.h"

namespace roboflow::render {

std::array<std::uint8_t, 3> RgbImage::At(int u, int v) const {
  const std::size_t index = (static_cast<std::size_t>(v) * width + u) * 3;
  return {pixels[index], pixels[index + 1], pixels[index + 2]};
}

cv::Mat RgbImage::AsMat() { return cv::Mat(height, width, CV_8UC3, pixels.data()); }

// cv::Mat has no read-only view; the const_cast is confined to a view the
// caller promises not to write (documented in the header).
cv::Mat RgbImage::AsMat() const {
  return cv::Mat(height, width, CV_8UC3, const_cast<std::uint8_t*>(pixels.data()));
}

cv::Mat DepthImage::AsMat() { return cv::Mat(height, width, CV_32FC1, metres.data()); }

cv::Mat DepthImage::AsMat() const {
  return cv::Mat(height, width, CV_32FC1, const_cast<float*>(metres.data()));
}

RgbImage ColorizeDepth(const DepthImage& depth, float near_m, float far_m) {
  if (far_m <= near_m) {
    near_m = std::numeric_limits<float>::max();
    far_m = std::numeric_limits<float>::lowest();
    for (float z : depth.metres) {
      if (z == DepthImage::kNoSurface) continue;
      near_m = std::min(near_m, z);
      far_m = std::max(far_m, z);
    }
  }
  const float span = far_m > near_m ? far_m - near_m : 1.0f;
  // 255 = near, so the map's warm end is close to the camera.
  cv::Mat levels(depth.height, depth.width, CV_8UC1);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float z = depth.At(u, v);
      const float t = std::clamp((far_m - z) / span, 0.0f, 1.0f);
      levels.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(std::lround(t * 255.0f));
    }
  }
  cv::Mat bgr;
  cv::applyColorMap(levels, bgr, cv::COLORMAP_TURBO);
  RgbImage image;
  image.width = depth.width;
  image.height = depth.height;
  image.pixels.resize(static_cast<std::size_t>(depth.width) * depth.height * 3);
  cv::Mat rgb = image.AsMat();
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      if (!depth.HasSurface(u, v)) rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(0, 0, 0);
    }
  }
  return image;
}

void WritePng(const RgbImage& image, const std::filesystem::path& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw RenderError(
        fmt::format("cannot write {}: the image is empty or its pixel buffer ({} bytes) "
                    "does not match {}x{} RGB",
                    path.string(), image.pixels.size(), image.width, image.height));
  }
  if (path.extension() != ".png") {
    throw RenderError(fmt::format("cannot write {}: the file name must end in .png", path.string()));
  }
  std::string bytes;
  try {
    bytes = EncodePng(image.pixels.data(), image.width, image.height, 3);
  } catch (const std::runtime_error& error) {
    throw RenderError(fmt::format("cannot write {}: {}", path.string(), error.what()));
  }
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (file) file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (file) file.close();
  if (!file) throw RenderError(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
}

}  // namespace roboflow::render
