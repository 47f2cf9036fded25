// One job of `roboflow run`: load, check, compose, run, judge, record.

#include "roboflow/procedures/job.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "roboflow/actions/action.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/core/version.h"
#include "roboflow/interpreter/interpreter.h"
#include "roboflow/procedures/goal.h"
#include "roboflow/procedures/media.h"
#include "roboflow/world/compose.h"

namespace roboflow::procedures {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

std::optional<std::string> ReadFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// FNV-1a over the job's inputs: a stable id for a standalone run (the batch
// sets its own job ids).
std::string JobId(const RunRequest& request) {
  std::uint64_t hash = 1469598103934665603ull;
  auto mix = [&hash](std::string_view text) {
    for (unsigned char c : text) {
      hash ^= c;
      hash *= 1099511628211ull;
    }
    hash ^= 0xff;
    hash *= 1099511628211ull;
  };
  mix(ReadFile(request.program).value_or(""));
  mix(ReadFile(request.scenario).value_or(""));
  mix(std::to_string(request.seed));
  mix(request.similarity ? fmt::format("{}", *request.similarity) : "");
  // Only a non-default sensor enters the id, so that the ids of Kinect runs
  // stay what they were before there was a choice.
  if (request.sensor != perception::SensorModel::kKinect) mix(perception::ToString(request.sensor));
  return fmt::format("{:08x}", static_cast<std::uint32_t>(hash ^ (hash >> 32)));
}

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

}  // namespace

lang::LoadOptions ProgramLoadOptions() {
  lang::LoadOptions options;
  options.check_action = actions::CheckActionFile;
  return options;
}

ActionLibrary LoadProgramActions(const lang::Program& program, core::DiagnosticSink& sink) {
  ActionLibrary library;
  std::set<fs::path> failed;
  for (const lang::Graph& graph : program.graphs) {
    for (const lang::Node& node : graph.nodes) {
      if (node.kind != lang::NodeKind::kManipulate) continue;
      const auto& params = std::get<lang::ManipulateParams>(node.params);
      if (library.count(params.action_file) > 0 || failed.count(params.action_file) > 0) continue;
      actions::ActionLoadResult loaded = actions::LoadAction(params.action_file);
      for (const core::Diagnostic& d : loaded.diagnostics.diagnostics()) {
        if (d.severity == core::Severity::kError) sink.Add(d);
      }
      if (loaded.action) {
        library.emplace(params.action_file, std::move(*loaded.action));
      } else {
        failed.insert(params.action_file);
        sink.Error("action",
                   fmt::format("manipulate node '{}/{}' names action '{}', whose file {} is not valid",
                               graph.name, node.name, params.action, params.action_file.string()),
                   node.param_location);
      }
    }
  }
  return library;
}

void CheckProgramAgainstScenario(const lang::Program& program, const scenario::Scenario& scenario,
                                 core::DiagnosticSink& sink) {
  std::string locations;
  for (const scenario::Location& location : scenario.locations) {
    locations += (locations.empty() ? "" : ", ") + location.name;
  }
  for (const lang::Graph& graph : program.graphs) {
    for (const lang::Node& node : graph.nodes) {
      if (node.kind != lang::NodeKind::kNavigate) continue;
      const auto& params = std::get<lang::NavigateParams>(node.params);
      if (!params.location || scenario::FindLocation(scenario, *params.location) != nullptr) continue;
      sink.Error(
          "run",
          fmt::format("navigate node '{}/{}' goes to location '{}', which scenario '{}' ({}) does not have "
                      "(its locations: {})",
                      graph.name, node.name, *params.location, scenario.name, scenario.file.string(),
                      locations.empty() ? "none" : locations),
          node.param_location);
    }
  }
  for (const scenario::Event& event : scenario.events) {
    const auto* after = std::get_if<scenario::AfterNode>(&event.trigger);
    if (after == nullptr) continue;
    std::string graph_name = program.main_graph;
    std::string node_name = after->node;
    if (const size_t slash = after->node.find('/'); slash != std::string::npos) {
      graph_name = after->node.substr(0, slash);
      node_name = after->node.substr(slash + 1);
    }
    const lang::Graph* graph = program.FindGraph(graph_name);
    if (graph == nullptr || graph->FindNode(node_name) == nullptr) {
      sink.Error("run",
                 fmt::format("after_node event names node '{}', which program '{}' ({}) does not have",
                             after->node, program.name, program.file.string()),
                 event.location);
    }
  }
}

ordered_json WithoutWallClock(const ordered_json& result) {
  ordered_json copy = result;
  copy.erase("wall_time");
  return copy;
}

RunReport RunJob(const RunRequest& request) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunReport report;
  ordered_json& r = report.result;
  r["job"] = JobId(request);
  r["suite"] = nullptr;
  r["program"] = request.program.string();
  r["scenario"] = request.scenario.string();
  r["seed"] = request.seed;
  r["sweep"] =
      request.similarity ? ordered_json{{"similarity", *request.similarity}} : ordered_json::object();
  r["status"] = "error";
  r["result"] = nullptr;
  r["goal"] = nullptr;
  r["expected"] = nullptr;
  r["transitions"] = 0;
  r["sim_time"] = 0.0;
  r["wall_time"] = 0.0;
  r["steps"] = 0;
  r["edges"] = ordered_json::object();
  r["outcomes"] = ordered_json::object();
  r["error"] = nullptr;
  r["versions"] = {{"roboflow", core::RoboflowVersion()}, {"mujoco", core::MujocoVersion()}};
  r["trace"] = nullptr;

  std::optional<scenario::Scenario> scenario;
  auto finish = [&](int exit_code, std::string verdict) {
    report.exit_code = exit_code;
    r["wall_time"] =
        Round(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(), 3);
    report.verdict = std::move(verdict);
    if (request.out) {
      try {
        fs::create_directories(*request.out);
        WriteText(*request.out / "result.json", r.dump(2) + "\n");
      } catch (const std::exception& error) {
        report.diagnostics.Error("io", fmt::format("cannot write the result: {}", error.what()),
                                 {request.out->string(), 0, 0});
        report.exit_code = core::kExitInternalError;
      }
    }
    return report;
  };
  auto bad_input = [&](const std::string& what) {
    r["error"] = what + ":\n" + report.diagnostics.FormatAll();
    return finish(core::kExitBadInput, fmt::format("error: {} (see the diagnostics above)", what));
  };

  // --- Inputs ------------------------------------------------------------
  if (request.similarity && !(*request.similarity > 0.0)) {
    report.diagnostics.Error("run",
                             fmt::format("must be a positive distance in m, not {}", *request.similarity),
                             {"--similarity", 0, 0});
    return bad_input("bad --similarity");
  }
  if (!(request.video_interval > 0.0) || !std::isfinite(request.video_interval)) {
    report.diagnostics.Error("run",
                             fmt::format("must be a positive time in s, not {}", request.video_interval),
                             {"--video-interval", 0, 0});
    return bad_input("bad --video-interval");
  }
  if ((request.images || request.video) && !request.out) {
    report.diagnostics.Error("run", "needs --out DIR to write into",
                             {request.images ? "--images" : "--video", 0, 0});
    return bad_input("nowhere to write images");
  }
  lang::LoadResult loaded = lang::LoadProgram(request.program, ProgramLoadOptions());
  report.diagnostics.Append(loaded.diagnostics);
  scenario::ScenarioLoadResult scenario_loaded = scenario::LoadScenario(request.scenario);
  report.diagnostics.Append(scenario_loaded.diagnostics);
  if (!loaded.program || !scenario_loaded.scenario) {
    return bad_input(!loaded.program ? "the program is not valid" : "the scenario is not valid");
  }
  const lang::Program& program = *loaded.program;
  CheckProgramAgainstScenario(program, *scenario_loaded.scenario, report.diagnostics);
  ActionLibrary library = LoadProgramActions(program, report.diagnostics);
  if (report.diagnostics.has_errors()) return bad_input("the program cannot run on this scenario");

  scenario = scenario::ApplyRandomization(*scenario_loaded.scenario, request.seed);
  r["scenario_seed"] = scenario->seed + request.seed;
  r["sensor"] = perception::ToString(request.sensor);
  world::ComposeResult composed = world::ComposeWorld(*scenario);
  report.diagnostics.Append(composed.diagnostics);
  if (!composed.world) return bad_input("the scenario's world cannot be built");
  const world::ComposedWorld& world = *composed.world;

  // --- Run ---------------------------------------------------------------
  std::optional<std::ofstream> trace;
  if (request.out) {
    std::error_code error;
    fs::create_directories(*request.out, error);
    trace.emplace(*request.out / "trace.jsonl", std::ios::binary | std::ios::trunc);
    if (!*trace) {
      report.diagnostics.Error("io", "cannot write trace.jsonl", {request.out->string(), 0, 0});
      r["error"] = "cannot write trace.jsonl in " + request.out->string();
      return finish(core::kExitInternalError, "error: cannot write the trace");
    }
    r["trace"] = "trace.jsonl";
  }

  try {
    SimOptions options;
    options.similarity_override = request.similarity;
    options.sim_time_limit = scenario->limits.sim_time;
    options.seed = scenario->seed + request.seed;
    options.sensor = request.sensor;
    options.main_graph = program.main_graph;
    SimWorld sim(world, *scenario, std::move(library), options);
    std::optional<TraceMedia> media;
    if (request.images || request.video) {
      MediaOptions media_options;
      media_options.images = request.images;
      media_options.video = request.video;
      media_options.video_interval = request.video_interval;
      media_options.program = program.name;
      media.emplace(sim, *request.out, media_options);
      media->Start();
    }
    if (request.video) media->AttachVideo();

    interpreter::RunOptions run_options;
    run_options.limits.max_transitions = scenario->limits.transitions;
    run_options.keep_trace = false;
    run_options.observer = [&](const interpreter::TraceRecord& record) {
      json line = interpreter::ToJson(record);
      json fired = sim.AfterTransition(record);
      if (!fired.empty()) line["events_after"] = fired;
      if (media && request.images) line["images"] = media->Transition(record);
      if (trace) *trace << line.dump() << '\n';
    };
    const interpreter::Interpreter interpreter(program);
    interpreter::RunOutcome outcome = interpreter.Run(sim, run_options);
    if (media) media->Finish();
    if (outcome.status == interpreter::RunStatus::kOk && sim.pending_error()) {
      // An after_node event of the last transition could not be applied.
      outcome.status = sim.pending_error()->status;
      outcome.error = sim.pending_error()->message;
    }
    if (trace) trace->flush();

    const GoalReport goal = EvaluateGoal(world, sim.data(), *scenario);
    const bool ok = outcome.status == interpreter::RunStatus::kOk;
    r["status"] = std::string(interpreter::RunStatusName(outcome.status));
    r["result"] = outcome.result == interpreter::RunResult::kNone
                      ? ordered_json(nullptr)
                      : ordered_json(std::string(interpreter::RunResultName(outcome.result)));
    r["goal"] = goal.has_goal ? ordered_json(goal.pass ? "pass" : "fail") : ordered_json(nullptr);
    if (scenario->expect) {
      bool expected = ok;
      if (scenario->expect->program) {
        const bool want_success = *scenario->expect->program == scenario::ProgramResult::kSuccess;
        expected = expected && outcome.result == (want_success ? interpreter::RunResult::kSuccess
                                                               : interpreter::RunResult::kFailure);
      }
      if (scenario->expect->goal) {
        const bool want_pass = *scenario->expect->goal == scenario::GoalResult::kPass;
        expected = expected && goal.has_goal && goal.pass == want_pass;
      }
      r["expected"] = expected;
    }
    r["transitions"] = outcome.transitions;
    r["sim_time"] = Round(sim.SimTime().value_or(0.0), 4);
    r["steps"] = sim.steps();
    r["edges"] = outcome.edges;
    r["outcomes"] = outcome.outcomes;
    r["error"] = ok ? ordered_json(nullptr) : ordered_json(outcome.error);
    r["goal_checks"] = goal.ChecksJson();
    r["events"] = sim.event_log();
    if (media && request.images) r["images"] = "images/";
    if (media && request.video && media->video_file()) r["video"] = *media->video_file();

    const std::string verdict = fmt::format(
        "{}: status {}, program {}, goal {}, expected {} ({} transitions, {:.1f} s simulated)", program.name,
        r["status"].get<std::string>(), r["result"].is_null() ? "none" : r["result"].get<std::string>(),
        r["goal"].is_null() ? "none" : r["goal"].get<std::string>(),
        r["expected"].is_null() ? "n/a" : (r["expected"].get<bool>() ? "yes" : "NO"), outcome.transitions,
        sim.SimTime().value_or(0.0));
    int code = 0;
    if (outcome.status == interpreter::RunStatus::kTimeout ||
        outcome.status == interpreter::RunStatus::kSimError) {
      code = core::kExitCheckFailed;
    } else if (outcome.status == interpreter::RunStatus::kError) {
      code = core::kExitInternalError;
    }
    return finish(code, verdict);
  } catch (const std::exception& error) {
    r["status"] = "error";
    r["error"] = std::string("internal error: ") + error.what();
    return finish(core::kExitInternalError, fmt::format("error: internal error: {}", error.what()));
  }
}

}  // namespace roboflow::procedures
