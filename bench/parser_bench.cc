// Time to load and validate a program (lang::ParseProgram) against a baseline
// measured in the same iterations: yaml-cpp's YAML::Load of the same files,
// the least any YAML-based loader must spend. Files are read from memory, so
// disk time is not in either number.
//
//   build-lang/bench/parser_bench
//
// Programs: the all_forms example of tests/lang/valid (two program files and
// four action files), and a generated single file of G graphs of N nodes
// (look_at / navigate / manipulate chains with calls between graphs).
// Counters: loads_per_s, baseline_per_s (YAML::Load of every file the load
// reads), x_slower = baseline_per_s / loads_per_s.

#include <benchmark/benchmark.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>

#include "roboflow/core/files.h"
#include "roboflow/lang/parser.h"

namespace {

using namespace roboflow;
namespace fs = std::filesystem;

using Files = std::map<std::string, std::string>;

lang::LoadOptions InMemory(const Files& files) {
  lang::LoadOptions options;
  options.read_file = [&files](const fs::path& file) -> lang::FileText {
    auto it = files.find(file.lexically_normal().string());
    if (it == files.end()) return {std::nullopt, "no such file"};
    return {it->second, {}};
  };
  return options;
}

// Every file of tests/lang/valid, by its path relative to that folder.
Files ValidExamples() {
  const fs::path root = fs::path(ROBOFLOW_SOURCE_DIR) / "tests/lang/valid";
  Files files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), root).string()] = core::ReadExistingFile(entry.path());
  }
  return files;
}

// One file: `graphs` graphs, each a chain of `nodes` procedures that loops
// back to its start on manipulate success, graph g calling graph g+1.
Files Generated(int graphs, int nodes) {
  std::string text = "roboflow: 1\nname: big\nmain: g0\ngraphs:\n";
  for (int g = 0; g < graphs; ++g) {
    text += "  g" + std::to_string(g) + ":\n    start: n0\n    nodes:\n";
    for (int n = 0; n < nodes; ++n) {
      const std::string next = n + 1 < nodes ? "n" + std::to_string(n + 1) : "ok";
      text += "      n" + std::to_string(n) + ": ";
      if (n == nodes - 1 && g + 1 < graphs) {
        text += "{call: g" + std::to_string(g + 1) + ", outputs: {success: ok, failure: bad}}\n";
      } else if (n % 3 == 0) {
        text += "{look_at: {pan: 0.1, tilt: 0.5}, next: " + next + "}\n";
      } else if (n % 3 == 1) {
        text += "{navigate: {pose: [1.0, 2.0, 0.5]}, outputs: {success: " + next + ", failure: bad}}\n";
      } else {
        text += "{manipulate: {action: grab}, outputs: {success: " + next +
                ", not_found: n0, unreachable: bad, failure: bad}}\n";
      }
    }
    text += "      ok: success\n      bad: failure\n";
  }
  return {{"big.flow.yaml", text}, {"actions/grab.action.yaml", "roboflow_action: 1\nname: grab\n"}};
}

void Measure(benchmark::State& state, const Files& files, const std::string& root) {
  const lang::LoadOptions options = InMemory(files);
  const std::string& text = files.at(root);
  double load_seconds = 0.0, baseline_seconds = 0.0;
  for (auto _ : state) {
    // Alternate the two in every iteration so that both see the same load
    // of the machine.
    auto t0 = std::chrono::steady_clock::now();
    lang::LoadResult result = lang::ParseProgram(text, root, options);
    auto t1 = std::chrono::steady_clock::now();
    for (const auto& [name, contents] : files) benchmark::DoNotOptimize(YAML::Load(contents));
    auto t2 = std::chrono::steady_clock::now();
    if (!result.program) state.SkipWithError(result.diagnostics.FormatAll().c_str());
    benchmark::DoNotOptimize(result);
    load_seconds += std::chrono::duration<double>(t1 - t0).count();
    baseline_seconds += std::chrono::duration<double>(t2 - t1).count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["loads_per_s"] = n / load_seconds;
  state.counters["baseline_per_s"] = n / baseline_seconds;
  state.counters["x_slower"] = load_seconds / baseline_seconds;
}

void BM_LoadAllForms(benchmark::State& state) {
  Files all = ValidExamples();
  // Only the files all_forms reads: itself, drawer and their actions.
  Files files;
  for (const auto& [name, text] : all) {
    if (name.starts_with("all_forms/") || name.starts_with("drawer/")) files[name] = text;
  }
  Measure(state, files, "all_forms/all_forms.flow.yaml");
}
BENCHMARK(BM_LoadAllForms)->Unit(benchmark::kMillisecond);

void BM_LoadGenerated(benchmark::State& state) {
  Measure(state, Generated(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))),
          "big.flow.yaml");
}
// {1, 10000} and {100, 100}: programs of 10 000 nodes, which validate in
// well under a second (docs/language.md states the measured time).
BENCHMARK(BM_LoadGenerated)
    ->Args({1, 30})
    ->Args({10, 30})
    ->Args({40, 50})
    ->Args({1, 10000})
    ->Args({100, 100})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
