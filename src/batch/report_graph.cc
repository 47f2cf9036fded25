// The program graph as inline SVG, each node tagged with its name.

#include <fmt/format.h>

#include "durable.h"
#include "report_parts.h"
#include "roboflow/authoring/dot.h"

namespace roboflow::batch::report {
namespace {

namespace fs = std::filesystem;

// Graphviz writes `<g id="nodeN" class="node">` then `<title>graph/node</title>`
// (the DOT id, XML-escaped): the replay page highlights a step's node by
// the title, so it goes on the group as data-node.
std::string TagNodes(std::string svg) {
  constexpr std::string_view kGroup = "class=\"node\"";
  for (size_t at = svg.find(kGroup); at != std::string::npos; at = svg.find(kGroup, at + 1)) {
    const size_t title = svg.find("<title>", at);
    const size_t close = svg.find("</title>", title);
    const size_t group_end = svg.find('>', at);
    if (title == std::string::npos || close == std::string::npos || group_end > title) continue;
    const std::string name = svg.substr(title + 7, close - title - 7);
    svg.insert(at + kGroup.size(), " data-node=\"" + name + "\"");
  }
  return svg;
}

// Graphviz sizes the root element in points ("518pt"), which HTML's <svg>
// (and tidy) do not take: CSS pixels instead, 4/3 of a point.
std::string PixelSize(std::string svg) {
  const size_t root_end = svg.find('>');
  for (const std::string attribute : {"width=\"", "height=\""}) {
    const size_t at = svg.find(attribute);
    if (at == std::string::npos || at > root_end) continue;
    const size_t value = at + attribute.size();
    const size_t end = svg.find('"', value);
    if (end == std::string::npos || end - value < 3 || svg.compare(end - 2, 2, "pt") != 0) continue;
    try {
      const double points = std::stod(svg.substr(value, end - 2 - value));
      svg.replace(value, end - value, fmt::format("{:.0f}", points * 4.0 / 3.0));
    } catch (const std::exception&) {
      // Not a number: leave it as Graphviz wrote it.
    }
  }
  return svg;
}

}  // namespace

std::string ProgramSvg(const lang::Program& program, const std::optional<std::map<std::string, int>>& counts,
                       const fs::path& scratch, std::string& error) {
  authoring::DotOptions options;
  options.edge_counts = counts;
  const std::string dot = authoring::ProgramToDot(program, options);
  const authoring::RenderStatus status = authoring::RenderDot(dot, scratch, authoring::DotFormat::kSvg);
  if (!status.ok()) {
    error = status.error;
    return "";
  }
  std::string svg;
  try {
    svg = durable::ReadFile(scratch);
  } catch (const std::exception& exception) {
    error = exception.what();
  }
  std::error_code ignored;
  fs::remove(scratch, ignored);
  // The element itself, without the XML prolog and DOCTYPE (which would
  // name an external DTD).
  const size_t start = svg.find("<svg");
  if (start == std::string::npos) {
    if (error.empty()) error = "Graphviz wrote no <svg> element";
    return "";
  }
  svg = svg.substr(start);
  // Comments carry Graphviz's version and the graph's title only.
  for (size_t open = svg.find("<!--"); open != std::string::npos; open = svg.find("<!--", open)) {
    const size_t close = svg.find("-->", open);
    if (close == std::string::npos) break;
    svg.erase(open, close + 3 - open);
  }
  return TagNodes(PixelSize(std::move(svg)));
}

}  // namespace roboflow::batch::report
