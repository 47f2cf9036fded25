#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace roboflow::cli {

// Where a subcommand reports the process exit code (core/exit_codes.h). A
// subcommand's callback runs after parsing; main() returns the code.
struct CommandContext {
  int exit_code = 0;
};

// Each subcommand lives in its own file and adds itself to the app. Its
// callback may throw core::InputError (exit 3) or anything else (exit 4);
// main() turns those into messages on stderr.
using AddCommand = void (*)(CLI::App& app, CommandContext& context);

void AddValidateCommand(CLI::App& app, CommandContext& context);  // validate.cc
void AddDotCommand(CLI::App& app, CommandContext& context);       // dot.cc
void AddSceneCommand(CLI::App& app, CommandContext& context);     // scene.cc
void AddDemoCommand(CLI::App& app, CommandContext& context);      // demo.cc
void AddRunCommand(CLI::App& app, CommandContext& context);       // run.cc
void AddBatchCommand(CLI::App& app, CommandContext& context);     // batch.cc
void AddMergeCommand(CLI::App& app, CommandContext& context);     // merge.cc
void AddCompareCommand(CLI::App& app, CommandContext& context);   // compare.cc
void AddReachCommand(CLI::App& app, CommandContext& context);     // reach.cc

// The whole `roboflow` command line (main.cc): what main() runs, and what a
// batch worker forked without exec runs with its `run ...` arguments.
int Main(int argc, char** argv);

}  // namespace roboflow::cli
