#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "roboflow/interpreter/trace.h"
#include "roboflow/render/image.h"
#include "roboflow/traceviz/overlay.h"

// Glue between the interpreter's trace and trace images: captions from trace
// records and the file names of a run folder's images/ (docs/trace_images.md).
namespace roboflow::traceviz {

// The caption of a picture taken during `record`'s transition at `sim_time`
// (usually record.sim_end, or sim_start for a picture taken before the
// procedure ran), from `camera` ("head", "observer").
FrameCaption CaptionFromTrace(std::string_view program, const interpreter::TraceRecord& record,
                              double sim_time, std::string_view camera);

// "NNNN_<graph>_<node>_<camera>.png" with NNNN the 0-based image number,
// zero-padded to 4 digits (more when needed). Characters other than ASCII
// letters, digits, '-' and '_' in graph, node and camera become '-', so a
// qualified graph name ("lib.pick/grasp") stays one path component. Throws
// TraceImageError for a negative number or an empty camera.
std::string TraceImageFileName(int number, std::string_view graph, std::string_view node,
                               std::string_view camera);

// render::WritePng with its errors as TraceImageError.
void WriteTracePng(const render::RgbImage& image, const std::filesystem::path& path);

}  // namespace roboflow::traceviz
