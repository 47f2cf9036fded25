// `roboflow merge DIR... -o DIR`: combines the output folders of a suite's
// shards (deduplicated by job id) into one, with its summary.csv and
// report.html, and lists the suite's jobs that no input recorded. Exit 0 when
// none is missing, 1 when some are, 2 for a bad command line, 3 when an input
// is not a batch folder, 4 for an internal error.

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.h"
#include "roboflow/batch/merge.h"
#include "roboflow/core/exit_codes.h"

namespace roboflow::cli {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::vector<std::string> inputs;
  std::string out;
};

int Run(const Options& options) {
  std::vector<fs::path> inputs(options.inputs.begin(), options.inputs.end());
  const batch::MergeSummary summary = batch::MergeBatches(inputs, options.out);
  for (const std::string& warning : summary.warnings)
    std::cerr << "roboflow merge: warning: " << warning << '\n';
  if (!summary.error.empty()) {
    std::cerr << "roboflow merge: " << summary.error << '\n';
    return summary.exit_code;
  }
  for (const batch::Job& job : summary.missing) {
    std::cerr << fmt::format("missing: {} {} on {} seed {}{}\n", job.id, job.program, job.scenario, job.seed,
                             job.sweep.empty() ? "" : " " + scenario::SweepPointText(job.sweep));
  }
  std::cerr << fmt::format(
      "merge: {} jobs, {} recorded, {} missing, {} duplicate records dropped; results in {}\n", summary.jobs,
      summary.records, summary.missing.size(), summary.duplicates, options.out);
  return summary.exit_code;
}

}  // namespace

void AddMergeCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("merge", "Combine the output folders of a suite's shards");
  command->add_option("DIR", options->inputs, "batch output folders (e.g. of --shard 1/3, 2/3, 3/3)")
      ->required();
  command->add_option("-o,--out", options->out, "the merged folder (not one of the inputs)")->required();
  command->callback([options, &context] { context.exit_code = Run(*options); });
}

}  // namespace roboflow::cli
