#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "roboflow/core/diagnostics.h"
#include "roboflow/lang/parser.h"
#include "roboflow/lang/program.h"
#include "roboflow/procedures/sim_world.h"
#include "roboflow/scenario/scenario.h"

// One job of `roboflow run` (cli.md): a program on a scenario's world with a
// seed, its result record (scenarios.md §4) and trace. The batch runner runs
// each job in a worker process through the same command.
namespace roboflow::procedures {

// lang::LoadOptions whose action checker is the full action-file check
// (actions::CheckActionFile), so that rule `action` covers an action's
// contents, not only its first key.
lang::LoadOptions ProgramLoadOptions();

// Every action the program's manipulate nodes name, loaded and checked
// (diagnostics of the action files, rule `action`).
ActionLibrary LoadProgramActions(const lang::Program& program, core::DiagnosticSink& sink);

// Checks that a program can run on a scenario: every navigate location is
// one of the scenario's, every after_node event names a node of the program.
// Rule `run`, located at the offending program node or scenario event.
void CheckProgramAgainstScenario(const lang::Program& program, const scenario::Scenario& scenario,
                                 core::DiagnosticSink& sink);

struct RunRequest {
  std::filesystem::path program;
  std::filesystem::path scenario;
  std::uint64_t seed = 0;            // added to the scenario's seed
  std::optional<double> similarity;  // overrides every manipulate node's threshold
  perception::SensorModel sensor = perception::SensorModel::kKinect;  // `--sensor`
  std::optional<std::filesystem::path> out;  // result.json, trace.jsonl, images/ go here
  bool images = false;                       // observer and head camera PNGs per transition (needs out)
  bool video = false;                        // an observer video, video.mp4 (needs out)
  double video_interval = 0.5;               // s of simulated time between video frames (> 0)
};

struct RunReport {
  // cli.md: 0 when the job's status is ok (whatever the program's result), 1
  // when it ended as timeout or sim_error, 3 for bad input, 4 for an internal
  // error.
  int exit_code = 0;
  // The result record, fields in the order of scenarios.md §4 followed by
  // extras (goal_checks, events, scenario_seed, images).
  nlohmann::ordered_json result;
  core::DiagnosticSink diagnostics;  // bad input, warnings
  std::string verdict;               // the one line `roboflow run` prints
};

// Runs the job and writes its files when `out` is set. Never throws: every
// way a job ends is in the report (and in result.json, also for bad input).
RunReport RunJob(const RunRequest& request);

// The result record's fields apart from wall_time: what a rerun must repeat
// bit for bit (the determinism test compares these).
nlohmann::ordered_json WithoutWallClock(const nlohmann::ordered_json& result);

}  // namespace roboflow::procedures
