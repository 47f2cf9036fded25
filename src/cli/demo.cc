// `roboflow demo DEMO [-o DIR]`: records a demonstration into action files
// and the default program (run/demo_recorder.h). Exit 0 when recorded,
// 3 for a bad demonstration (or one the robot cannot carry out), 4 for an
// internal error.
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command.h"
#include "roboflow/run/demo_recorder.h"

namespace roboflow::cli {
namespace {

struct Options {
  std::string demo;
  std::string out;
  bool images = false;
};

int Run(const Options& options) {
  run::DemoRequest request;
  request.demo = options.demo;
  if (!options.out.empty()) request.out = options.out;
  request.images = options.images;
  const run::DemoReport report = run::RecordDemo(request);
  std::cerr << report.diagnostics.FormatAll();
  if (report.exit_code != 0) return report.exit_code;
  // Which landmark each pose was stored against and why (the warnings
  // above are the poses stored against something else than they name).
  for (const std::string& line : report.storage) std::cerr << line << '\n';
  for (const auto& file : report.written) std::cerr << "wrote " << file.string() << '\n';
  if (report.trace) {
    std::cerr << "wrote " << report.trace->string() << " and "
              << (report.trace->parent_path() / "images").string() << "/\n";
  }
  std::cout << fmt::format("recorded {} action{} and {} ({:.1f} s simulated)\n", report.actions.size(),
                           report.actions.size() == 1 ? "" : "s", report.program_file.string(),
                           report.sim_time);
  return 0;
}

}  // namespace

void AddDemoCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("demo", "Record a demonstration: writes action files and the default program");
  command->add_option("DEMO", options->demo, "the *.demo.yaml demonstration")->required();
  // -o/--out like every command that writes files; --output, its first
  // spelling, stays so that existing command lines keep working.
  command->add_option("-o,--out,--output", options->out,
                      "folder for the program and its actions/ (default: the demonstration's folder)");
  command->add_flag(
      "--images", options->images,
      "also write trace.jsonl and the pictures of `run --images` (images/) into the out folder");
  command->callback([options, &context] { context.exit_code = Run(*options); });
}

}  // namespace roboflow::cli
