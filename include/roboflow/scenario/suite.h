#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roboflow/core/diagnostics.h"

// The typed model of a *.suite.yaml file (docs/scenarios.md §3).
// Diagnostics use rule `suite` (and `version`).
namespace roboflow::scenario {

// A path as written in the suite (relative to the suite's folder, for
// reports) and resolved (for opening).
struct SuitePath {
  std::string relative;
  std::filesystem::path path;
};

// Parameter overrides swept over; each value gives its own job.
struct Sweep {
  std::vector<double> similarity;  // overrides every manipulate node's threshold, m
};

struct SuiteEntry {
  SuitePath program;
  std::vector<SuitePath> scenarios;  // globs expanded, sorted, duplicates removed
  std::vector<std::uint64_t> seeds;  // `seeds: N` gives 0..N-1; a list is taken as written
  std::optional<Sweep> sweep;
  core::SourceLocation location;
};

struct Suite {
  std::filesystem::path file;
  std::string name;
  std::vector<SuiteEntry> entries;
};

// One (program, scenario, seed, sweep value) of a suite, in a stable order:
// entries in file order, then scenarios sorted, then seeds, then sweep values.
struct SuiteJob {
  SuitePath program;
  SuitePath scenario;
  std::uint64_t seed = 0;
  std::optional<double> similarity;
};

std::vector<SuiteJob> ExpandJobs(const Suite& suite);

struct SuiteLoadResult {
  std::optional<Suite> suite;  // set when there are no errors
  core::DiagnosticSink diagnostics;
};

// Reads and validates a suite file: programs exist, each scenario glob
// matches at least one file.
SuiteLoadResult LoadSuite(const std::filesystem::path& file);
SuiteLoadResult ParseSuite(std::string_view text, const std::filesystem::path& file);

}  // namespace roboflow::scenario
