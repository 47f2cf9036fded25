#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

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

// A scenario file loaded, randomized for the job seed `seed` and composed,
// for the commands that look at its world (scene, reach). nullopt when it
// is not valid: its diagnostics are on stderr then, and the command exits
// kExitBadInput. Warnings are printed too.
struct ComposedScenario {
  scenario::Scenario scenario;  // randomized
  world::ComposedWorld world;
};
std::optional<ComposedScenario> LoadAndCompose(const std::string& file, std::uint64_t seed);  // scene.cc

// `--size WxH` for a picture: sets *width and *height; anything but two
// integers of at least `min_width` x `min_height` is a bad command line.
CLI::Option* AddImageSizeOption(CLI::App* command, int* width, int* height, int min_width, int min_height,
                                const std::string& help);  // scene.cc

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
