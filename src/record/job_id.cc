// What a job reads and its id (docs/batch.md "Jobs and their ids").

#include "roboflow/record/job_id.h"

#include <charconv>
#include <set>
#include <variant>

#include <fmt/format.h>

namespace roboflow::record {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kFnvPrime = 0x100000001b3ull;

// Length-prefixed, so that ("ab", "c") and ("a", "bc") hash differently.
std::uint64_t HashField(std::uint64_t state, std::string_view bytes) {
  state = Fnv1a64(std::to_string(bytes.size()), state);
  state = Fnv1a64(":", state);
  return Fnv1a64(bytes, state);
}

fs::path Normal(const fs::path& path) { return fs::absolute(path).lexically_normal(); }

}  // namespace

std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t state) {
  for (unsigned char byte : bytes) {
    state ^= byte;
    state *= kFnvPrime;
  }
  return state;
}

std::string FormatNumber(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return error == std::errc() ? std::string(buffer, end) : fmt::format("{}", value);
}

std::string_view SweepRunOption(scenario::SweepQuantity quantity) {
  switch (quantity) {
    case scenario::SweepQuantity::kSimilarity:
      return "--similarity";
    case scenario::SweepQuantity::kFriction:
      return "--friction-scale";
    case scenario::SweepQuantity::kMass:
      return "--mass-scale";
    case scenario::SweepQuantity::kSensorNoise:
      return "--sensor-noise";
  }
  return "--unknown";
}

std::vector<ActionFileUse> ActionFiles(const lang::Program& program) {
  std::vector<ActionFileUse> uses;
  std::set<fs::path> seen;
  for (const lang::Graph& graph : program.graphs) {
    for (const lang::Node& node : graph.nodes) {
      const auto* manipulate = std::get_if<lang::ManipulateParams>(&node.params);
      if (manipulate == nullptr || !seen.insert(manipulate->action_file).second) continue;
      uses.push_back({manipulate->action_file, &graph, &node});
    }
  }
  return uses;
}

std::vector<fs::path> ProgramInputs(const lang::Program& program) {
  std::vector<fs::path> files{program.file};
  files.insert(files.end(), program.imported_files.begin(), program.imported_files.end());
  std::set<fs::path> actions;
  for (const ActionFileUse& use : ActionFiles(program)) actions.insert(Normal(use.file));
  files.insert(files.end(), actions.begin(), actions.end());
  return files;
}

std::vector<fs::path> ScenarioInputs(const scenario::Scenario& scenario) {
  std::vector<fs::path> files{scenario.file};
  // Meshes of objects present at load time and of objects `place` events bring
  // in.
  auto add = [&files](const scenario::Object& object) {
    if (const auto* mesh = std::get_if<scenario::MeshSpec>(&object.spec)) files.push_back(mesh->file);
  };
  for (const scenario::Object& object : scenario.objects) add(object);
  for (const scenario::Event& event : scenario.events) {
    if (const auto* place = std::get_if<scenario::PlaceAction>(&event.action)) {
      if (const auto* object = std::get_if<scenario::Object>(&place->item)) add(*object);
    }
  }
  return files;
}

JobInputs InputsOf(const lang::Program& program, const scenario::Scenario& scenario) {
  return {ProgramInputs(program), ScenarioInputs(scenario)};
}

void JobIdInput::AddFile(std::string name, std::string contents) {
  for (const File& file : files) {
    if (file.name == name) return;
  }
  files.push_back({std::move(name), std::move(contents)});
}

std::string JobFileName(const fs::path& file, const fs::path& base) {
  return Normal(file).lexically_relative(base).string();
}

std::string JobId(const JobIdInput& input) {
  std::uint64_t state = HashField(kFnvOffsetBasis, "roboflow-job-1");
  state = HashField(state, input.program);
  state = HashField(state, input.scenario);
  state = HashField(state, std::to_string(input.seed));
  state =
      HashField(state, input.sweep.similarity ? "similarity=" + FormatNumber(*input.sweep.similarity) : "");
  state = HashField(state, std::to_string(input.files.size()));
  for (const JobIdInput::File& file : input.files) {
    state = HashField(state, file.name);
    state = HashField(state, file.contents);
  }
  if (input.sensor) state = HashField(state, "sensor=" + *input.sensor);
  for (scenario::SweepQuantity quantity : scenario::kSweepQuantities) {
    if (quantity == scenario::SweepQuantity::kSimilarity || !input.sweep[quantity]) continue;
    state = HashField(
        state, fmt::format("{}={}", scenario::SweepKey(quantity), FormatNumber(*input.sweep[quantity])));
  }
  return fmt::format("{:016x}", state).substr(0, kJobIdDigits);
}

}  // namespace roboflow::record
