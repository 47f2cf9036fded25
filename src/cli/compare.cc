// `roboflow compare BASELINE_DIR NEW_DIR [--json] [--all]`: regression diff
// of two batch output folders, matching jobs by (program, scenario, seed,
// sweep). Prints one row per job that changed (a table, or JSON with
// --json, on stdout) and a count line on stderr. Exit 1 when any job
// regressed (expected true -> false, status ok -> not ok, goal pass ->
// fail), 0 otherwise, 3 when a folder is not a batch output.

#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command.h"
#include "roboflow/batch/compare.h"
#include "roboflow/core/exit_codes.h"

namespace roboflow::cli {
namespace {

struct Options {
  std::string baseline;
  std::string current;
  bool json = false;
  bool all = false;
};

int Run(const Options& options) {
  std::string error;
  const std::optional<batch::Comparison> comparison =
      batch::CompareBatches(options.baseline, options.current, error);
  if (!comparison) {
    std::cerr << "roboflow compare: " << error << '\n';
    return core::kExitBadInput;
  }
  if (options.json) {
    // Folder names are bytes: ones in another encoding show as U+FFFD.
    std::cout << batch::ComparisonJson(*comparison)
                     .dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
              << '\n';
  } else {
    std::cout << batch::ComparisonTable(*comparison, options.all);
  }
  std::cerr << fmt::format(
      "compare: {} regressed, {} improved, {} changed, {} unchanged, {} added, {} removed\n",
      comparison->regressed, comparison->improved, comparison->changed, comparison->unchanged,
      comparison->added, comparison->removed);
  if (comparison->rates_regressed > 0 || comparison->rates_improved > 0) {
    std::cerr << fmt::format(
        "compare: {} success rates regressed, {} improved (95 % Wilson intervals apart)\n",
        comparison->rates_regressed, comparison->rates_improved);
  }
  return comparison->regressed > 0 || comparison->rates_regressed > 0 ? core::kExitCheckFailed
                                                                      : core::kExitOk;
}

}  // namespace

void AddCompareCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "compare", "Regression diff of two batch output folders; exit 1 if any job regressed");
  command->add_option("BASELINE_DIR", options->baseline, "the reference batch folder (e.g. results/baseline)")
      ->required();
  command->add_option("NEW_DIR", options->current, "the batch folder to check")->required();
  command->add_flag("--json", options->json, "print the comparison as JSON on stdout");
  command->add_flag("--all", options->all, "list unchanged jobs too");
  command->callback([options, &context] { context.exit_code = Run(*options); });
}

}  // namespace roboflow::cli
