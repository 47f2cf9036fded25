#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "roboflow/lang/program.h"

namespace roboflow::authoring {

struct DotOptions {
  // Edge coverage by "graph/node.output" (interpreter::RunOutcome::edges, or
  // a batch's sums). When set, every procedure edge is labelled with its
  // count; taken edges are drawn blue, wider the more often they were taken;
  // edges never taken (absent or 0) are dashed grey.
  std::optional<std::map<std::string, int>> edge_counts;
};

// The program in Graphviz DOT. Each graph is a cluster; each procedure a
// rounded box with its name, kind and parameters (call boxes drawn double);
// the start terminal a dark circle, success terminals green double circles,
// failure terminals red double octagons; every output a labelled edge; each
// call linked to its callee's start by a dashed orange "calls" edge.
std::string ProgramToDot(const lang::Program& program, const DotOptions& options = {});

enum class DotFormat { kDot, kSvg, kPng };

// The format named by a file's extension (.dot/.gv, .svg, .png), if any.
std::optional<DotFormat> DotFormatOf(const std::filesystem::path& file);

struct RenderStatus {
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }
};

// Lays `dot` out with Graphviz's dot engine and writes it to `file` as SVG
// or PNG through libgvc; kDot writes the text itself. Graphviz's messages
// come back in `error` instead of on stderr. One Graphviz context serves the
// whole process and renders take turns, so any number of renders, from any
// thread, is safe (dot.cc says why that matters with Graphviz 2.42).
RenderStatus RenderDot(std::string_view dot, const std::filesystem::path& file, DotFormat format);

}  // namespace roboflow::authoring
