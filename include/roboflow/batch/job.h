#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roboflow/core/diagnostics.h"
#include "roboflow/record/job_id.h"

// The jobs of a suite (docs/scenarios.md "Suite") with their stable ids
// (record::JobId over record::JobInputs, names relative to the suite's
// folder).
namespace roboflow::batch {

// One (program, scenario, seed, sweep point) of a suite.
struct Job {
  std::string id;
  int index = 0;        // position in the suite's full job list (ExpandJobs order)
  int entry = 0;        // index of its suite entry
  std::string program;  // relative to the suite's folder, as in the record
  std::string scenario;
  std::filesystem::path program_path;  // absolute, for opening
  std::filesystem::path scenario_path;
  std::uint64_t seed = 0;
  scenario::SweepPoint sweep;    // the job's sweep values; empty without a sweep
  bool has_expectation = false;  // the scenario has an `expect`
};

// A suite entry as run: its program and the expanded scenario list.
struct PlanEntry {
  std::string program;
  std::filesystem::path program_path;
  std::vector<std::string> scenarios;  // relative, sorted
  std::vector<std::uint64_t> seeds;
  scenario::Sweep sweep;  // the swept values per quantity; all empty without a sweep
};

// Every job of a suite, ready to run.
struct Plan {
  std::string suite;                 // the suite's name
  std::filesystem::path suite_file;  // absolute
  std::vector<PlanEntry> entries;
  std::vector<Job> jobs;  // the full list, in ExpandJobs order
};

struct PlanResult {
  std::optional<Plan> plan;  // set when there are no errors
  core::DiagnosticSink diagnostics;
};

// Loads the suite (scenario::LoadSuite), every program with its imports and
// action files (lang::LoadProgram) and every scenario, and hashes them into
// job ids. Invalid files give their diagnostics and no plan.
PlanResult PlanSuite(const std::filesystem::path& suite_file);

// `--shard K/N`: job i (0-based, in the full list) belongs to shard
// (i mod N) + 1, so every shard gets a share of every entry.
struct Shard {
  int index = 1;  // K, 1-based
  int count = 1;  // N
  bool Contains(const Job& job) const { return job.index % count == index - 1; }
};

// Parses "K/N" with 1 <= K <= N <= 100000; nullopt and `error` otherwise.
std::optional<Shard> ParseShard(std::string_view text, std::string& error);

std::vector<Job> JobsOfShard(const std::vector<Job>& jobs, const Shard& shard);

}  // namespace roboflow::batch
