#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "roboflow/batch/rates.h"
#include "roboflow/batch/record.h"

// `roboflow compare BASELINE_DIR NEW_DIR`: a regression diff of two batch
// folders, matching jobs by (program, scenario, seed, sweep) rather than by
// id, because ids change whenever a file changes.
namespace roboflow::batch {

enum class Change { kUnchanged, kChanged, kImproved, kRegressed, kAdded, kRemoved };
std::string_view ChangeName(Change change);  // "unchanged", "changed", ...

struct EdgeDelta {
  long long baseline = 0;
  long long current = 0;
};

struct JobComparison {
  std::string program;
  std::string scenario;
  std::uint64_t seed = 0;
  Record sweep = Record::object();
  std::optional<Record> baseline;  // absent: the job is new
  std::optional<Record> current;   // absent: the job is gone
  Change change = Change::kUnchanged;
  // "status ok -> crash", "goal pass -> fail", "expected true -> false".
  std::vector<std::string> regressions;
  std::vector<std::string> improvements;
  std::vector<std::string> other_changes;  // e.g. "result success -> failure" with no expectation
  std::map<std::string, EdgeDelta> edges;  // edges whose count changed
  std::vector<std::string> edges_lost;     // taken in the baseline, never now
  std::vector<std::string> edges_gained;   // never taken in the baseline, taken now
};

// The success rate of a group of jobs in both folders: a program on a
// scenario over all its seeds (and sweep values), and with a sweep also per
// sweep value. A job succeeds when its status is ok, its program's result
// success and its goal, if any, pass.
struct RateComparison {
  std::string program;
  std::string scenario;
  Record sweep = nullptr;  // null: over every sweep value; {"similarity": v}: that value only
  RateInterval baseline;
  RateInterval current;
  // -1 regressed: the new interval lies wholly below the baseline's; +1
  // improved: wholly above; 0: they overlap (or a side has no jobs).
  int verdict = 0;
};

struct Comparison {
  std::vector<JobComparison> jobs;  // baseline order, then added jobs in the new folder's order
  int regressed = 0, improved = 0, changed = 0, unchanged = 0, added = 0, removed = 0;
  std::vector<RateComparison> rates;  // sorted by program, scenario, sweep
  int rates_regressed = 0, rates_improved = 0;
};

// Compares two folders' records. A regression: expected true -> false,
// status ok -> not ok, or goal pass -> fail; and, rate by rate, a success
// rate whose 95 % Wilson interval no longer overlaps the baseline's. Edge changes alone make a job
// `changed`. Errors (a folder that is not a batch output) come back in
// `error` with nullopt.
std::optional<Comparison> CompareBatches(const std::filesystem::path& baseline,
                                         const std::filesystem::path& current, std::string& error);

// The comparison as a text table: one row per job that is not unchanged
// (every job with `all`), one per rate that regressed or improved (every
// rate with `all`), a rate count line, then the job count line.
std::string ComparisonTable(const Comparison& comparison, bool all);
nlohmann::ordered_json ComparisonJson(const Comparison& comparison);

}  // namespace roboflow::batch
