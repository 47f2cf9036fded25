#pragma once

#include <array>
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

// The quantities a suite entry can sweep (docs/batch.md "Sweeps").
enum class SweepQuantity {
  kSimilarity,   // every manipulate node's landmark-match threshold, m
  kFriction,     // a scale on every object's friction coefficients
  kMass,         // a scale on every object's mass
  kSensorNoise,  // a scale on the Kinect noise model's magnitudes (0: none, 1: the model)
};
inline constexpr std::array<SweepQuantity, 4> kSweepQuantities = {
    SweepQuantity::kSimilarity, SweepQuantity::kFriction, SweepQuantity::kMass, SweepQuantity::kSensorNoise};
// Its key in suites, records, ids and summary.csv: "similarity", "friction",
// "mass", "sensor_noise".
std::string_view SweepKey(SweepQuantity quantity);
// What a report's chart axis calls it: "similarity threshold", "object friction
// scale", "object mass scale", "sensor noise scale".
std::string_view SweepAxis(SweepQuantity quantity);
// The values a quantity may take; nullopt when `value` is one, else why not
// ("must be positive", ...), for `sweep.<key>` and the run's options alike.
std::optional<std::string> CheckSweepValue(SweepQuantity quantity, double value);

// One value of each swept quantity; unset: not swept (the scenario's and
// program's own values).
struct SweepPoint {
  std::optional<double> similarity;
  std::optional<double> friction;
  std::optional<double> mass;
  std::optional<double> sensor_noise;

  std::optional<double>& operator[](SweepQuantity quantity);
  const std::optional<double>& operator[](SweepQuantity quantity) const;
  bool empty() const { return !similarity && !friction && !mass && !sensor_noise; }
  friend bool operator==(const SweepPoint&, const SweepPoint&) = default;
};

// "similarity 0.05, friction 0.3": the set values in kSweepQuantities
// order; empty without any.
std::string SweepPointText(const SweepPoint& point);

// Parameter overrides swept over. Several quantities in one entry combine as
// their cartesian product; each combination gives its own job.
struct Sweep {
  std::vector<double> similarity;  // overrides every manipulate node's threshold, m
  std::vector<double> friction;
  std::vector<double> mass;
  std::vector<double> sensor_noise;

  std::vector<double>& operator[](SweepQuantity quantity);
  const std::vector<double>& operator[](SweepQuantity quantity) const;
  // Every combination, the first quantity of kSweepQuantities varying
  // slowest; one empty point when nothing is swept.
  std::vector<SweepPoint> Points() const;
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

// One (program, scenario, seed, sweep point) of a suite, in a stable order:
// entries in file order, then scenarios sorted, then seeds, then sweep points
// (Sweep::Points order).
struct SuiteJob {
  SuitePath program;
  SuitePath scenario;
  std::uint64_t seed = 0;
  SweepPoint sweep;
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
