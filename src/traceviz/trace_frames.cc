#include "roboflow/traceviz/trace_frames.h"

#include <fmt/format.h>

#include "roboflow/render/render_error.h"

namespace roboflow::traceviz {
namespace {

std::string PathSafe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const bool keep =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    out.push_back(keep ? c : '-');
  }
  return out;
}

}  // namespace

FrameCaption CaptionFromTrace(std::string_view program, const interpreter::TraceRecord& record,
                              double sim_time, std::string_view camera) {
  FrameCaption caption;
  caption.program = std::string(program);
  caption.graph = record.graph;
  caption.node = record.node;
  caption.output = record.output.value_or("");
  caption.sim_time = sim_time;
  caption.step = record.step;
  caption.camera = std::string(camera);
  return caption;
}

std::string TraceImageFileName(int number, std::string_view graph, std::string_view node,
                               std::string_view camera) {
  if (number < 0) throw TraceImageError(fmt::format("trace image number must be >= 0, got {}", number));
  if (camera.empty()) throw TraceImageError("trace image file name needs a camera (\"head\", \"observer\")");
  return fmt::format("{:04d}_{}_{}_{}.png", number, PathSafe(graph), PathSafe(node), PathSafe(camera));
}

void WriteTracePng(const render::RgbImage& image, const std::filesystem::path& path) {
  CheckImage(image, "the trace image");
  try {
    render::WritePng(image, path);
  } catch (const render::RenderError& error) {
    throw TraceImageError(error.what());
  }
}

}  // namespace roboflow::traceviz
