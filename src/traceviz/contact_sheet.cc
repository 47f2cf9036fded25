#include "roboflow/traceviz/contact_sheet.h"

#include <algorithm>
#include <cstdint>

#include <fmt/format.h>

#include "drawing.h"
#include "roboflow/render/png.h"
#include "roboflow/render/render_error.h"

namespace roboflow::traceviz {
namespace {

void CheckRange(const char* name, int value, int lo, int hi) {
  if (value < lo || value > hi) {
    throw TraceImageError(fmt::format("contact sheet {} must be {}..{}, got {}", name, lo, hi, value));
  }
}

double TileScale(const ContactSheetOptions& options) { return std::max(0.3, options.thumb_width / 800.0); }

int CellHeight(const ContactSheetOptions& options) {
  return options.thumb_height > 0 ? options.thumb_height : std::max(16, options.thumb_width * 3 / 4);
}

}  // namespace

render::RgbImage ResizeToFit(const render::RgbImage& image, int width, int height) {
  CheckImage(image, "the image to resize");
  if (width <= 0 || height <= 0) {
    throw TraceImageError(fmt::format("cannot resize to {}x{}: sides must be positive", width, height));
  }
  const long long w = image.width;
  const long long h = image.height;
  int out_w = width;
  int out_h = height;
  if (w * height <= h * width) {
    out_w = static_cast<int>(std::clamp<long long>((w * height + h / 2) / h, 1, width));
  } else {
    out_h = static_cast<int>(std::clamp<long long>((h * width + w / 2) / w, 1, height));
  }
  render::RgbImage out;
  out.width = out_w;
  out.height = out_h;
  out.pixels.resize(static_cast<std::size_t>(out_w) * out_h * 3);
  for (int y = 0; y < out_h; ++y) {
    const int v0 = static_cast<int>(y * h / out_h);
    const int v1 = std::max(v0 + 1, static_cast<int>((y + 1) * h / out_h));
    for (int x = 0; x < out_w; ++x) {
      const int u0 = static_cast<int>(x * w / out_w);
      const int u1 = std::max(u0 + 1, static_cast<int>((x + 1) * w / out_w));
      std::uint32_t sum[3] = {0, 0, 0};
      for (int v = v0; v < v1; ++v) {
        const std::uint8_t* row = &image.pixels[(static_cast<std::size_t>(v) * image.width + u0) * 3];
        for (int u = u0; u < u1; ++u, row += 3) {
          sum[0] += row[0];
          sum[1] += row[1];
          sum[2] += row[2];
        }
      }
      const std::uint32_t count = static_cast<std::uint32_t>((v1 - v0) * (u1 - u0));
      std::uint8_t* dst = &out.pixels[(static_cast<std::size_t>(y) * out_w + x) * 3];
      for (int c = 0; c < 3; ++c) dst[c] = static_cast<std::uint8_t>((sum[c] + count / 2) / count);
    }
  }
  return out;
}

ContactSheet::ContactSheet(const ContactSheetOptions& options) : options_(options) {
  CheckRange("columns", options.columns, 1, 64);
  CheckRange("thumb_width", options.thumb_width, 16, 2048);
  if (options.thumb_height != 0) CheckRange("thumb_height", options.thumb_height, 16, 2048);
  CheckRange("gap", options.gap, 0, 64);
  CheckRange("max_tiles", options.max_tiles, 1, 1024);
  CheckRange("max_side", options.max_side, 64, 32768);
  cell_width_ = options.thumb_width;
  cell_height_ = CellHeight(options);
  const render::ImageSize largest = SheetSize(options, options.max_tiles);
  if (largest.width > options.max_side || largest.height > options.max_side) {
    throw TraceImageError(fmt::format(
        "a contact sheet of {} thumbnails in {} columns would be {}x{} pixels, above max_side {}; use fewer "
        "max_tiles, more columns or smaller thumbnails",
        options.max_tiles, options.columns, largest.width, largest.height, options.max_side));
  }
}

int ContactSheet::TileCaptionHeight(const ContactSheetOptions& options) {
  const double scale = TileScale(options);
  return 2 * internal::LineHeight(scale) + internal::TextPad(scale) / 2;
}

render::ImageSize ContactSheet::SheetSize(const ContactSheetOptions& options, int tiles) {
  if (tiles <= 0) return {0, 0};
  const int columns = std::min(options.columns, tiles);
  const int rows = (tiles + options.columns - 1) / options.columns;
  const int cell_h = CellHeight(options) + TileCaptionHeight(options);
  return {columns * options.thumb_width + (columns + 1) * options.gap,
          rows * cell_h + (rows + 1) * options.gap};
}

void ContactSheet::Add(const render::RgbImage& frame, const FrameCaption& caption) {
  CheckImage(frame, fmt::format("contact sheet frame {}", added_).c_str());
  const int index = added_++;
  if (index % stride_ != 0) return;
  const render::RgbImage thumb = ResizeToFit(frame, cell_width_, cell_height_);
  tiles_.push_back({index, thumb.width, thumb.height,
                    render::EncodePng(thumb.pixels.data(), thumb.width, thumb.height, 3), caption});
  while (static_cast<int>(tiles_.size()) > options_.max_tiles) {
    stride_ *= 2;
    std::erase_if(tiles_, [&](const Tile& tile) { return tile.index % stride_ != 0; });
  }
}

render::RgbImage ContactSheet::Compose() const {
  if (tiles_.empty()) {
    throw TraceImageError("the contact sheet has no frames; add at least one before composing it");
  }
  const render::ImageSize size = SheetSize(options_, tiles());
  render::RgbImage sheet;
  sheet.width = size.width;
  sheet.height = size.height;
  sheet.pixels.resize(static_cast<std::size_t>(size.width) * size.height * 3);
  for (std::size_t i = 0; i < sheet.pixels.size(); i += 3) {
    std::copy(options_.background_rgb.begin(), options_.background_rgb.end(), sheet.pixels.begin() + i);
  }
  cv::Mat canvas = sheet.AsMat();
  const double scale = TileScale(options_);
  const int line_h = internal::LineHeight(scale);
  const int caption_h = TileCaptionHeight(options_);
  for (std::size_t i = 0; i < tiles_.size(); ++i) {
    const Tile& tile = tiles_[i];
    const int column = static_cast<int>(i) % options_.columns;
    const int row = static_cast<int>(i) / options_.columns;
    const int x = options_.gap + column * (cell_width_ + options_.gap);
    const int y = options_.gap + row * (cell_height_ + caption_h + options_.gap);
    render::RgbImage thumb;
    thumb.width = tile.width;
    thumb.height = tile.height;
    thumb.pixels = render::DecodePngRgb(tile.thumb_png).rgb;
    const int dx = (cell_width_ - thumb.width) / 2;
    const int dy = (cell_height_ - thumb.height) / 2;
    thumb.AsMat().copyTo(canvas(cv::Rect(x + dx, y + dy, thumb.width, thumb.height)));
    const FrameCaption& c = tile.caption;
    const std::string first =
        internal::PrintableAscii(fmt::format("{:04d} {}/{}", tile.index, c.graph, c.node));
    std::string second = fmt::format("{}  t = {:.2f} s", c.output.empty() ? "-" : c.output, c.sim_time);
    if (!c.camera.empty()) second += fmt::format("  [{}]", c.camera);
    second = internal::PrintableAscii(second);
    const int text_y = y + cell_height_;
    internal::DrawTextLine(canvas, internal::FitText(first, scale, cell_width_), x, text_y, scale,
                           options_.caption_text_rgb);
    internal::DrawTextLine(canvas, internal::FitText(second, scale, cell_width_), x, text_y + line_h, scale,
                           options_.caption_text_rgb);
  }
  return sheet;
}

void ContactSheet::WritePng(const std::filesystem::path& path) const {
  const render::RgbImage sheet = Compose();
  try {
    render::WritePng(sheet, path);
  } catch (const render::RenderError& error) {
    throw TraceImageError(fmt::format("cannot write contact sheet: {}", error.what()));
  }
}

}  // namespace roboflow::traceviz
