// Thumbnails of trace images for the report: small JPEGs, embedded.

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "report_parts.h"
#include "roboflow/batch/report.h"

namespace roboflow::batch::report {

std::optional<std::string> ThumbnailDataUri(const std::filesystem::path& image, int size) {
  const cv::Mat full = cv::imread(image.string(), cv::IMREAD_COLOR);
  if (full.empty() || size <= 0) return std::nullopt;
  const double scale = std::min(1.0, static_cast<double>(size) / std::max(full.cols, full.rows));
  cv::Mat small;
  cv::resize(full, small, cv::Size(), scale, scale, cv::INTER_AREA);
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".jpg", small, bytes, {cv::IMWRITE_JPEG_QUALITY, 70})) return std::nullopt;
  return "data:image/jpeg;base64," +
         Base64(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace roboflow::batch::report
