// suite.yaml, reading batch folders back, and the derived outputs.

#include "roboflow/batch/output.h"

#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "durable.h"
#include "roboflow/batch/report.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;

void EmitSweep(YAML::Emitter& out, const scenario::SweepPoint& sweep) {
  out << YAML::Flow << YAML::BeginMap;
  for (scenario::SweepQuantity quantity : scenario::kSweepQuantities) {
    if (sweep[quantity])
      out << YAML::Key << std::string(scenario::SweepKey(quantity)) << YAML::Value
          << record::FormatNumber(*sweep[quantity]);
  }
  out << YAML::EndMap;
}

std::string ShardText(const Shard& shard) { return fmt::format("{}/{}", shard.index, shard.count); }

// What JobId writes. Ids name folders under jobs/ and anchors in
// report.html, so a hand-edited one must not be a path or markup.
bool IsJobId(std::string_view id) {
  if (id.size() != static_cast<size_t>(record::kJobIdDigits)) return false;
  for (char c : id) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

}  // namespace

std::string ManifestYaml(const Manifest& manifest) {
  const Plan& plan = manifest.plan;
  YAML::Emitter out;
  out << YAML::Comment("Written by roboflow batch: the suite as run, with its resolved job list.");
  out << YAML::Newline;
  out << YAML::BeginMap;
  out << YAML::Key << "roboflow_suite" << YAML::Value << 1;
  out << YAML::Key << "name" << YAML::Value << plan.suite;
  out << YAML::Key << "entries" << YAML::Value << YAML::BeginSeq;
  for (const PlanEntry& entry : plan.entries) {
    out << YAML::BeginMap;
    out << YAML::Key << "program" << YAML::Value << entry.program;
    out << YAML::Key << "scenarios" << YAML::Value << YAML::BeginSeq;
    for (const std::string& scenario : entry.scenarios) out << scenario;
    out << YAML::EndSeq;
    out << YAML::Key << "seeds" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (std::uint64_t seed : entry.seeds) out << seed;
    out << YAML::EndSeq;
    if (!entry.sweep.Points().front().empty()) {
      out << YAML::Key << "sweep" << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (scenario::SweepQuantity quantity : scenario::kSweepQuantities) {
        if (entry.sweep[quantity].empty()) continue;
        out << YAML::Key << std::string(scenario::SweepKey(quantity)) << YAML::Value << YAML::Flow
            << YAML::BeginSeq;
        for (double value : entry.sweep[quantity]) out << record::FormatNumber(value);
        out << YAML::EndSeq;
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "batch" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "suite_file" << YAML::Value << plan.suite_file.string();
  out << YAML::Key << "shard" << YAML::Value << ShardText(manifest.shard);
  if (!manifest.merged_from.empty()) {
    out << YAML::Key << "merged_from" << YAML::Value << YAML::BeginSeq;
    for (const std::string& dir : manifest.merged_from) out << dir;
    out << YAML::EndSeq;
  }
  out << YAML::Key << "jobs" << YAML::Value << YAML::BeginSeq;
  for (const Job& job : plan.jobs) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "job" << YAML::Value << YAML::DoubleQuoted << job.id;
    out << YAML::Key << "index" << YAML::Value << job.index;
    out << YAML::Key << "entry" << YAML::Value << job.entry;
    out << YAML::Key << "program" << YAML::Value << job.program;
    out << YAML::Key << "scenario" << YAML::Value << job.scenario;
    out << YAML::Key << "seed" << YAML::Value << job.seed;
    out << YAML::Key << "sweep" << YAML::Value;
    EmitSweep(out, job.sweep);
    out << YAML::Key << "expect" << YAML::Value << job.has_expectation;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::optional<Manifest> ReadManifest(const fs::path& dir, std::string& error) {
  const fs::path file = dir / "suite.yaml";
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    Manifest manifest;
    Plan& plan = manifest.plan;
    plan.suite = root["name"].as<std::string>();
    const YAML::Node batch = root["batch"];
    if (!batch) throw std::runtime_error("no `batch` key (not written by roboflow batch)");
    plan.suite_file = batch["suite_file"].as<std::string>();
    const fs::path base = plan.suite_file.parent_path();
    std::string shard_error;
    const std::optional<Shard> shard = ParseShard(batch["shard"].as<std::string>(), shard_error);
    if (!shard) throw std::runtime_error(shard_error);
    manifest.shard = *shard;
    if (const YAML::Node merged = batch["merged_from"]) {
      for (const YAML::Node& item : merged) manifest.merged_from.push_back(item.as<std::string>());
    }
    for (const YAML::Node& item : root["entries"]) {
      PlanEntry entry;
      entry.program = item["program"].as<std::string>();
      entry.program_path = (base / entry.program).lexically_normal();
      for (const YAML::Node& scenario : item["scenarios"])
        entry.scenarios.push_back(scenario.as<std::string>());
      for (const YAML::Node& seed : item["seeds"]) entry.seeds.push_back(seed.as<std::uint64_t>());
      if (const YAML::Node sweep = item["sweep"]) {
        for (scenario::SweepQuantity quantity : scenario::kSweepQuantities) {
          for (const YAML::Node& value : sweep[std::string(scenario::SweepKey(quantity))])
            entry.sweep[quantity].push_back(value.as<double>());
        }
      }
      plan.entries.push_back(std::move(entry));
    }
    for (const YAML::Node& item : batch["jobs"]) {
      Job job;
      job.id = item["job"].as<std::string>();
      if (!IsJobId(job.id))
        throw std::runtime_error(
            fmt::format("job {}: the id '{}' is not {} lower-case hex digits (as roboflow batch writes it)",
                        plan.jobs.size() + 1, job.id, record::kJobIdDigits));
      job.index = item["index"].as<int>();
      job.entry = item["entry"].as<int>();
      if (job.entry < 0 || static_cast<size_t>(job.entry) >= plan.entries.size())
        throw std::runtime_error(
            fmt::format("job {} names entry {}, which does not exist", job.id, job.entry));
      job.program = item["program"].as<std::string>();
      job.scenario = item["scenario"].as<std::string>();
      job.program_path = (base / job.program).lexically_normal();
      job.scenario_path = (base / job.scenario).lexically_normal();
      job.seed = item["seed"].as<std::uint64_t>();
      for (scenario::SweepQuantity quantity : scenario::kSweepQuantities) {
        if (const YAML::Node value = item["sweep"][std::string(scenario::SweepKey(quantity))])
          job.sweep[quantity] = value.as<double>();
      }
      job.has_expectation = item["expect"].as<bool>();
      plan.jobs.push_back(std::move(job));
    }
    return manifest;
  } catch (const std::exception& exception) {
    error = fmt::format("{}: cannot read the batch's suite.yaml: {}", file.string(), exception.what());
    return std::nullopt;
  }
}

std::vector<Job> ScopeJobs(const Manifest& manifest) {
  return JobsOfShard(manifest.plan.jobs, manifest.shard);
}

std::optional<BatchDir> LoadBatchDir(const fs::path& dir, std::string& error) {
  std::error_code code;
  if (!fs::is_directory(dir, code)) {
    error = fmt::format("{}: not a folder", dir.string());
    return std::nullopt;
  }
  std::optional<Manifest> manifest = ReadManifest(dir, error);
  if (!manifest) return std::nullopt;
  BatchDir batch;
  batch.dir = dir;
  batch.manifest = std::move(*manifest);
  std::set<std::string> known;
  for (const Job& job : batch.manifest.plan.jobs) known.insert(job.id);
  try {
    ResultsFile results = ReadResults(dir / "results.jsonl", false);
    batch.problems = std::move(results.problems);
    for (Record& record : results.records) {
      const std::string id = *JobIdOf(record);
      if (!known.contains(id)) {
        ++batch.stale;
      } else if (!batch.records.emplace(id, std::move(record)).second) {
        ++batch.duplicates;
      }
    }
  } catch (const std::exception& exception) {
    error = exception.what();
    return std::nullopt;
  }
  return batch;
}

void WriteOutputs(const fs::path& dir, const Manifest& manifest, const std::vector<Job>& jobs,
                  const std::map<std::string, Record>& records) {
  durable::WriteFile(dir / "summary.csv", SummaryCsv(jobs, records));
  // Replay pages first: the report links only to pages that exist.
  WriteReplayPages(dir, jobs, records);
  durable::WriteFile(dir / "report.html", ReportHtml({&manifest, jobs, &records, dir}));
}

}  // namespace roboflow::batch
