#include "roboflow/traceviz/overlay.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "drawing.h"

namespace roboflow::traceviz {
namespace {

// Edges are clipped this far in front of the optical centre: nearer points
// project arbitrarily far out of the picture.
constexpr double kNearClip_m = 1e-3;
// cv::line's fixed-point fraction bits: sub-pixel end points, so an edge lies
// where CameraView::Project puts it, not up to half a pixel off.
constexpr int kShiftBits = 4;
constexpr double kShiftScale = 1 << kShiftBits;

double CaptionScale(int image_height, const OverlayStyle& style) {
  if (style.caption_font_scale > 0.0) return style.caption_font_scale;
  return std::max(0.35, image_height / 800.0);
}

double LabelScale(int image_height, const OverlayStyle& style) {
  if (style.label_font_scale > 0.0) return style.label_font_scale;
  return 0.8 * CaptionScale(image_height, style);
}

// Liang-Barsky: clips segment a-b to the rectangle [lo, hi]; false when
// nothing of it is inside.
bool ClipSegment(Eigen::Vector2d& a, Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                 const Eigen::Vector2d& hi) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double p[2] = {-d[axis], d[axis]};
    const double q[2] = {a[axis] - lo[axis], hi[axis] - a[axis]};
    for (int k = 0; k < 2; ++k) {
      if (p[k] == 0.0) {
        if (q[k] < 0.0) return false;
        continue;
      }
      const double t = q[k] / p[k];
      if (p[k] < 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
    }
  }
  if (t0 > t1) return false;
  const Eigen::Vector2d a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

cv::Point FixedPoint(const Eigen::Vector2d& p) {
  return cv::Point(static_cast<int>(std::lround(p.x() * kShiftScale)),
                   static_cast<int>(std::lround(p.y() * kShiftScale)));
}

// One box's wireframe; returns the image-space bounds of what was drawn.
std::optional<cv::Rect> DrawWireframe(cv::Mat& rgb, const render::CameraView& camera, const OverlayBox& box,
                                      const Rgb& colour, int thickness) {
  const Eigen::Isometry3d X_OW = camera.X_WO().inverse();
  const Eigen::Vector2d lo(-2.0 * thickness, -2.0 * thickness);
  const Eigen::Vector2d hi(rgb.cols - 1 + 2.0 * thickness, rgb.rows - 1 + 2.0 * thickness);
  double u_min = rgb.cols, v_min = rgb.rows, u_max = -1.0, v_max = -1.0;
  for (int i = 0; i < 8; ++i) {
    for (const int bit : {1, 2, 4}) {
      if ((i & bit) != 0) continue;
      Eigen::Vector3d p0_W = box.corners_W[static_cast<std::size_t>(i)];
      Eigen::Vector3d p1_W = box.corners_W[static_cast<std::size_t>(i | bit)];
      const double z0 = (X_OW * p0_W).z();
      const double z1 = (X_OW * p1_W).z();
      if (z0 < kNearClip_m && z1 < kNearClip_m) continue;
      if (z0 < kNearClip_m) p0_W = p0_W + (kNearClip_m - z0) / (z1 - z0) * (p1_W - p0_W);
      if (z1 < kNearClip_m) p1_W = p1_W + (kNearClip_m - z1) / (z0 - z1) * (p0_W - p1_W);
      const auto uv0 = camera.Project(p0_W);
      const auto uv1 = camera.Project(p1_W);
      if (!uv0 || !uv1) continue;
      Eigen::Vector2d a = uv0->head<2>();
      Eigen::Vector2d b = uv1->head<2>();
      if (!a.allFinite() || !b.allFinite() || !ClipSegment(a, b, lo, hi)) continue;
      cv::line(rgb, FixedPoint(a), FixedPoint(b), internal::ToScalar(colour), thickness, cv::LINE_8,
               kShiftBits);
      u_min = std::min({u_min, a.x(), b.x()});
      v_min = std::min({v_min, a.y(), b.y()});
      u_max = std::max({u_max, a.x(), b.x()});
      v_max = std::max({v_max, a.y(), b.y()});
    }
  }
  if (u_max < 0.0) return std::nullopt;
  const int u0 = std::clamp(static_cast<int>(std::floor(u_min)), 0, rgb.cols - 1);
  const int v0 = std::clamp(static_cast<int>(std::floor(v_min)), 0, rgb.rows - 1);
  const int u1 = std::clamp(static_cast<int>(std::ceil(u_max)), 0, rgb.cols - 1);
  const int v1 = std::clamp(static_cast<int>(std::ceil(v_max)), 0, rgb.rows - 1);
  return cv::Rect(cv::Point(u0, v0), cv::Point(u1 + 1, v1 + 1));
}

// The label on a tag of the box's colour just above the box (below it when
// there is no room), kept inside the picture.
void DrawLabel(cv::Mat& rgb, const std::string& label, const cv::Rect& bounds, const Rgb& colour,
               double scale) {
  const int pad = std::max(1, internal::TextPad(scale) / 2);
  const std::string text = internal::FitText(internal::PrintableAscii(label), scale, rgb.cols - 2 * pad);
  if (text.empty()) return;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, internal::kFont, scale, internal::kTextThickness, &baseline);
  const int tag_w = size.width + 2 * pad;
  const int tag_h = size.height + baseline + 2 * pad;
  int x = bounds.x;
  int y = bounds.y - tag_h - 1;
  if (y < 0) y = bounds.y + bounds.height + 1;
  x = std::clamp(x, 0, std::max(0, rgb.cols - tag_w));
  y = std::clamp(y, 0, std::max(0, rgb.rows - tag_h));
  cv::rectangle(rgb, cv::Rect(x, y, tag_w, tag_h), internal::ToScalar(colour), cv::FILLED, cv::LINE_8);
  internal::DrawTextLine(rgb, text, x + pad, y + pad, scale, {0, 0, 0});
}

}  // namespace

void CheckImage(const render::RgbImage& image, const char* what) {
  if (image.width <= 0 || image.height <= 0) {
    throw TraceImageError(fmt::format("{} is empty ({}x{} pixels); render it before drawing on it", what,
                                      image.width, image.height));
  }
  const std::size_t expected = static_cast<std::size_t>(image.width) * image.height * 3;
  if (image.pixels.size() != expected) {
    throw TraceImageError(fmt::format("{} claims {}x{} pixels but holds {} bytes instead of {} (3 per pixel)",
                                      what, image.width, image.height, image.pixels.size(), expected));
  }
}

std::array<std::string, 2> CaptionLines(const FrameCaption& caption) {
  std::string first = caption.program;
  if (!first.empty()) first += "  ";
  first += caption.graph + "/" + caption.node;
  std::string second;
  if (caption.step > 0) second = fmt::format("step {}  ", caption.step);
  second += fmt::format("output: {}  t = {:.2f} s", caption.output.empty() ? "-" : caption.output,
                        caption.sim_time);
  if (!caption.camera.empty()) second += fmt::format("  [{}]", caption.camera);
  return {internal::PrintableAscii(first), internal::PrintableAscii(second)};
}

OverlayBox OverlayBox::FromPose(const Eigen::Isometry3d& X_WBox, const Eigen::Vector3d& size,
                                std::string label, bool matched) {
  OverlayBox box;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p_Box(((i & 1) ? 0.5 : -0.5) * size.x(), ((i & 2) ? 0.5 : -0.5) * size.y(),
                                ((i & 4) ? 0.5 : -0.5) * size.z());
    box.corners_W[static_cast<std::size_t>(i)] = X_WBox * p_Box;
  }
  box.label = std::move(label);
  box.matched = matched;
  return box;
}

int CaptionBandHeight(int image_height, const OverlayStyle& style) {
  const double scale = CaptionScale(image_height, style);
  return 2 * internal::LineHeight(scale) + internal::TextPad(scale);
}

render::RgbImage DrawCaption(const render::RgbImage& image, const FrameCaption& caption,
                             const OverlayStyle& style) {
  CheckImage(image, "the image to caption");
  render::RgbImage out = image;
  cv::Mat rgb = out.AsMat();
  const double scale = CaptionScale(image.height, style);
  const int pad = internal::TextPad(scale);
  const int line_h = internal::LineHeight(scale);
  const int band_h = std::min(image.height, CaptionBandHeight(image.height, style));
  const int band_top = image.height - band_h;
  internal::Darken(rgb, cv::Rect(0, band_top, image.width, band_h), style.band_keep_256);
  const auto lines = CaptionLines(caption);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string text = internal::FitText(lines[i], scale, image.width - 2 * pad);
    internal::DrawTextLine(rgb, text, pad, band_top + pad + static_cast<int>(i) * line_h, scale,
                           style.caption_text_rgb);
  }
  return out;
}

void DrawBoxes(render::RgbImage& image, const render::CameraView& camera, std::span<const OverlayBox> boxes,
               const OverlayStyle& style) {
  CheckImage(image, "the image to draw boxes on");
  if (camera.intrinsics.width != image.width || camera.intrinsics.height != image.height) {
    throw TraceImageError(fmt::format(
        "the camera view is {}x{} but the image is {}x{}; pass the CameraView the image was rendered with",
        camera.intrinsics.width, camera.intrinsics.height, image.width, image.height));
  }
  if (style.box_thickness < 1 || style.box_thickness > 64) {
    throw TraceImageError(fmt::format("box thickness must be 1..64 pixels, got {}", style.box_thickness));
  }
  cv::Mat rgb = image.AsMat();
  const double label_scale = LabelScale(image.height, style);
  for (const bool matched_pass : {false, true}) {
    for (const OverlayBox& box : boxes) {
      if (box.matched != matched_pass) continue;
      const Rgb& colour = box.matched ? style.matched_rgb : style.unmatched_rgb;
      const auto bounds = DrawWireframe(rgb, camera, box, colour, style.box_thickness);
      if (bounds && !box.label.empty()) DrawLabel(rgb, box.label, *bounds, colour, label_scale);
    }
  }
}

render::RgbImage DrawObserverOverlay(const render::RgbImage& image, const FrameCaption& caption,
                                     const OverlayStyle& style) {
  return DrawCaption(image, caption, style);
}

render::RgbImage DrawHeadOverlay(const render::RgbImage& image, const render::CameraView& camera,
                                 std::span<const OverlayBox> boxes, const FrameCaption& caption,
                                 const OverlayStyle& style) {
  CheckImage(image, "the head-camera image");
  render::RgbImage out = image;
  DrawBoxes(out, camera, boxes, style);
  return DrawCaption(out, caption, style);
}

}  // namespace roboflow::traceviz
