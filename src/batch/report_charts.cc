// The report's charts as inline SVG: rates with their intervals, rate
// against a sweep's threshold, histograms. Plain shapes and text only.

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "report_parts.h"
#include "roboflow/batch/report.h"

namespace roboflow::batch::report {
namespace {

constexpr std::string_view kFont = "font-family=\"sans-serif\" font-size=\"12\"";
constexpr std::string_view kBarColour = "#4a7bb7";
constexpr std::string_view kIntervalColour = "#1d2b3a";

std::string Shorten(const std::string& text, size_t most) {
  if (text.size() <= most) return text;
  return "\u2026" + text.substr(text.size() - (most - 1));
}

std::string Open(int width, int height, std::string_view title) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 "
      "{0} "
      "{1}\" role=\"img\" aria-label=\"{2}\"><title>{2}</title>\n"
      "<text x=\"4\" y=\"16\" {3} font-weight=\"bold\">{2}</text>\n",
      width, height, HtmlEscape(title), kFont);
}

std::string Percent(double fraction) { return fmt::format("{:.0f} %", 100.0 * fraction); }

// A horizontal interval with end ticks, from x0 to x1 at height y.
std::string Whisker(double x0, double x1, double y, double tick) {
  return fmt::format(
      "<path d=\"M{0:.1f} {2:.1f}H{1:.1f}M{0:.1f} {3:.1f}V{4:.1f}M{1:.1f} {3:.1f}V{4:.1f}\" stroke=\"{5}\" "
      "stroke-width=\"1.5\" fill=\"none\"/>",
      x0, x1, y, y - tick, y + tick, kIntervalColour);
}

}  // namespace

std::string RateBarsSvg(const std::vector<RateBar>& bars, std::string_view title) {
  constexpr int kLabel = 300, kPlot = 320, kRow = 22, kTop = 40;
  const int width = kLabel + kPlot + 120;
  const int height = kTop + kRow * static_cast<int>(bars.size()) + 24;
  std::string svg = Open(width, height, title);
  // The 0, 50 and 100 % lines.
  for (int tenth : {0, 5, 10}) {
    const double x = kLabel + kPlot * tenth / 10.0;
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#bbb\"/>"
        "<text x=\"{0:.1f}\" y=\"{3}\" {4} text-anchor=\"middle\">{5}</text>\n",
        x, kTop - 6, height - 20, kTop - 10, kFont, Percent(tenth / 10.0));
  }
  for (size_t i = 0; i < bars.size(); ++i) {
    const RateBar& bar = bars[i];
    const double y = kTop + kRow * static_cast<double>(i);
    svg += fmt::format("<g><title>{}: {}</title>", HtmlEscape(bar.label), HtmlEscape(RateText(bar.rate)));
    svg += fmt::format("<text x=\"{}\" y=\"{:.1f}\" {} text-anchor=\"end\">{}</text>", kLabel - 8, y + 15,
                       kFont, HtmlEscape(Shorten(bar.label, 44)));
    if (bar.rate.trials > 0) {
      svg += fmt::format("<rect x=\"{}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{}\" fill=\"{}\"/>", kLabel,
                         y + 4, kPlot * bar.rate.rate(), kRow - 8, kBarColour);
      svg += Whisker(kLabel + kPlot * bar.rate.low, kLabel + kPlot * bar.rate.high, y + kRow / 2.0, 5);
    }
    svg += fmt::format("<text x=\"{}\" y=\"{:.1f}\" {}>{}</text></g>\n", kLabel + kPlot + 8, y + 15, kFont,
                       bar.rate.trials == 0 ? std::string("no runs")
                                            : fmt::format("{}/{}", bar.rate.successes, bar.rate.trials));
  }
  svg += fmt::format("<text x=\"{}\" y=\"{}\" {}>bar: rate; line: 95 % Wilson interval</text>\n", kLabel,
                     height - 4, kFont);
  return svg + "</svg>";
}

std::string SweepChartSvg(const std::vector<SweepPoint>& points, std::string_view title,
                          std::string_view axis) {
  constexpr int kLeft = 56, kTop = 36, kPlotW = 420, kPlotH = 200;
  const int width = kLeft + kPlotW + 30, height = kTop + kPlotH + 48;
  std::string svg = Open(width, height, title);
  if (points.empty()) return svg + "</svg>";
  double low = points.front().value, high = points.front().value;
  for (const SweepPoint& point : points) {
    low = std::min(low, point.value);
    high = std::max(high, point.value);
  }
  const double span = high > low ? high - low : 1.0;
  auto x_of = [&](double value) {
    return points.size() == 1 ? kLeft + kPlotW / 2.0 : kLeft + kPlotW * (value - low) / span;
  };
  auto y_of = [&](double fraction) { return kTop + kPlotH * (1.0 - fraction); };
  for (int tenth : {0, 5, 10}) {
    svg += fmt::format(
        "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#bbb\"/>"
        "<text x=\"{3}\" y=\"{4:.1f}\" {5} text-anchor=\"end\">{6}</text>\n",
        kLeft, y_of(tenth / 10.0), kLeft + kPlotW, kLeft - 6, y_of(tenth / 10.0) + 4, kFont,
        Percent(tenth / 10.0));
  }
  std::string line;
  for (const SweepPoint& point : points) {
    const double x = x_of(point.value);
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\" {} text-anchor=\"middle\">{}</text>\n", x,
                       kTop + kPlotH + 18, kFont, HtmlEscape(record::FormatNumber(point.value)));
    if (point.rate.trials == 0) continue;
    line += fmt::format("{}{:.1f} {:.1f}", line.empty() ? "M" : "L", x, y_of(point.rate.rate()));
    svg += fmt::format(
        "<g><title>{} {}: {}</title><path d=\"M{:.1f} {:.1f}V{:.1f}\" stroke=\"{}\" stroke-width=\"1.5\"/>"
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"/></g>\n",
        HtmlEscape(axis), HtmlEscape(record::FormatNumber(point.value)), HtmlEscape(RateText(point.rate)), x,
        y_of(point.rate.low), y_of(point.rate.high), kIntervalColour, x, y_of(point.rate.rate()), kBarColour);
  }
  if (!line.empty())
    svg +=
        fmt::format("<path d=\"{}\" stroke=\"{}\" stroke-width=\"1.5\" fill=\"none\"/>\n", line, kBarColour);
  svg += fmt::format(
      "<text x=\"{}\" y=\"{}\" {} text-anchor=\"middle\">{} (bars: 95 % Wilson interval)</text>\n",
      kLeft + kPlotW / 2, height - 6, kFont, HtmlEscape(axis));
  return svg + "</svg>";
}

std::string HistogramSvg(const std::vector<double>& values, std::string_view title, std::string_view unit) {
  constexpr int kLeft = 44, kTop = 36, kPlotW = 420, kPlotH = 140;
  const int width = kLeft + kPlotW + 30, height = kTop + kPlotH + 44;
  std::string svg = Open(width, height, title);
  if (values.empty()) {
    return svg + fmt::format("<text x=\"{}\" y=\"{}\" {}>no values</text></svg>", kLeft, kTop + 20, kFont);
  }
  const auto [min_it, max_it] = std::minmax_element(values.begin(), values.end());
  const double low = *min_it, high = *max_it;
  const int bins =
      high > low
          ? std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(values.size())))), 1, 30)
          : 1;
  const double width_of_bin = high > low ? (high - low) / bins : 1.0;
  std::vector<int> counts(static_cast<size_t>(bins), 0);
  for (double value : values) {
    const int bin = std::clamp(static_cast<int>((value - low) / width_of_bin), 0, bins - 1);
    ++counts[static_cast<size_t>(bin)];
  }
  const int most = *std::max_element(counts.begin(), counts.end());
  const double bar = static_cast<double>(kPlotW) / bins;
  for (int b = 0; b < bins; ++b) {
    const int count = counts[static_cast<size_t>(b)];
    const double h = kPlotH * static_cast<double>(count) / most;
    const double from = low + width_of_bin * b;
    svg += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"><title>{}\u2013{} "
        "{}: {} "
        "jobs</title></rect>\n",
        kLeft + bar * b + 1, kTop + kPlotH - h, std::max(bar - 2, 1.0), h, kBarColour,
        fmt::format("{:.3g}", from), fmt::format("{:.3g}", high > low ? from + width_of_bin : high),
        HtmlEscape(unit), count);
  }
  svg += fmt::format(
      "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#555\"/>"
      "<text x=\"{0}\" y=\"{3}\" {4}>{5:.3g} {6}</text>"
      "<text x=\"{2}\" y=\"{3}\" {4} text-anchor=\"end\">{7:.3g} {6}</text>"
      "<text x=\"{8}\" y=\"{9}\" {4} text-anchor=\"end\">{10}</text>"
      "<text x=\"{0}\" y=\"{11}\" {4}>{12} jobs; tallest bar {10}</text>\n",
      kLeft, kTop + kPlotH, kLeft + kPlotW, kTop + kPlotH + 16, kFont, low, HtmlEscape(unit), high, kLeft - 4,
      kTop + 10, most, height - 4, values.size());
  return svg + "</svg>";
}

}  // namespace roboflow::batch::report
