// Regression diff of two batch folders.

#include "roboflow/batch/compare.h"

#include <set>

#include <fmt/format.h>

#include "roboflow/batch/output.h"
#include "roboflow/record/run_record.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;

using record::RunRecord;

// What a job ran, as text: compare matches jobs by it.
std::string Key(const RunRecord& record) {
  return record.program + '\x1f' + record.scenario + '\x1f' + std::to_string(record.seed) + '\x1f' +
         RecordLine(record::SweepJson(record.sweep));
}

std::string StatusText(const RunRecord& record) { return std::string(record::RunStatusName(record.status)); }
std::string ResultText(const RunRecord& record) {
  return record.result ? std::string(record::ResultName(*record.result)) : "null";
}
std::string GoalText(const RunRecord& record) {
  return record.goal ? std::string(record::GoalName(*record.goal)) : "null";
}
std::string ExpectedText(const RunRecord& record) {
  return !record.expected ? "null" : (*record.expected ? "true" : "false");
}

// Records in job order, keyed by what they ran.
std::vector<std::pair<std::string, const Record*>> Keyed(const BatchDir& batch) {
  std::vector<std::pair<std::string, const Record*>> keyed;
  for (const Job& job : batch.manifest.plan.jobs) {
    auto found = batch.records.find(job.id);
    if (found != batch.records.end())
      keyed.emplace_back(Key(record::FromJson(found->second).record), &found->second);
  }
  return keyed;
}

void Describe(JobComparison& job) {
  const RunRecord before = record::FromJson(*job.baseline).record;
  const RunRecord after = record::FromJson(*job.current).record;
  const std::string status_before = StatusText(before);
  const std::string status_after = StatusText(after);
  if (status_before != status_after) {
    const std::string text = fmt::format("status {} -> {}", status_before, status_after);
    if (status_before == "ok") {
      job.regressions.push_back(text);
    } else if (status_after == "ok") {
      job.improvements.push_back(text);
    } else {
      job.other_changes.push_back(text);
    }
  }
  const std::string goal_before = GoalText(before);
  const std::string goal_after = GoalText(after);
  if (goal_before != goal_after) {
    const std::string text = fmt::format("goal {} -> {}", goal_before, goal_after);
    if (goal_before == "pass" && goal_after == "fail") {
      job.regressions.push_back(text);
    } else if (goal_before == "fail" && goal_after == "pass") {
      job.improvements.push_back(text);
    } else {
      job.other_changes.push_back(text);
    }
  }
  const std::string expected_before = ExpectedText(before);
  const std::string expected_after = ExpectedText(after);
  if (expected_before != expected_after) {
    const std::string text = fmt::format("expected {} -> {}", expected_before, expected_after);
    if (expected_before == "true" && expected_after == "false") {
      job.regressions.push_back(text);
    } else if (expected_before == "false" && expected_after == "true") {
      job.improvements.push_back(text);
    } else {
      job.other_changes.push_back(text);
    }
  }
  const std::string result_before = ResultText(before);
  const std::string result_after = ResultText(after);
  if (result_before != result_after)
    job.other_changes.push_back(fmt::format("result {} -> {}", result_before, result_after));

  const std::map<std::string, long long> edges_before(before.edges.begin(), before.edges.end());
  const std::map<std::string, long long> edges_after(after.edges.begin(), after.edges.end());
  std::set<std::string> keys;
  for (const auto& [key, count] : edges_before) keys.insert(key);
  for (const auto& [key, count] : edges_after) keys.insert(key);
  for (const std::string& key : keys) {
    const long long b = edges_before.contains(key) ? edges_before.at(key) : 0;
    const long long a = edges_after.contains(key) ? edges_after.at(key) : 0;
    if (a == b) continue;
    job.edges[key] = {b, a};
    if (b > 0 && a == 0) job.edges_lost.push_back(key);
    if (b == 0 && a > 0) job.edges_gained.push_back(key);
  }

  if (!job.regressions.empty()) {
    job.change = Change::kRegressed;
  } else if (!job.improvements.empty()) {
    job.change = Change::kImproved;
  } else if (!job.other_changes.empty() || !job.edges.empty()) {
    job.change = Change::kChanged;
  } else {
    job.change = Change::kUnchanged;
  }
}

JobComparison FromRecord(const Record& json) {
  const RunRecord record = record::FromJson(json).record;
  JobComparison job;
  job.program = record.program;
  job.scenario = record.scenario;
  job.seed = record.seed;
  job.sweep = record::SweepJson(record.sweep);
  return job;
}

std::string SweepText(const Record& sweep) {
  std::string text;
  for (auto it = sweep.begin(); it != sweep.end(); ++it) {
    text += fmt::format(" {} {}", it.key(),
                        it.value().is_number_float() ? record::FormatNumber(it.value().get<double>())
                                                     : RecordLine(it.value()));
  }
  return text;
}

nlohmann::ordered_json Brief(const std::optional<Record>& json) {
  if (!json) return nullptr;
  const nlohmann::ordered_json full = record::ToJson(record::FromJson(*json).record);
  nlohmann::ordered_json brief;
  for (std::string_view key : {"job", "status", "result", "goal", "expected"})
    brief[std::string(key)] = full[std::string(key)];
  return brief;
}

bool Succeeded(const RunRecord& record) {
  return record.status == record::RunStatus::kOk && record.result == scenario::ProgramResult::kSuccess &&
         record.goal != scenario::GoalResult::kFail;
}

struct Tally {
  std::string program;
  std::string scenario;
  Record sweep = nullptr;
  int successes[2] = {0, 0};  // baseline, current
  int trials[2] = {0, 0};
};

// Success rates by (program, scenario) and, with a sweep, by (program,
// scenario, sweep value), in both folders.
std::vector<RateComparison> RateComparisons(const std::vector<std::pair<std::string, const Record*>>& before,
                                            const std::vector<std::pair<std::string, const Record*>>& after) {
  std::map<std::string, Tally> tallies;
  auto add = [&](const Record& json, int side) {
    const RunRecord record = record::FromJson(json).record;
    const Record sweep = record::SweepJson(record.sweep);
    std::vector<std::pair<std::string, Record>> groups = {
        {record.program + '\x1f' + record.scenario, Record(nullptr)}};
    if (!sweep.empty())
      groups.emplace_back(record.program + '\x1f' + record.scenario + '\x1f' + RecordLine(sweep), sweep);
    for (const auto& [key, group_sweep] : groups) {
      Tally& tally = tallies[key];
      tally.program = record.program;
      tally.scenario = record.scenario;
      tally.sweep = group_sweep;
      ++tally.trials[side];
      tally.successes[side] += Succeeded(record);
    }
  };
  for (const auto& [key, json] : before) add(*json, 0);
  for (const auto& [key, json] : after) add(*json, 1);
  std::vector<RateComparison> rates;
  for (const auto& [key, tally] : tallies) {
    RateComparison rate;
    rate.program = tally.program;
    rate.scenario = tally.scenario;
    rate.sweep = tally.sweep;
    rate.baseline = WilsonInterval(tally.successes[0], tally.trials[0]);
    rate.current = WilsonInterval(tally.successes[1], tally.trials[1]);
    rate.verdict = batch::CompareRates(rate.baseline, rate.current);
    rates.push_back(std::move(rate));
  }
  return rates;
}

std::string RateGroupText(const RateComparison& rate) {
  std::string text = rate.program + "  " + rate.scenario;
  if (rate.sweep.is_object()) text += SweepText(rate.sweep);
  return text;
}

nlohmann::ordered_json RateJson(const RateInterval& rate) {
  return {{"successes", rate.successes}, {"jobs", rate.trials}, {"low", rate.low}, {"high", rate.high}};
}

}  // namespace

std::string_view ChangeName(Change change) {
  switch (change) {
    case Change::kUnchanged:
      return "unchanged";
    case Change::kChanged:
      return "changed";
    case Change::kImproved:
      return "improved";
    case Change::kRegressed:
      return "regressed";
    case Change::kAdded:
      return "added";
    case Change::kRemoved:
      return "removed";
  }
  return "unknown";
}

std::optional<Comparison> CompareBatches(const fs::path& baseline, const fs::path& current,
                                         std::string& error) {
  std::optional<BatchDir> before = LoadBatchDir(baseline, error);
  if (!before) return std::nullopt;
  std::optional<BatchDir> after = LoadBatchDir(current, error);
  if (!after) return std::nullopt;

  Comparison comparison;
  const auto keyed_before = Keyed(*before);
  const auto keyed_after = Keyed(*after);
  std::map<std::string, const Record*> after_by_key;
  for (const auto& [key, record] : keyed_after) after_by_key.emplace(key, record);
  std::set<std::string> matched;
  for (const auto& [key, record] : keyed_before) {
    JobComparison job = FromRecord(*record);
    job.baseline = *record;
    auto found = after_by_key.find(key);
    if (found == after_by_key.end()) {
      job.change = Change::kRemoved;
    } else {
      job.current = *found->second;
      matched.insert(key);
      Describe(job);
    }
    comparison.jobs.push_back(std::move(job));
  }
  for (const auto& [key, record] : keyed_after) {
    if (matched.contains(key)) continue;
    JobComparison job = FromRecord(*record);
    job.current = *record;
    job.change = Change::kAdded;
    comparison.jobs.push_back(std::move(job));
  }
  comparison.rates = RateComparisons(keyed_before, keyed_after);
  for (const RateComparison& rate : comparison.rates) {
    comparison.rates_regressed += rate.verdict < 0;
    comparison.rates_improved += rate.verdict > 0;
  }
  for (const JobComparison& job : comparison.jobs) {
    switch (job.change) {
      case Change::kUnchanged:
        ++comparison.unchanged;
        break;
      case Change::kChanged:
        ++comparison.changed;
        break;
      case Change::kImproved:
        ++comparison.improved;
        break;
      case Change::kRegressed:
        ++comparison.regressed;
        break;
      case Change::kAdded:
        ++comparison.added;
        break;
      case Change::kRemoved:
        ++comparison.removed;
        break;
    }
  }
  return comparison;
}

std::string ComparisonTable(const Comparison& comparison, bool all) {
  std::string table;
  for (const JobComparison& job : comparison.jobs) {
    if (!all && job.change == Change::kUnchanged) continue;
    std::string name(ChangeName(job.change));
    for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    table += fmt::format("{:<10} {}  {}  seed {}{}\n", name, job.program, job.scenario, job.seed,
                         SweepText(job.sweep));
    std::vector<std::string> details;
    details.insert(details.end(), job.regressions.begin(), job.regressions.end());
    details.insert(details.end(), job.improvements.begin(), job.improvements.end());
    details.insert(details.end(), job.other_changes.begin(), job.other_changes.end());
    if (!job.edges_lost.empty())
      details.push_back("edges no longer taken: " + fmt::format("{}", fmt::join(job.edges_lost, ", ")));
    if (!job.edges_gained.empty())
      details.push_back("edges newly taken: " + fmt::format("{}", fmt::join(job.edges_gained, ", ")));
    const size_t counted = job.edges.size() - job.edges_lost.size() - job.edges_gained.size();
    if (counted > 0) {
      std::vector<std::string> counts;
      for (const auto& [edge, delta] : job.edges) {
        if (delta.baseline > 0 && delta.current > 0)
          counts.push_back(fmt::format("{} {} -> {}", edge, delta.baseline, delta.current));
      }
      details.push_back("edge counts: " + fmt::format("{}", fmt::join(counts, ", ")));
    }
    if (job.change == Change::kRemoved) details.push_back("only in the baseline");
    if (job.change == Change::kAdded) details.push_back("only in the new folder");
    for (const std::string& detail : details) table += "           " + detail + "\n";
  }
  int overlapping = 0;
  for (const RateComparison& rate : comparison.rates) {
    if (rate.verdict == 0) ++overlapping;
    if (!all && rate.verdict == 0) continue;
    const std::string_view name = rate.verdict < 0   ? "RATE REGRESSED"
                                  : rate.verdict > 0 ? "RATE IMPROVED"
                                                     : "RATE SAME";
    table += fmt::format("{:<15} {}\n                success {} -> {}\n", name, RateGroupText(rate),
                         RateText(rate.baseline), RateText(rate.current));
  }
  table += fmt::format(
      "{} success rates: {} regressed, {} improved, {} overlap the baseline's (95 % Wilson intervals)\n",
      comparison.rates.size(), comparison.rates_regressed, comparison.rates_improved, overlapping);
  table += fmt::format("{} jobs: {} regressed, {} improved, {} changed, {} unchanged, {} added, {} removed\n",
                       comparison.jobs.size(), comparison.regressed, comparison.improved, comparison.changed,
                       comparison.unchanged, comparison.added, comparison.removed);
  return table;
}

nlohmann::ordered_json ComparisonJson(const Comparison& comparison) {
  nlohmann::ordered_json json;
  json["summary"] = {{"jobs", comparison.jobs.size()},
                     {"regressed", comparison.regressed},
                     {"improved", comparison.improved},
                     {"changed", comparison.changed},
                     {"unchanged", comparison.unchanged},
                     {"added", comparison.added},
                     {"removed", comparison.removed},
                     {"rates_regressed", comparison.rates_regressed},
                     {"rates_improved", comparison.rates_improved}};
  json["jobs"] = nlohmann::ordered_json::array();
  for (const JobComparison& job : comparison.jobs) {
    nlohmann::ordered_json item;
    item["change"] = ChangeName(job.change);
    item["program"] = job.program;
    item["scenario"] = job.scenario;
    item["seed"] = job.seed;
    item["sweep"] = job.sweep;
    item["baseline"] = Brief(job.baseline);
    item["new"] = Brief(job.current);
    item["regressions"] = job.regressions;
    item["improvements"] = job.improvements;
    item["changes"] = job.other_changes;
    nlohmann::ordered_json edges = nlohmann::ordered_json::object();
    for (const auto& [edge, delta] : job.edges) edges[edge] = {delta.baseline, delta.current};
    item["edges"] = edges;
    item["edges_lost"] = job.edges_lost;
    item["edges_gained"] = job.edges_gained;
    json["jobs"].push_back(std::move(item));
  }
  json["rates"] = nlohmann::ordered_json::array();
  for (const RateComparison& rate : comparison.rates) {
    json["rates"].push_back({{"program", rate.program},
                             {"scenario", rate.scenario},
                             {"sweep", rate.sweep},
                             {"baseline", RateJson(rate.baseline)},
                             {"new", RateJson(rate.current)},
                             {"verdict", rate.verdict < 0   ? "regressed"
                                         : rate.verdict > 0 ? "improved"
                                                            : "overlap"}});
  }
  return json;
}

}  // namespace roboflow::batch
