#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roboflow/core/diagnostics.h"

// The jobs of a suite (shared/spec/scenarios.md §3) with their stable ids.
namespace roboflow::batch {

// 64-bit FNV-1a: offset basis 0xcbf29ce484222325, prime 0x100000001b3.
inline constexpr std::uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ull;
std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t state = kFnvOffsetBasis);

// What a job id is a hash of: the job's inputs as written in the suite and
// every file the job reads, by name (relative to the suite's folder) and
// contents. The ids of a suite's jobs change when any of these does.
struct JobIdInput {
  std::string program;   // as written relative to the suite's folder
  std::string scenario;  // likewise
  std::uint64_t seed = 0;
  std::optional<double> similarity;
  struct File {
    std::string name;
    std::string contents;
  };
  std::vector<File> files;  // program, imports, action files, scenario, meshes
};

// Number of hex digits of a job id: the top 48 bits of the hash, so that the
// chance of two ids clashing in a suite of 10 000 jobs stays below 1e-6.
inline constexpr int kJobIdDigits = 12;

// Lower-case hex of the top kJobIdDigits*4 bits of Fnv1a64 over
// "roboflow-job-1" and each field and file, every one length-prefixed so
// that no two inputs share a byte string (docs/batch.md).
std::string JobId(const JobIdInput& input);

// A sweep value as text: the shortest decimal that reads back to the same
// double ("0.075"), as it appears in ids, command lines and reports.
std::string FormatNumber(double value);

// One (program, scenario, seed, sweep value) of a suite.
struct Job {
  std::string id;
  int index = 0;        // position in the suite's full job list (ExpandJobs order)
  int entry = 0;        // index of its suite entry
  std::string program;  // relative to the suite's folder, as in the record
  std::string scenario;
  std::filesystem::path program_path;  // absolute, for opening
  std::filesystem::path scenario_path;
  std::uint64_t seed = 0;
  std::optional<double> similarity;
  bool has_expectation = false;  // the scenario has an `expect`
};

// A suite entry as run: its program and the expanded scenario list.
struct PlanEntry {
  std::string program;
  std::filesystem::path program_path;
  std::vector<std::string> scenarios;  // relative, sorted
  std::vector<std::uint64_t> seeds;
  std::vector<double> similarity;  // sweep values; empty without a sweep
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
