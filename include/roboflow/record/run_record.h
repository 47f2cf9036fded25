#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "roboflow/scenario/scenario.h"
#include "roboflow/scenario/suite.h"

// The result record of one job (docs/scenarios.md "Result record"): what
// `roboflow run` writes as result.json and `roboflow batch` keeps, one per
// line, in results.jsonl. Typed here once, so that the run writes it and the
// batch, its report and compare read it through the same fields.
namespace roboflow::record {

// How a job ended. `crash` is only the batch's to give: it sees a worker
// process die; a run that ends reports one of the others.
enum class RunStatus {
  kOk,           // the program reached a terminal
  kTimeout,      // a budget ran out (transitions, simulated time, the batch's
                 // wall-clock limit)
  kSimError,     // the physics became unstable
  kError,        // bad input or an internal error; `error` says which
  kCrash,        // the worker process died
  kOutOfMemory,  // the worker ran out of memory (exit code 5), e.g. past batch --memory-limit
};
// "ok", "timeout", "sim_error", "error", "crash", "out_of_memory".
std::string_view RunStatusName(RunStatus status);
std::optional<RunStatus> ParseRunStatus(std::string_view name);

// The program's result ("success", "failure") and the goal's verdict
// ("pass", "fail"), in the words of a scenario's `expect`.
std::string_view ResultName(scenario::ProgramResult result);
std::string_view GoalName(scenario::GoalResult goal);

// Counts by key in the order they were written: `edges` ("graph/node.output")
// and `outcomes` ("kind.output").
using Counts = std::vector<std::pair<std::string, std::int64_t>>;

struct Versions {
  std::string roboflow;
  std::string mujoco;
};

// What the batch adds about the worker process that ran the job.
struct WorkerInfo {
  std::optional<int> exit_code;  // when it exited
  std::optional<int> signal;     // when a signal ended it
  std::string log;               // jobs/<job>/worker.log, relative to the batch folder
};

struct RunRecord {
  std::string job;                   // the job's id (record/job_id.h)
  std::optional<std::string> suite;  // the suite's name; none for a standalone run
  std::string program;               // as named: relative to the suite's folder in a batch
  std::string scenario;              // likewise
  std::uint64_t seed = 0;            // the job's seed (the scenario's own is added to it)
  // `sweep`: the values set, e.g. {"similarity": v} or {"friction": f,
  // "mass": m}, in kSweepQuantities order; {} without a sweep.
  scenario::SweepPoint sweep;
  RunStatus status = RunStatus::kError;
  std::optional<scenario::ProgramResult> result;  // none: the program reached no terminal
  std::optional<scenario::GoalResult> goal;       // none: the scenario has no goal, or no run
  std::optional<bool> expected;                   // none: the scenario has no `expect`
  std::optional<std::int64_t> transitions;
  std::optional<double> sim_time;     // s
  std::optional<double> wall_time;    // s, the only wall-clock field
  std::optional<std::int64_t> steps;  // physics steps
  Counts edges;
  Counts outcomes;
  std::optional<std::string> error;  // set unless status is ok
  std::optional<Versions> versions;
  std::optional<std::string> trace;  // the trace file, relative to the record's folder
  std::optional<WorkerInfo> worker;  // batch records only
  // When the batch started the worker, UTC, ISO 8601 to the millisecond
  // ("2026-12-21T14:52:07.123Z"), and the host it ran on (gethostname).
  // Batch records only; like wall_time, they differ from run to run.
  std::optional<std::string> started;
  std::optional<std::string> host;
  // Peak resident memory of the worker process, MB (2^20 bytes), measured by
  // the batch when it reaps the worker (wait4's ru_maxrss); batch records only.
  std::optional<double> max_rss_mb;

  // A run's fields after those (docs/procedures.md "A job").
  std::optional<std::uint64_t> scenario_seed;         // the scenario's seed + the job's
  std::optional<std::string> sensor;                  // "kinect" or "ideal" (`roboflow run --sensor`)
  std::optional<nlohmann::ordered_json> goal_checks;  // [{check, pass, reason}]
  std::optional<nlohmann::ordered_json> events;       // the scenario events that fired
  std::optional<std::string> images;                  // "images/" when trace images were written
  std::optional<std::string> video;                   // the video's file name

  // Any other field, in the order read: kept as it was, written last.
  nlohmann::ordered_json extra = nlohmann::ordered_json::object();
};

// The record as JSON, fields in the documented order (absent optionals are
// null; worker and the run's fields only when set), then `extra`.
nlohmann::ordered_json ToJson(const RunRecord& record);

// What FromJson made of a JSON object. A field that is absent or null stays
// at its default; a field of the wrong type stays at its default too and is
// named in `problems` (e.g. "`transitions` is \"x\", not an integer").
struct ParsedRecord {
  RunRecord record;
  bool status_valid = false;  // `status` is one of RunStatusName's
  std::vector<std::string> problems;
  bool ok() const { return problems.empty(); }
};
ParsedRecord FromJson(const nlohmann::ordered_json& json);

// `sweep` as written: the point's set values by key, e.g. {"similarity": v}, or {}.
nlohmann::ordered_json SweepJson(const scenario::SweepPoint& sweep);

// A job failed its check: status not ok, or `expected` false.
bool Failed(const RunRecord& record);

}  // namespace roboflow::record
