#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roboflow/lang/program.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/scenario/suite.h"

// What a job is: one (program, scenario, seed, sweep value) with every file
// it reads (JobInputs), and its id, a stable hash of those (docs/batch.md
// "Jobs and their ids"). `roboflow batch` and `roboflow run` use the same
// description and the same hash, so a job has one id wherever it runs.
namespace roboflow::record {

// 64-bit FNV-1a: offset basis 0xcbf29ce484222325, prime 0x100000001b3.
inline constexpr std::uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ull;
std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t state = kFnvOffsetBasis);

// A sweep value as text: the shortest decimal that reads back to the same
// double ("0.075"), as it appears in ids, command lines and reports.
std::string FormatNumber(double value);

// The `roboflow run` option that sets a swept quantity for one job (the
// batch's worker command line, docs/cli.md): --similarity, --friction-scale,
// --mass-scale, --sensor-noise.
std::string_view SweepRunOption(scenario::SweepQuantity quantity);

// An action file a program's manipulate nodes name, with the first node
// (graph by graph, node by node) that names it.
struct ActionFileUse {
  std::filesystem::path file;  // lang::ManipulateParams::action_file, as resolved
  const lang::Graph* graph = nullptr;
  const lang::Node* node = nullptr;
};
// Each action file of the program once, in the order first named.
std::vector<ActionFileUse> ActionFiles(const lang::Program& program);

// Every file one job reads, in the order its id hashes them.
struct JobInputs {
  // The program file, its imports (transitively, in load order), its action
  // files (normal absolute paths, sorted).
  std::vector<std::filesystem::path> program_files;
  // The scenario file, the mesh files its objects and `place` events name.
  std::vector<std::filesystem::path> scenario_files;
};
std::vector<std::filesystem::path> ProgramInputs(const lang::Program& program);
std::vector<std::filesystem::path> ScenarioInputs(const scenario::Scenario& scenario);
JobInputs InputsOf(const lang::Program& program, const scenario::Scenario& scenario);

// What a job id is a hash of: the job's program and scenario as named, its
// seed and sweep value, and every file it reads by name and contents. Names
// are relative to a base folder (JobFileName): the suite's for a batch, the
// working directory for a standalone run.
struct JobIdInput {
  std::string program;
  std::string scenario;
  std::uint64_t seed = 0;
  // similarity is hashed where it always was; friction, mass and
  // sensor_noise only when set, after everything else, so that the ids of
  // jobs without them are what they were before they existed.
  scenario::SweepPoint sweep;
  // Set only for a sensor model other than the default one, so that the ids
  // of jobs on the default sensor are what they were before there was a choice.
  std::optional<std::string> sensor;
  struct File {
    std::string name;
    std::string contents;
  };
  std::vector<File> files;

  // Adds a file unless one of that name is there already.
  void AddFile(std::string name, std::string contents);
};

// `file` as a job id names it: its normal absolute path relative to `base`.
std::string JobFileName(const std::filesystem::path& file, const std::filesystem::path& base);

// Number of hex digits of a job id: the top 48 bits of the hash, so that the
// chance of two ids clashing in a suite of 10 000 jobs stays below 1e-6.
inline constexpr int kJobIdDigits = 12;

// Lower-case hex of the top kJobIdDigits*4 bits of Fnv1a64 over
// "roboflow-job-1" and each field and file, every one length-prefixed so
// that no two inputs share a byte string (docs/batch.md).
std::string JobId(const JobIdInput& input);

}  // namespace roboflow::record
