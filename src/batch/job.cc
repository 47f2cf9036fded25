// Expanding a suite into jobs and hashing each job's inputs into its id.

#include "roboflow/batch/job.h"

#include <charconv>
#include <map>
#include <set>
#include <variant>

#include <fmt/format.h>

#include "roboflow/lang/parser.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/scenario/suite.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;

fs::path Normal(const fs::path& path) { return fs::absolute(path).lexically_normal(); }

struct ProgramInfo {
  std::vector<fs::path> files;
};
struct ScenarioInfo {
  std::vector<fs::path> files;
  bool has_expectation = false;
};

}  // namespace

PlanResult PlanSuite(const fs::path& suite_file) {
  PlanResult result;
  scenario::SuiteLoadResult loaded = scenario::LoadSuite(suite_file);
  result.diagnostics.Append(loaded.diagnostics);
  if (!loaded.suite) return result;
  const scenario::Suite& suite = *loaded.suite;
  const fs::path base = Normal(suite_file).parent_path();
  core::DiagnosticSink& sink = result.diagnostics;

  Plan plan;
  plan.suite = suite.name;
  plan.suite_file = Normal(suite_file);

  std::map<fs::path, std::optional<ProgramInfo>> programs;
  std::map<fs::path, std::optional<ScenarioInfo>> scenarios;
  for (const scenario::SuiteEntry& entry : suite.entries) {
    PlanEntry planned;
    planned.program = entry.program.relative;
    planned.program_path = Normal(entry.program.path);
    for (const scenario::SuitePath& path : entry.scenarios) planned.scenarios.push_back(path.relative);
    planned.seeds = entry.seeds;
    if (entry.sweep) planned.sweep = *entry.sweep;
    plan.entries.push_back(std::move(planned));

    const fs::path program_path = Normal(entry.program.path);
    if (!programs.contains(program_path)) {
      lang::LoadResult program = lang::LoadProgram(program_path);
      if (!program.program) {
        sink.Error("suite", fmt::format("program '{}' is not valid:", entry.program.relative),
                   entry.location);
        sink.Append(program.diagnostics);
        programs[program_path] = std::nullopt;
      } else {
        programs[program_path] = ProgramInfo{record::ProgramInputs(*program.program)};
      }
    }
    for (const scenario::SuitePath& path : entry.scenarios) {
      const fs::path scenario_path = Normal(path.path);
      if (scenarios.contains(scenario_path)) continue;
      // LoadSuite has checked every scenario; loading again gives its
      // expectation and mesh files.
      scenario::ScenarioLoadResult scene = scenario::LoadScenario(scenario_path);
      if (!scene.scenario) {
        sink.Append(scene.diagnostics);
        scenarios[scenario_path] = std::nullopt;
        continue;
      }
      ScenarioInfo info;
      info.files = record::ScenarioInputs(*scene.scenario);
      info.has_expectation = scene.scenario->expect.has_value();
      scenarios[scenario_path] = std::move(info);
    }
  }
  if (sink.has_errors()) return result;

  // Each file is read once per plan, not once per job.
  std::map<fs::path, std::string> contents;
  auto read_all = [&](const std::vector<fs::path>& files, record::JobIdInput& input) {
    for (const fs::path& file : files) {
      const fs::path normal = Normal(file);
      auto found = contents.find(normal);
      if (found == contents.end()) {
        lang::FileText text = lang::ReadTextFile(normal);
        if (!text.text) {
          sink.Error("suite", fmt::format("cannot read {}: {}", normal.string(), text.error),
                     {normal.string(), 0, 0});
          return;
        }
        found = contents.emplace(normal, std::move(*text.text)).first;
      }
      input.AddFile(record::JobFileName(normal, base), found->second);
    }
  };

  int index = 0;
  const std::vector<scenario::SuiteJob> jobs = scenario::ExpandJobs(suite);
  // ExpandJobs lists entries in order; recover each job's entry by counting.
  std::vector<int> entry_of_job;
  for (size_t e = 0; e < suite.entries.size(); ++e) {
    const scenario::SuiteEntry& entry = suite.entries[e];
    const size_t per_entry =
        entry.scenarios.size() * entry.seeds.size() * (entry.sweep ? entry.sweep->Points().size() : 1);
    entry_of_job.insert(entry_of_job.end(), per_entry, static_cast<int>(e));
  }
  std::set<std::string> ids;
  for (const scenario::SuiteJob& suite_job : jobs) {
    const fs::path program_path = Normal(suite_job.program.path);
    const fs::path scenario_path = Normal(suite_job.scenario.path);
    record::JobIdInput input;
    input.program = suite_job.program.relative;
    input.scenario = suite_job.scenario.relative;
    input.seed = suite_job.seed;
    input.sweep = suite_job.sweep;
    read_all(programs.at(program_path)->files, input);
    read_all(scenarios.at(scenario_path)->files, input);
    if (sink.has_errors()) return result;

    Job job;
    job.id = record::JobId(input);
    job.index = index;
    job.entry = entry_of_job.at(static_cast<size_t>(index));
    job.program = suite_job.program.relative;
    job.scenario = suite_job.scenario.relative;
    job.program_path = program_path;
    job.scenario_path = scenario_path;
    job.seed = suite_job.seed;
    job.sweep = suite_job.sweep;
    job.has_expectation = scenarios.at(scenario_path)->has_expectation;
    ++index;
    if (!ids.insert(job.id).second) {
      // The same (program, scenario, seed, sweep) twice, e.g. two entries
      // naming the same program and scenario: one job would shadow the other.
      sink.Error(
          "suite",
          fmt::format("job {} ({} on {}, seed {}{}) is listed twice", job.id, job.program, job.scenario,
                      job.seed, job.sweep.empty() ? "" : ", " + scenario::SweepPointText(job.sweep)),
          suite.entries[static_cast<size_t>(job.entry)].location);
      continue;
    }
    plan.jobs.push_back(std::move(job));
  }
  if (sink.has_errors()) return result;
  result.plan = std::move(plan);
  return result;
}

std::optional<Shard> ParseShard(std::string_view text, std::string& error) {
  const size_t slash = text.find('/');
  int index = 0;
  int count = 0;
  auto parse = [](std::string_view digits, int& value) {
    if (digits.empty()) return false;
    const auto [end, code] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return code == std::errc() && end == digits.data() + digits.size();
  };
  if (slash == std::string_view::npos || !parse(text.substr(0, slash), index) ||
      !parse(text.substr(slash + 1), count)) {
    error = fmt::format("--shard must be K/N (e.g. 2/3), not '{}'", text);
    return std::nullopt;
  }
  if (count < 1 || count > 100000 || index < 1 || index > count) {
    error = fmt::format("--shard {}: need 1 <= K <= N <= 100000", text);
    return std::nullopt;
  }
  return Shard{index, count};
}

std::vector<Job> JobsOfShard(const std::vector<Job>& jobs, const Shard& shard) {
  std::vector<Job> share;
  for (const Job& job : jobs) {
    if (shard.Contains(job)) share.push_back(job);
  }
  return share;
}

}  // namespace roboflow::batch
