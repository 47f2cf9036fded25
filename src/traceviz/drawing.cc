#include "drawing.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace roboflow::traceviz::internal {

std::string PrintableAscii(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    out.push_back(byte >= 32 && byte <= 126 ? c : '?');
  }
  return out;
}

int TextPad(double scale) { return std::max(2, static_cast<int>(scale * 8.0 + 0.5)); }

int LineHeight(double scale) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize("Ag|", kFont, scale, kTextThickness, &baseline);
  return size.height + baseline + TextPad(scale);
}

std::string FitText(const std::string& text, double scale, int max_width) {
  int baseline = 0;
  if (cv::getTextSize(text, kFont, scale, kTextThickness, &baseline).width <= max_width) return text;
  // Drop characters from the end until "<prefix>..." fits; the start (program,
  // graph) is what tells frames apart.
  for (std::size_t keep = text.size(); keep-- > 0;) {
    std::string shortened = text.substr(0, keep) + "...";
    if (cv::getTextSize(shortened, kFont, scale, kTextThickness, &baseline).width <= max_width) {
      return shortened;
    }
  }
  return "";
}

void DrawTextLine(cv::Mat& rgb, const std::string& text, int x, int y, double scale, const Rgb& colour) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize("Ag|", kFont, scale, kTextThickness, &baseline);
  cv::putText(rgb, text, cv::Point(x, y + size.height), kFont, scale, ToScalar(colour), kTextThickness,
              cv::LINE_AA);
}

void Darken(cv::Mat& rgb, const cv::Rect& rect, int keep_256) {
  const cv::Rect clipped = rect & cv::Rect(0, 0, rgb.cols, rgb.rows);
  const int keep = std::clamp(keep_256, 0, 256);
  for (int v = clipped.y; v < clipped.y + clipped.height; ++v) {
    std::uint8_t* row = rgb.ptr<std::uint8_t>(v);
    for (int i = clipped.x * 3; i < (clipped.x + clipped.width) * 3; ++i) {
      row[i] = static_cast<std::uint8_t>((row[i] * keep) >> 8);
    }
  }
}

}  // namespace roboflow::traceviz::internal
