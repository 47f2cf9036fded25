// `roboflow run PROGRAM SCENARIO [--seed N] [--out DIR] [--images] [--video]
// [--similarity M]`: one job (procedures/job.h). Diagnostics and messages go
// to stderr, the one-line verdict to stdout. Exit 0 when the job's status is
// ok (whatever the program's result), 1 for timeout / sim_error, 3 for bad
// input, 4 for an internal error (cli.md).
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "command.h"
#include "roboflow/procedures/job.h"

namespace roboflow::cli {
namespace {

struct Options {
  std::string program;
  std::string scenario;
  std::uint64_t seed = 0;
  std::string out;
  bool images = false;
  bool video = false;
  std::optional<double> similarity;
};

// The batch runner's tests make workers fail on purpose (docs/batch.md):
// ROBOFLOW_TEST_FAULT=crash aborts once the job has started, =hang never
// finishes. Never set outside those tests.
void InjectTestFault() {
  const char* fault = std::getenv("ROBOFLOW_TEST_FAULT");
  if (fault == nullptr) return;
  const std::string kind = fault;
  if (kind == "crash") std::abort();
  if (kind == "hang") {
    for (;;) pause();
  }
}

int Run(const Options& options) {
  procedures::RunRequest request;
  request.program = options.program;
  request.scenario = options.scenario;
  request.seed = options.seed;
  request.similarity = options.similarity;
  if (!options.out.empty()) request.out = options.out;
  request.images = options.images;
  request.video = options.video;
  InjectTestFault();
  const procedures::RunReport report = procedures::RunJob(request);
  std::cerr << report.diagnostics.FormatAll();
  if (report.exit_code != 0 && report.result.contains("error") && report.result["error"].is_string() &&
      report.diagnostics.diagnostics().empty()) {
    std::cerr << "roboflow run: " << report.result["error"].get<std::string>() << '\n';
  }
  std::cout << report.verdict << '\n';
  return report.exit_code;
}

}  // namespace

void AddRunCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("run", "Run one program on one scenario (one job) and judge it");
  command->add_option("PROGRAM", options->program, "the *.flow.yaml program")->required();
  command->add_option("SCENARIO", options->scenario, "the *.scenario.yaml scenario")->required();
  command->add_option("--seed", options->seed, "job seed, added to the scenario's seed (default 0)");
  command->add_option("--out", options->out, "folder for result.json, trace.jsonl, images/ and video.mp4");
  command->add_flag("--images", options->images,
                    "write observer and head camera PNGs per transition (needs --out)");
  command->add_flag("--video", options->video, "write an observer video, video.mp4 (needs --out)");
  command->add_option("--similarity", options->similarity,
                      "override every manipulate node's landmark-match threshold, m (a sweep value)");
  command->callback([options, &context] { context.exit_code = Run(*options); });
}

}  // namespace roboflow::cli
