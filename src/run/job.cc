// One job of `roboflow run`: check the request, load the inputs, simulate,
// judge, record (docs/procedures.md "A job").

#include "roboflow/run/job.h"

#include <chrono>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "roboflow/core/exit_codes.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/core/version.h"
#include "roboflow/interpreter/interpreter.h"
#include "roboflow/lang/parser.h"
#include "roboflow/procedures/goal.h"
#include "roboflow/procedures/sim_world.h"
#include "roboflow/procedures/trace_json.h"
#include "roboflow/run/inputs.h"
#include "roboflow/run/media.h"
#include "roboflow/world/compose.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

void WriteText(const fs::path& file, const std::string& text) {
  const fs::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", temporary.string()));
    out << text;
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", temporary.string()));
  }
  fs::rename(temporary, file);
}

record::RunStatus ToRecordStatus(interpreter::RunStatus status) {
  switch (status) {
    case interpreter::RunStatus::kOk:
      return record::RunStatus::kOk;
    case interpreter::RunStatus::kTimeout:
      return record::RunStatus::kTimeout;
    case interpreter::RunStatus::kSimError:
      return record::RunStatus::kSimError;
    case interpreter::RunStatus::kError:
      return record::RunStatus::kError;
  }
  return record::RunStatus::kError;
}

std::optional<scenario::ProgramResult> ToProgramResult(interpreter::RunResult result) {
  switch (result) {
    case interpreter::RunResult::kSuccess:
      return scenario::ProgramResult::kSuccess;
    case interpreter::RunResult::kFailure:
      return scenario::ProgramResult::kFailure;
    case interpreter::RunResult::kNone:
      return std::nullopt;
  }
  return std::nullopt;
}

record::Counts ToCounts(const std::map<std::string, int>& counts) {
  return record::Counts(counts.begin(), counts.end());
}

// What a job runs, loaded, checked and composed.
struct LoadedJob {
  lang::Program program;
  scenario::Scenario scenario;  // randomized with the job's seed
  procedures::ActionLibrary actions;
  std::optional<world::ComposedWorld> world;
};

class Job {
 public:
  explicit Job(const RunRequest& request) : request_(request) {
    record::RunRecord& r = report_.record;
    r.program = request.program.string();
    r.scenario = request.scenario.string();
    r.seed = request.seed;
    r.sweep = request.sweep;
    r.status = record::RunStatus::kError;
    r.transitions = 0;
    r.sim_time = 0.0;
    r.wall_time = 0.0;
    r.steps = 0;
    r.versions = record::Versions{core::RoboflowVersion(), core::MujocoVersion()};
    // Until the files are loaded, the job is what the request names.
    inputs_ = {{request.program}, {request.scenario}};
  }

  RunReport Run() {
    if (const std::optional<std::string> bad = CheckRequest()) return BadInput(*bad);
    std::string what;
    std::optional<LoadedJob> loaded = LoadInputs(what);
    if (!loaded) return BadInput(what);
    return Simulate(*loaded);
  }

 private:
  // --- 1. The request ------------------------------------------------------
  // What is wrong with the options, found before any file is read.
  std::optional<std::string> CheckRequest() {
    core::DiagnosticSink& sink = report_.diagnostics;
    if (request_.sweep.similarity && !(*request_.sweep.similarity > 0.0)) {
      sink.Error("run", fmt::format("must be a positive distance in m, not {}", *request_.sweep.similarity),
                 {"--similarity", 0, 0});
      return "bad --similarity";
    }
    for (scenario::SweepQuantity quantity : scenario::kSweepQuantities) {
      const std::optional<double>& value = request_.sweep[quantity];
      if (!value) continue;
      if (const std::optional<std::string> bad = scenario::CheckSweepValue(quantity, *value)) {
        const std::string option(record::SweepRunOption(quantity));
        sink.Error("run", fmt::format("{}, not {}", *bad, *value), {option, 0, 0});
        return "bad " + option;
      }
    }
    if (request_.sweep.sensor_noise && request_.sensor != perception::SensorModel::kKinect) {
      sink.Error("run",
                 fmt::format("scales the kinect sensor's noise; --sensor {} has none",
                             perception::ToString(request_.sensor)),
                 {"--sensor-noise", 0, 0});
      return "bad --sensor-noise";
    }
    if (!(request_.video_interval > 0.0) || !std::isfinite(request_.video_interval)) {
      sink.Error("run", fmt::format("must be a positive time in s, not {}", request_.video_interval),
                 {"--video-interval", 0, 0});
      return "bad --video-interval";
    }
    if ((request_.images || request_.video) && !request_.out) {
      sink.Error("run", "needs --out DIR to write into", {request_.images ? "--images" : "--video", 0, 0});
      return "nowhere to write images";
    }
    return std::nullopt;
  }

  // --- 2. The inputs -------------------------------------------------------
  // The program with its actions and the scenario, checked against each
  // other, randomized and composed; nullopt and `what` failed otherwise.
  std::optional<LoadedJob> LoadInputs(std::string& what) {
    core::DiagnosticSink& sink = report_.diagnostics;
    lang::LoadResult program = lang::LoadProgram(request_.program, ProgramLoadOptions());
    sink.Append(program.diagnostics);
    scenario::ScenarioLoadResult scenario = scenario::LoadScenario(request_.scenario);
    sink.Append(scenario.diagnostics);
    if (!program.program || !scenario.scenario) {
      what = !program.program ? "the program is not valid" : "the scenario is not valid";
      return std::nullopt;
    }
    inputs_ = record::InputsOf(*program.program, *scenario.scenario);
    CheckProgramAgainstScenario(*program.program, *scenario.scenario, sink);
    procedures::ActionLibrary actions = LoadProgramActions(*program.program, sink);
    if (sink.has_errors()) {
      what = "the program cannot run on this scenario";
      return std::nullopt;
    }
    LoadedJob job{std::move(*program.program),
                  scenario::ApplyRandomization(*scenario.scenario, request_.seed), std::move(actions),
                  std::nullopt};
    report_.record.scenario_seed = job.scenario.seed + request_.seed;
    report_.record.sensor = perception::ToString(request_.sensor);
    world::ComposeOptions compose;
    compose.friction_scale = request_.sweep.friction.value_or(1.0);
    compose.mass_scale = request_.sweep.mass.value_or(1.0);
    world::ComposeResult composed = world::ComposeWorld(job.scenario, compose);
    sink.Append(composed.diagnostics);
    if (!composed.world) {
      what = "the scenario's world cannot be built";
      return std::nullopt;
    }
    job.world = std::move(composed.world);
    return job;
  }

  // --- 3. The simulation ---------------------------------------------------
  RunReport Simulate(LoadedJob& job) {
    record::RunRecord& r = report_.record;
    std::optional<std::ofstream> trace;
    if (request_.out) {
      std::error_code error;
      fs::create_directories(*request_.out, error);
      trace.emplace(*request_.out / "trace.jsonl", std::ios::binary | std::ios::trunc);
      if (!*trace) {
        report_.diagnostics.Error("io", "cannot write trace.jsonl", {request_.out->string(), 0, 0});
        r.error = "cannot write trace.jsonl in " + request_.out->string();
        return Finish(core::kExitInternalError, "error: cannot write the trace");
      }
      r.trace = "trace.jsonl";
    }

    try {
      procedures::SimOptions options;
      options.similarity_override = request_.sweep.similarity;
      options.robot.sim_time_limit = job.scenario.limits.sim_time;
      options.robot.seed = job.scenario.seed + request_.seed;
      options.robot.sensor = request_.sensor;
      options.robot.sensor_noise_scale = request_.sweep.sensor_noise.value_or(1.0);
      options.main_graph = job.program.main_graph;
      procedures::SimWorld sim(*job.world, job.scenario, std::move(job.actions), options);
      std::optional<TraceMedia> media;
      if (request_.images || request_.video) {
        MediaOptions media_options;
        media_options.images = request_.images;
        media_options.video = request_.video;
        media_options.video_interval = request_.video_interval;
        media_options.program = job.program.name;
        media.emplace(sim, *request_.out, media_options);
        media->Start();
      }
      if (request_.video) media->AttachVideo();

      interpreter::RunOptions run_options;
      run_options.limits.max_transitions = job.scenario.limits.transitions;
      run_options.keep_trace = false;
      run_options.observer = [&](const interpreter::TraceRecord& record) {
        json line = interpreter::ToJson(record);
        json fired = sim.AfterTransition(record);
        if (!fired.empty()) line["events_after"] = fired;
        if (media && request_.images) line["images"] = media->Transition(record);
        if (trace) *trace << line.dump() << '\n';
      };
      const interpreter::Interpreter interpreter(job.program);
      interpreter::RunOutcome outcome = interpreter.Run(sim, run_options);
      if (media) media->Finish();
      if (outcome.status == interpreter::RunStatus::kOk && sim.pending_error()) {
        // An after_node event of the last transition could not be applied.
        outcome.status = sim.pending_error()->status;
        outcome.error = sim.pending_error()->message;
      }
      // Any mjData of the job counts: the simulation's, the IK's scratch
      // copies, the picture snapshots.
      if (const std::optional<std::string> overflow =
              BufferOverflowError(core::TakeMujocoWarnings(), *sim.model())) {
        outcome.error =
            outcome.status == interpreter::RunStatus::kOk ? *overflow : outcome.error + "; " + *overflow;
        outcome.status = interpreter::RunStatus::kSimError;
      }
      if (trace) trace->flush();

      const procedures::GoalReport goal = procedures::EvaluateGoal(*job.world, sim.data(), job.scenario);
      if (media && request_.images) r.images = "images/";
      if (media && request_.video && media->video_file()) r.video = *media->video_file();
      const int exit_code = Judge(job, outcome, goal, sim);
      return Finish(exit_code, Verdict(job.program, outcome, sim));
    } catch (const std::exception& error) {
      r.status = record::RunStatus::kError;
      r.error = std::string("internal error: ") + error.what();
      return Finish(core::kExitInternalError, fmt::format("error: internal error: {}", error.what()));
    }
  }

  // --- 4. The verdict ------------------------------------------------------
  // The record of how the run ended, against the goal and the scenario's
  // expectation; the exit code (docs/cli.md).
  int Judge(const LoadedJob& job, const interpreter::RunOutcome& outcome, const procedures::GoalReport& goal,
            const procedures::SimWorld& sim) {
    record::RunRecord& r = report_.record;
    const bool ok = outcome.status == interpreter::RunStatus::kOk;
    r.status = ToRecordStatus(outcome.status);
    r.result = ToProgramResult(outcome.result);
    r.goal = goal.has_goal
                 ? std::optional(goal.pass ? scenario::GoalResult::kPass : scenario::GoalResult::kFail)
                 : std::nullopt;
    if (const std::optional<scenario::Expectation>& expect = job.scenario.expect) {
      r.expected = ok && (!expect->program || r.result == expect->program) &&
                   (!expect->goal || r.goal == expect->goal);
    }
    r.transitions = outcome.transitions;
    r.sim_time = procedures::Round(sim.SimTime().value_or(0.0), 4);
    r.steps = sim.steps();
    r.edges = ToCounts(outcome.edges);
    r.outcomes = ToCounts(outcome.outcomes);
    r.error = ok ? std::nullopt : std::optional<std::string>(outcome.error);
    r.goal_checks = goal.ChecksJson();
    r.events = sim.event_log();
    if (outcome.status == interpreter::RunStatus::kTimeout ||
        outcome.status == interpreter::RunStatus::kSimError)
      return core::kExitCheckFailed;
    if (outcome.status == interpreter::RunStatus::kError) return core::kExitInternalError;
    return core::kExitOk;
  }

  std::string Verdict(const lang::Program& program, const interpreter::RunOutcome& outcome,
                      const procedures::SimWorld& sim) const {
    const record::RunRecord& r = report_.record;
    return fmt::format(
        "{}: status {}, program {}, goal {}, expected {} ({} "
        "transitions, {:.1f} s simulated)",
        program.name, record::RunStatusName(r.status), r.result ? record::ResultName(*r.result) : "none",
        r.goal ? record::GoalName(*r.goal) : "none", !r.expected ? "n/a" : (*r.expected ? "yes" : "NO"),
        outcome.transitions, sim.SimTime().value_or(0.0));
  }

  // --- The record ----------------------------------------------------------
  RunReport BadInput(const std::string& what) {
    report_.record.error = what + ":\n" + report_.diagnostics.FormatAll();
    return Finish(core::kExitBadInput, fmt::format("error: {} (see the diagnostics above)", what));
  }

  RunReport Finish(int exit_code, std::string verdict) {
    record::RunRecord& r = report_.record;
    report_.exit_code = exit_code;
    try {
      r.job = StandaloneJobId(request_, inputs_, fs::current_path());
    } catch (const std::exception& error) {
      // Without a working directory the files have no names to hash.
      report_.diagnostics.Warning("io", fmt::format("the job has no id: {}", error.what()), {"", 0, 0});
    }
    r.wall_time = procedures::Round(std::chrono::duration<double>(Clock::now() - wall_start_).count(), 3);
    report_.verdict = std::move(verdict);
    report_.result = record::ToJson(r);
    if (request_.out) {
      try {
        fs::create_directories(*request_.out);
        WriteText(*request_.out / "result.json", report_.result.dump(2) + "\n");
      } catch (const std::exception& error) {
        report_.diagnostics.Error("io", fmt::format("cannot write the result: {}", error.what()),
                                  {request_.out->string(), 0, 0});
        report_.exit_code = core::kExitInternalError;
      }
    }
    return std::move(report_);
  }

  const RunRequest& request_;
  const Clock::time_point wall_start_ = Clock::now();
  RunReport report_;
  record::JobInputs inputs_;
};

}  // namespace

std::string StandaloneJobId(const RunRequest& request, const record::JobInputs& inputs,
                            const fs::path& base) {
  record::JobIdInput input;
  input.program = record::JobFileName(request.program, base);
  input.scenario = record::JobFileName(request.scenario, base);
  input.seed = request.seed;
  input.sweep = request.sweep;
  if (request.sensor != perception::SensorModel::kKinect) input.sensor = perception::ToString(request.sensor);
  for (const std::vector<fs::path>* files : {&inputs.program_files, &inputs.scenario_files}) {
    for (const fs::path& file : *files) {
      // A file that cannot be read (bad input) counts as empty.
      input.AddFile(record::JobFileName(file, base), lang::ReadTextFile(file).text.value_or(""));
    }
  }
  return record::JobId(input);
}

std::optional<std::string> BufferOverflowError(const std::vector<std::string>& warnings,
                                               const mjModel& model) {
  std::string text;
  for (const std::string& warning : warnings) {
    if (warning.find("nconmax") == std::string::npos && warning.find("njmax") == std::string::npos) continue;
    if (!text.empty()) text += "; ";
    text += warning;
  }
  if (text.empty()) return std::nullopt;
  return fmt::format("MuJoCo's preallocated buffers overflowed (this world has nconmax {}, njmax {}): {}",
                     model.nconmax, model.njmax, text);
}

ordered_json WithoutWallClock(const ordered_json& result) {
  ordered_json copy = result;
  copy.erase("wall_time");
  return copy;
}

RunReport RunJob(const RunRequest& request) { return Job(request).Run(); }

}  // namespace roboflow::run
