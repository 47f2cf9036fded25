#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "roboflow/batch/job.h"

// The records the batch keeps, one per job (record::RunRecord, as JSON:
// docs/scenarios.md "Result record", docs/batch.md "The record"), and the
// append-only results.jsonl that holds one per line.
namespace roboflow::batch {

// A record as stored: record::ToJson of a RunRecord, or a line read back
// (keys in the order written). Read its fields through record::FromJson.
using Record = nlohmann::ordered_json;

// "ok", "timeout", "sim_error", "error", "crash".
bool IsStatus(std::string_view status);

// How a worker process ended and what it left behind.
struct WorkerOutcome {
  std::optional<Record> result;  // the worker's result.json, when it wrote a readable one
  std::string result_error;      // why result.json is missing or unreadable
  std::optional<int> exit_code;  // when it exited
  std::optional<int> signal;     // when a signal ended it
  bool timed_out = false;        // the batch killed it at its wall-clock limit
  double timeout_s = 0.0;
  double wall_time = 0.0;  // seconds from start to end, measured by the batch
  std::string log_tail;    // last lines of worker.log
  bool has_trace = false;  // trace.jsonl exists in the job's folder
  std::string started;     // when the batch started the worker (record::RunRecord::started); empty: unknown
  std::string host;        // where it ran; empty: unknown
  std::optional<double> max_rss_mb;       // the worker process's peak resident memory, MB
  std::optional<double> memory_limit_mb;  // the worker's address-space limit (batch --memory-limit), MB
};

// The record the batch keeps for `job`: the worker's fields in the
// documented order (with any extra fields it added after them), the
// batch-level fields (job, suite, program, scenario, seed, sweep, trace) set
// from the job, and status/error overridden when the worker crashed, timed
// out or left no usable result (a result.json without a valid status, or
// with a field of the wrong type). Adds `worker`: {exit_code, signal, log}
// and `max_rss_mb` (rounded to 0.1 MB) when the outcome has it.
Record MakeRecord(const Job& job, std::string_view suite, const WorkerOutcome& outcome);

// `sweep` of a record: the job's values by key ({"similarity": v},
// {"friction": f, "mass": m}, ...) or {} without a sweep.
Record SweepJson(const scenario::SweepPoint& sweep);

// The record on one line, without the newline.
std::string RecordLine(const Record& record);

struct ResultsFile {
  std::vector<Record> records;        // every complete, readable line, in file order
  std::size_t torn_bytes = 0;         // bytes after the last newline (a line cut by a kill)
  std::vector<std::string> problems;  // "results.jsonl:LINE: ..." for unreadable complete lines
};

// Reads results.jsonl (missing file: no records). With `repair`, a torn last
// line is cut off the file itself so that the next append starts a line.
// Throws std::system_error when the file exists but cannot be read or cut.
ResultsFile ReadResults(const std::filesystem::path& file, bool repair);

// Appends the record as one line with a single write(2), then fsync: a kill
// at any moment leaves either the whole line or a torn tail that ReadResults
// repairs. Throws std::system_error.
void AppendRecord(const std::filesystem::path& file, const Record& record);

// The record's job id, when it has one (a string `job`).
std::optional<std::string> JobIdOf(const Record& record);

// A job's record failed its check: status not ok, or `expected` false.
bool RecordFailed(const Record& record);

}  // namespace roboflow::batch
