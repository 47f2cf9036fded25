#pragma once

#include <string>
#include <string_view>

#include <opencv2/core/mat.hpp>

#include "roboflow/traceviz/overlay.h"

// Text and band helpers shared by the overlay and the contact sheet.
namespace roboflow::traceviz::internal {

inline constexpr int kFont = 0;  // cv::FONT_HERSHEY_SIMPLEX
inline constexpr int kTextThickness = 1;

// Hershey fonts draw printable ASCII only; anything else becomes '?', so a
// graph name in UTF-8 gives a stable, visible stand-in instead of gaps.
std::string PrintableAscii(std::string_view text);

// Height of one text line (ascent + descent + padding) at `scale`.
int LineHeight(double scale);
// Padding around text at `scale`, in pixels.
int TextPad(double scale);

// `text` (already printable) shortened with "..." until it is at most
// `max_width` pixels wide at `scale`.
std::string FitText(const std::string& text, double scale, int max_width);

// Draws one line of text with its top-left corner at (x, y).
void DrawTextLine(cv::Mat& rgb, const std::string& text, int x, int y, double scale, const Rgb& colour);

// Scales the pixels of `rect` to keep_256 / 256 of their value (integer
// arithmetic: the same on every machine).
void Darken(cv::Mat& rgb, const cv::Rect& rect, int keep_256);

inline cv::Scalar ToScalar(const Rgb& rgb) { return cv::Scalar(rgb[0], rgb[1], rgb[2]); }

}  // namespace roboflow::traceviz::internal
