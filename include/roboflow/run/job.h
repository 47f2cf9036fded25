#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>

#include "roboflow/core/diagnostics.h"
#include "roboflow/perception/sensor_noise.h"
#include "roboflow/record/job_id.h"
#include "roboflow/record/run_record.h"

// One job of `roboflow run` (docs/cli.md, docs/procedures.md "A job"): a
// program on a scenario's world with a seed, its result record
// (record::RunRecord) and trace. The batch runner runs each job in a worker
// process through the same command.
namespace roboflow::run {

struct RunRequest {
  std::filesystem::path program;
  std::filesystem::path scenario;
  std::uint64_t seed = 0;  // added to the scenario's seed
  // A sweep's values (docs/batch.md "Sweeps"): similarity overrides every
  // manipulate node's threshold (--similarity); friction and mass scale the
  // objects' (--friction-scale, --mass-scale; world::ComposeOptions);
  // sensor_noise the Kinect model's magnitudes (--sensor-noise, needs the
  // kinect sensor).
  scenario::SweepPoint sweep;
  perception::SensorModel sensor = perception::SensorModel::kKinect;  // `--sensor`
  std::optional<std::filesystem::path> out;  // result.json, trace.jsonl, images/ go here
  bool images = false;                       // observer and head camera PNGs per transition (needs out)
  bool video = false;                        // an observer video, video.mp4 (needs out)
  double video_interval = 0.5;               // s of simulated time between video frames (> 0)
};

struct RunReport {
  // docs/cli.md: 0 when the job's status is ok (whatever the program's
  // result), 1 when it ended as timeout or sim_error, 3 for bad input, 4 for
  // an internal error.
  int exit_code = 0;
  record::RunRecord record;
  // record::ToJson(record): what result.json holds.
  nlohmann::ordered_json result;
  core::DiagnosticSink diagnostics;  // bad input, warnings
  std::string verdict;               // the one line `roboflow run` prints
};

// Runs the job and writes its files when `out` is set. Never throws: every
// way a job ends is in the report (and in result.json, also for bad input).
// Its steps: check the request, load the inputs, simulate, judge.
RunReport RunJob(const RunRequest& request);

// MuJoCo drops the contacts or constraint rows beyond the buffers the
// composer sized for the scene (nconmax, njmax: world/compose.cc) and only
// warns, once per mjData. The warnings among `warnings` (core's record of
// MuJoCo's) that say so, as the error of a sim_error run; nullopt when none:
// a run whose physics lost contacts is not the scene's, never a quiet ok.
std::optional<std::string> BufferOverflowError(const std::vector<std::string>& warnings,
                                               const mjModel& model);

// The result record's fields apart from wall_time: what a rerun must repeat
// bit for bit (the determinism test compares these).
nlohmann::ordered_json WithoutWallClock(const nlohmann::ordered_json& result);

// The id of a standalone run (record::JobId over record::JobInputs, names
// relative to `base`; RunJob uses the working directory): run from a suite's
// folder with the suite's relative paths, a job gets the id the batch gives
// it.
std::string StandaloneJobId(const RunRequest& request, const record::JobInputs& inputs,
                            const std::filesystem::path& base);

}  // namespace roboflow::run
