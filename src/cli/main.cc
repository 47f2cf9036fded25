#include <array>
#include <exception>
#include <iostream>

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
};
// clang-format on

}  // namespace

int main(int argc, char** argv) {
  using namespace roboflow;
  core::InstallMujocoHandlers();

  CLI::App app{"RoboFlow Sim: run RoboFlow programs on a simulated PR2 in MuJoCo", "roboflow"};
  app.set_version_flag("--version",
                       "roboflow " + core::RoboflowVersion() + " (MuJoCo " + core::MujocoVersion() + ")");
  app.require_subcommand(1);
  cli::CommandContext context;
  for (cli::AddCommand add : kCommands) add(app, context);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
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
