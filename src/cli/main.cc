#include <algorithm>
#include <array>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "command.h"
#include "roboflow/core/diagnostics.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/core/version.h"

namespace {

// The subcommands in the order `roboflow --help` lists them, one line each so
// that adding a command is a one-line change.
// clang-format off
constexpr roboflow::cli::AddCommand kCommands[] = {
    roboflow::cli::AddValidateCommand,
    roboflow::cli::AddDotCommand,
    roboflow::cli::AddSceneCommand,
    roboflow::cli::AddDemoCommand,
    roboflow::cli::AddRunCommand,
    roboflow::cli::AddBatchCommand,
    roboflow::cli::AddMergeCommand,
    roboflow::cli::AddCompareCommand,
    roboflow::cli::AddReachCommand,
};
// clang-format on

// The subcommand names, sorted, for the message about an unknown one.
std::string CommandNames(CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands({})) names.push_back(command->get_name());
  std::sort(names.begin(), names.end());
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// The word the user meant as a command, when it names none: the first
// argument left over from a parse that found no subcommand. CLI11 alone
// reports "A subcommand is required" without naming it.
std::optional<std::string> UnknownCommand(CLI::App& app) {
  if (!app.get_subcommands().empty()) return std::nullopt;
  for (const std::string& word : app.remaining()) {
    if (!word.starts_with('-')) return word;
  }
  return std::nullopt;
}

}  // namespace

int roboflow::cli::Main(int argc, char** argv) {
  using namespace roboflow;
  core::InstallMujocoHandlers();
  core::ExitOnOutOfMemory();

  CLI::App app{"RoboFlow Sim: run RoboFlow programs on a simulated PR2 in MuJoCo", "roboflow"};
  app.set_version_flag("--version",
                       "roboflow " + core::RoboflowVersion() + " (MuJoCo " + core::MujocoVersion() + ")");
  app.require_subcommand(1);
  cli::CommandContext context;
  for (cli::AddCommand add : kCommands) add(app, context);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (const std::optional<std::string> word = UnknownCommand(app)) {
      std::cerr << "roboflow: unknown command '" << *word << "' (commands: " << CommandNames(app) << ")\n";
      return core::kExitBadCommandLine;
    }
    // --help and --version arrive here with exit code 0.
    const int code = app.exit(error);
    return code == 0 ? core::kExitOk : core::kExitBadCommandLine;
  } catch (const core::InputError& error) {
    std::cerr << error.what() << '\n';
    return core::kExitBadInput;
  } catch (const std::exception& error) {
    std::cerr << "roboflow: internal error: " << error.what() << '\n';
    return core::kExitInternalError;
  }
  return context.exit_code;
}

int main(int argc, char** argv) { return roboflow::cli::Main(argc, argv); }
