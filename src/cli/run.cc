// `roboflow run PROGRAM SCENARIO [--seed N] [-o|--out DIR] [--images] [--video]
// [--video-interval S] [--similarity M] [--friction-scale X] [--mass-scale X] [--sensor-noise X]
// [--sensor kinect|ideal]`: one job (run/job.h). Diagnostics and
// messages go to stderr (so does the verdict of a run that did not simulate: an error), the one-line
// verdict of a simulated run to stdout. Exit 0 when the job's status is ok (whatever the
// program's result), 1 for timeout / sim_error, 3 for bad input, 4 for an internal error (cli.md).
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "command.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/run/job.h"

namespace roboflow::cli {
namespace {

struct Options {
  std::string program;
  std::string scenario;
  std::uint64_t seed = 0;
  std::string out;
  bool images = false;
  bool video = false;
  double video_interval = 0.5;
  scenario::SweepPoint sweep;
  std::string sensor = "kinect";
};

// The fault contract shared with the batch runner's tests (docs/batch.md):
// ROBOFLOW_TEST_FAULT=KIND[@PATTERN][,KIND[@PATTERN]...] with KIND crash
// (abort once the job has started), hang (never finish), exit (exit 4
// without a result) or oom (allocate until the allocator refuses; only under
// an address-space limit such as batch --memory-limit, else exit 4); with
// @PATTERN only for jobs whose
// "<scenario path>#<seed>" contains PATTERN. Never set outside those tests.
// The `oom` fault: 64 MiB blocks, never touched (an address-space limit
// counts them all the same), until new fails and ExitOnOutOfMemory ends
// the process. Without such a limit it would only eat the machine.
void AllocateUntilRefused() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) {
    std::fputs("roboflow run: the oom test fault needs an address-space limit (batch --memory-limit)\n",
               stderr);
    std::_Exit(core::kExitInternalError);
  }
  std::vector<std::unique_ptr<char[]>> blocks;
  for (;;) blocks.emplace_back(new char[std::size_t{64} << 20]);
}

void InjectTestFault(const Options& options) {
  const char* faults = std::getenv("ROBOFLOW_TEST_FAULT");
  if (faults == nullptr) return;
  const std::string job = options.scenario + "#" + std::to_string(options.seed);
  std::string_view rest = faults;
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    std::string_view kind = item;
    if (const size_t at = item.find('@'); at != std::string_view::npos) {
      kind = item.substr(0, at);
      if (job.find(item.substr(at + 1)) == std::string::npos) continue;
    }
    if (kind == "crash") std::abort();
    if (kind == "exit") std::_Exit(4);
    if (kind == "hang") {
      for (;;) pause();
    }
    if (kind == "oom") AllocateUntilRefused();
  }
}

int Run(const Options& options) {
  run::RunRequest request;
  request.program = options.program;
  request.scenario = options.scenario;
  request.seed = options.seed;
  request.sweep = options.sweep;
  request.sensor = *perception::ParseSensorModel(options.sensor);  // checked by the option's validator
  if (!options.out.empty()) request.out = options.out;
  request.images = options.images;
  request.video = options.video;
  request.video_interval = options.video_interval;
  InjectTestFault(options);
  const run::RunReport report = run::RunJob(request);
  std::cerr << report.diagnostics.FormatAll();
  if (report.exit_code != 0 && report.result.contains("error") && report.result["error"].is_string() &&
      report.diagnostics.diagnostics().empty()) {
    std::cerr << "roboflow run: " << report.result["error"].get<std::string>() << '\n';
  }
  // A run that never simulated ends with an error message ("error: ..."),
  // which belongs on stderr like every command's errors; stdout carries only
  // the verdict of a simulated run, whatever its status.
  (report.verdict.starts_with("error:") ? std::cerr : std::cout) << report.verdict << '\n';
  return report.exit_code;
}

}  // namespace

void AddRunCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("run", "Run one program on one scenario (one job) and judge it");
  command->add_option("PROGRAM", options->program, "the *.flow.yaml program")->required();
  command->add_option("SCENARIO", options->scenario, "the *.scenario.yaml scenario")->required();
  command->add_option("--seed", options->seed, "job seed, added to the scenario's seed (default 0)");
  command->add_option("-o,--out", options->out, "folder for result.json, trace.jsonl, images/ and video.mp4");
  command->add_flag("--images", options->images,
                    "write observer and head camera PNGs per transition (needs --out)");
  command->add_flag("--video", options->video, "write an observer video, video.mp4 (needs --out)");
  command
      ->add_option("--video-interval", options->video_interval,
                   "simulated seconds between video frames (default 0.5: 2 frames per simulated second)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            double value = 0.0;
            if (!CLI::detail::lexical_cast(text, value) || !(value > 0.0) || !std::isfinite(value))
              return "must be a positive time in s, not " + text;
            return std::string();
          },
          "S > 0"));
  // The sweep values (docs/batch.md "Sweeps"); RunJob checks them, so that a
  // bad one is a located bad-input error with a result.json like any other.
  command->add_option("--similarity", options->sweep.similarity,
                      "override every manipulate node's landmark-match threshold, m (a sweep value)");
  command->add_option("--friction-scale", options->sweep.friction,
                      "scale every object's friction coefficients (not furniture's or the robot's), >= 0 "
                      "(a sweep value)");
  command->add_option("--mass-scale", options->sweep.mass,
                      "scale every object's mass (not furniture's or the robot's), > 0 (a sweep value)");
  command->add_option("--sensor-noise", options->sweep.sensor_noise,
                      "scale the Kinect noise model's magnitudes: 0 none, 1 the model (default), 2 twice "
                      "(a sweep value; needs --sensor kinect)");
  command
      ->add_option("--sensor", options->sensor,
                   "what the head camera's frames go through before perception: kinect (the Kinect v1 "
                   "noise model, default) or ideal (the renderer's exact depth and colour)")
      ->check(CLI::Validator(
          [](const std::string& text) {
            if (perception::ParseSensorModel(text)) return std::string();
            return "must be kinect or ideal, not " + text;
          },
          "kinect|ideal"));
  command->callback([options, &context] { context.exit_code = Run(*options); });
}

}  // namespace roboflow::cli
