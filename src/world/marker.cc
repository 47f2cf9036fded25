#include "roboflow/world/marker.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "roboflow/render/png.h"

namespace roboflow::world {
namespace {

cv::Ptr<cv::aruco::Dictionary> Dictionary() {
  return cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
}

}  // namespace

cv::Mat MarkerImage(int id, int pixels_per_cell) {
  if (id < 0 || id >= kMarkerIdCount) {
    throw std::invalid_argument(
        fmt::format("marker id {} is outside 0..{} of {}", id, kMarkerIdCount - 1, kMarkerDictionaryName));
  }
  if (pixels_per_cell < 1) throw std::invalid_argument("marker pixels per cell must be >= 1");
  cv::Mat marker;
  cv::aruco::drawMarker(Dictionary(), id, kMarkerCells * pixels_per_cell, marker, 1);
  const int margin = (kMarkerTextureCells - kMarkerCells) / 2 * pixels_per_cell;
  cv::Mat image;
  cv::copyMakeBorder(marker, image, margin, margin, margin, margin, cv::BORDER_CONSTANT, cv::Scalar(255));
  return image;
}

// Through libpng (render/png.h): cv::imencode's first call would initialise
// every OpenCV codec, GDAL's drivers among them, in each batch worker.
std::string EncodePng(const cv::Mat& image) {
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw std::runtime_error("PNG encoding needs an 8-bit gray or BGR image");
  }
  cv::Mat pixels = image.isContinuous() ? image : image.clone();
  if (pixels.channels() == 3) cv::cvtColor(image, pixels, cv::COLOR_BGR2RGB);
  return render::EncodePng(pixels.ptr<std::uint8_t>(), pixels.cols, pixels.rows, pixels.channels());
}

std::vector<int> DetectMarkerIds(const cv::Mat& image) {
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  } else {
    gray = image;
  }
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, Dictionary(), corners, ids);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace roboflow::world
