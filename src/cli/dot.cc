// `roboflow dot PROGRAM [-o OUT] [--edges RESULT.json]`: draws the program's
// graphs in Graphviz DOT on stdout, or into OUT (.dot/.gv text, .svg/.png
// rendered with libgvc). --edges colours the edges by how often a run took
// them. Exit 3 for a bad program or edges file, 2 for a bad command line
// (an OUT of unknown type or that cannot be written), 4 if Graphviz fails.

#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "roboflow/authoring/dot.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/lang/parser.h"

namespace roboflow::cli {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::string program;
  std::string out;
  std::string edges;
};

// Edge counts from a result record (its "edges" member) or from a plain
// object of "graph/node.output": count; an error message otherwise.
std::optional<std::map<std::string, int>> ReadEdgeCounts(const fs::path& file, std::string& error) {
  const lang::FileText text = lang::ReadTextFile(file);
  if (!text.text) {
    error = fmt::format("{}: cannot read file: {}", file.string(), text.error);
    return std::nullopt;
  }
  const nlohmann::json json = nlohmann::json::parse(*text.text, nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_object()) {
    error = fmt::format("{}: not a JSON object", file.string());
    return std::nullopt;
  }
  const nlohmann::json& edges = json.contains("edges") ? json["edges"] : json;
  if (!edges.is_object()) {
    error = fmt::format("{}: \"edges\" must be an object of \"graph/node.output\": count", file.string());
    return std::nullopt;
  }
  std::map<std::string, int> counts;
  for (const auto& [key, value] : edges.items()) {
    if (!value.is_number_integer() || value.get<long long>() < 0 ||
        value.get<long long>() > std::numeric_limits<int>::max()) {
      error = fmt::format("{}: the count of edge '{}' must be a whole number >= 0", file.string(), key);
      return std::nullopt;
    }
    counts[key] = value.get<int>();
  }
  return counts;
}

int Run(const Options& options) {
  std::optional<authoring::DotFormat> format;
  if (!options.out.empty()) {
    format = authoring::DotFormatOf(options.out);
    if (!format) {
      std::cerr << fmt::format("roboflow dot: cannot tell the format of '{}': use .dot, .gv, .svg or .png\n",
                               options.out);
      return core::kExitBadCommandLine;
    }
  }
  authoring::DotOptions dot_options;
  if (!options.edges.empty()) {
    std::string error;
    dot_options.edge_counts = ReadEdgeCounts(options.edges, error);
    if (!dot_options.edge_counts) {
      std::cerr << error << '\n';
      return core::kExitBadInput;
    }
  }

  const lang::LoadResult loaded = lang::LoadProgram(options.program);
  std::cerr << loaded.diagnostics.FormatAll();
  if (!loaded.program) return core::kExitBadInput;

  const std::string dot = authoring::ProgramToDot(*loaded.program, dot_options);
  if (!format) {
    std::cout << dot;
    return core::kExitOk;
  }
  const fs::path out = options.out;
  const fs::path folder = out.parent_path();
  if (!folder.empty() && !fs::is_directory(folder)) {
    std::cerr << fmt::format("roboflow dot: cannot write '{}': no folder {}\n", options.out, folder.string());
    return core::kExitBadCommandLine;
  }
  const authoring::RenderStatus status = authoring::RenderDot(dot, out, *format);
  if (!status.ok()) {
    std::cerr << "roboflow dot: " << status.error << '\n';
    return *format == authoring::DotFormat::kDot ? core::kExitBadCommandLine : core::kExitInternalError;
  }
  return core::kExitOk;
}

}  // namespace

void AddDotCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("dot", "Draw a program's graphs in Graphviz DOT (or render SVG/PNG)");
  command->add_option("PROGRAM", options->program, "the *.flow.yaml program")->required();
  // -o/--out like every command that writes files; --output, its first
  // spelling, stays so that existing command lines keep working.
  command->add_option("-o,--out,--output", options->out,
                      "write to OUT instead of stdout: .dot/.gv text, .svg or .png rendered by Graphviz");
  command->add_option("--edges", options->edges,
                      "colour edges by coverage: a result.json (its \"edges\") or a JSON object of "
                      "\"graph/node.output\": count; edges never taken are dashed grey");
  command->callback([options, &context] { context.exit_code = Run(*options); });
}

}  // namespace roboflow::cli
