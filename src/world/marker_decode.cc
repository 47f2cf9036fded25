// DecodeImage (world/marker.h) lives in a library of its own,
// roboflow_world_image_io, which only tests link: it needs OpenCV's
// imgcodecs, whose ~140 shared libraries (GDAL, GDCM, ...) the roboflow
// binary no longer loads (docs/batch.md "Lean workers").

#include <opencv2/imgcodecs.hpp>

#include "roboflow/world/marker.h"

namespace roboflow::world {

cv::Mat DecodeImage(const std::string& bytes) {
  const std::vector<unsigned char> buffer(bytes.begin(), bytes.end());
  if (buffer.empty()) return {};
  return cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
}

}  // namespace roboflow::world
