// The result record, typed (docs/scenarios.md "Result record").

#include "roboflow/record/run_record.h"

#include <algorithm>
#include <array>

#include <fmt/format.h>

namespace roboflow::record {
namespace {

using nlohmann::ordered_json;

constexpr std::array<std::pair<RunStatus, std::string_view>, 6> kStatusNames = {{
    {RunStatus::kOk, "ok"},
    {RunStatus::kTimeout, "timeout"},
    {RunStatus::kSimError, "sim_error"},
    {RunStatus::kError, "error"},
    {RunStatus::kCrash, "crash"},
    {RunStatus::kOutOfMemory, "out_of_memory"},
}};

template <typename T>
ordered_json OrNull(const std::optional<T>& value) {
  return value ? ordered_json(*value) : ordered_json(nullptr);
}

ordered_json CountsJson(const Counts& counts) {
  ordered_json object = ordered_json::object();
  for (const auto& [key, count] : counts) object[key] = count;
  return object;
}

// Reads the fields of one JSON object, noting every value of the wrong type.
class FieldReader {
 public:
  explicit FieldReader(std::vector<std::string>& problems) : problems_(problems) {}

  void Wrong(std::string_view key, const ordered_json& value, std::string_view want) {
    problems_.push_back(fmt::format("`{}` is {}, not {}", key, value.dump(), want));
  }

  void String(std::string_view key, const ordered_json& value, std::string& out) {
    if (value.is_string()) {
      out = value.get<std::string>();
    } else if (!value.is_null()) {
      Wrong(key, value, "a string");
    }
  }
  void String(std::string_view key, const ordered_json& value, std::optional<std::string>& out) {
    if (value.is_string()) {
      out = value.get<std::string>();
    } else if (!value.is_null()) {
      Wrong(key, value, "a string");
    }
  }
  template <typename Int>
  void Integer(std::string_view key, const ordered_json& value, std::optional<Int>& out) {
    if (value.is_number_integer()) {
      out = value.get<Int>();
    } else if (!value.is_null()) {
      Wrong(key, value, "an integer");
    }
  }
  void Unsigned(std::string_view key, const ordered_json& value, std::optional<std::uint64_t>& out) {
    if (value.is_number_unsigned()) {
      out = value.get<std::uint64_t>();
    } else if (!value.is_null()) {
      Wrong(key, value, "a non-negative integer");
    }
  }
  void Number(std::string_view key, const ordered_json& value, std::optional<double>& out) {
    if (value.is_number()) {
      out = value.get<double>();
    } else if (!value.is_null()) {
      Wrong(key, value, "a number");
    }
  }
  void Bool(std::string_view key, const ordered_json& value, std::optional<bool>& out) {
    if (value.is_boolean()) {
      out = value.get<bool>();
    } else if (!value.is_null()) {
      Wrong(key, value, "true or false");
    }
  }
  void CountsOf(std::string_view key, const ordered_json& value, Counts& out) {
    if (value.is_null()) return;
    if (!value.is_object()) return Wrong(key, value, "an object of counts");
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (!it.value().is_number_integer()) return Wrong(key, value, "an object of counts");
      out.emplace_back(it.key(), it.value().get<std::int64_t>());
    }
  }

 private:
  std::vector<std::string>& problems_;
};

}  // namespace

std::string_view RunStatusName(RunStatus status) {
  for (const auto& [known, name] : kStatusNames) {
    if (known == status) return name;
  }
  return "error";
}

std::optional<RunStatus> ParseRunStatus(std::string_view name) {
  for (const auto& [status, known] : kStatusNames) {
    if (known == name) return status;
  }
  return std::nullopt;
}

std::string_view ResultName(scenario::ProgramResult result) {
  return result == scenario::ProgramResult::kSuccess ? "success" : "failure";
}

std::string_view GoalName(scenario::GoalResult goal) {
  return goal == scenario::GoalResult::kPass ? "pass" : "fail";
}

ordered_json SweepJson(const scenario::SweepPoint& point) {
  ordered_json sweep = ordered_json::object();
  for (scenario::SweepQuantity quantity : scenario::kSweepQuantities) {
    if (point[quantity]) sweep[std::string(scenario::SweepKey(quantity))] = *point[quantity];
  }
  return sweep;
}

ordered_json ToJson(const RunRecord& r) {
  ordered_json json;
  json["job"] = r.job;
  json["suite"] = OrNull(r.suite);
  json["program"] = r.program;
  json["scenario"] = r.scenario;
  json["seed"] = r.seed;
  json["sweep"] = SweepJson(r.sweep);
  json["status"] = RunStatusName(r.status);
  json["result"] = r.result ? ordered_json(ResultName(*r.result)) : ordered_json(nullptr);
  json["goal"] = r.goal ? ordered_json(GoalName(*r.goal)) : ordered_json(nullptr);
  json["expected"] = OrNull(r.expected);
  json["transitions"] = OrNull(r.transitions);
  json["sim_time"] = OrNull(r.sim_time);
  json["wall_time"] = OrNull(r.wall_time);
  json["steps"] = OrNull(r.steps);
  json["edges"] = CountsJson(r.edges);
  json["outcomes"] = CountsJson(r.outcomes);
  json["error"] = OrNull(r.error);
  json["versions"] = r.versions
                         ? ordered_json{{"roboflow", r.versions->roboflow}, {"mujoco", r.versions->mujoco}}
                         : ordered_json(nullptr);
  json["trace"] = OrNull(r.trace);
  if (r.worker) {
    ordered_json worker;
    worker["exit_code"] = OrNull(r.worker->exit_code);
    worker["signal"] = OrNull(r.worker->signal);
    worker["log"] = r.worker->log;
    json["worker"] = worker;
  }
  if (r.started) json["started"] = *r.started;
  if (r.host) json["host"] = *r.host;
  if (r.max_rss_mb) json["max_rss_mb"] = *r.max_rss_mb;
  if (r.scenario_seed) json["scenario_seed"] = *r.scenario_seed;
  if (r.sensor) json["sensor"] = *r.sensor;
  if (r.goal_checks) json["goal_checks"] = *r.goal_checks;
  if (r.events) json["events"] = *r.events;
  if (r.images) json["images"] = *r.images;
  if (r.video) json["video"] = *r.video;
  for (auto it = r.extra.begin(); it != r.extra.end(); ++it) json[it.key()] = it.value();
  return json;
}

ParsedRecord FromJson(const ordered_json& json) {
  ParsedRecord parsed;
  RunRecord& r = parsed.record;
  if (!json.is_object()) {
    parsed.problems.push_back(fmt::format("{} is not a JSON object", json.dump()));
    return parsed;
  }
  FieldReader read(parsed.problems);
  bool has_status = false;
  for (auto it = json.begin(); it != json.end(); ++it) {
    const std::string& key = it.key();
    const ordered_json& value = it.value();
    if (key == "job") {
      read.String(key, value, r.job);
    } else if (key == "suite") {
      read.String(key, value, r.suite);
    } else if (key == "program") {
      read.String(key, value, r.program);
    } else if (key == "scenario") {
      read.String(key, value, r.scenario);
    } else if (key == "seed") {
      std::optional<std::uint64_t> seed;
      read.Unsigned(key, value, seed);
      r.seed = seed.value_or(0);
    } else if (key == "sweep") {
      if (value.is_null()) continue;
      if (!value.is_object()) {
        read.Wrong(key, value, "an object");
        continue;
      }
      for (auto sweep = value.begin(); sweep != value.end(); ++sweep) {
        const auto quantity = std::find_if(
            scenario::kSweepQuantities.begin(), scenario::kSweepQuantities.end(),
            [&](scenario::SweepQuantity known) { return scenario::SweepKey(known) == sweep.key(); });
        if (quantity != scenario::kSweepQuantities.end()) {
          read.Number("sweep." + sweep.key(), sweep.value(), r.sweep[*quantity]);
        } else {
          parsed.problems.push_back(fmt::format("`sweep` has an unknown parameter '{}'", sweep.key()));
        }
      }
    } else if (key == "status") {
      has_status = true;
      const std::optional<RunStatus> status =
          value.is_string() ? ParseRunStatus(value.get<std::string>()) : std::nullopt;
      if (status) {
        r.status = *status;
        parsed.status_valid = true;
      } else {
        read.Wrong(key, value, "one of ok, timeout, sim_error, error, crash");
      }
    } else if (key == "result") {
      if (value == "success") {
        r.result = scenario::ProgramResult::kSuccess;
      } else if (value == "failure") {
        r.result = scenario::ProgramResult::kFailure;
      } else if (!value.is_null()) {
        read.Wrong(key, value, "success, failure or null");
      }
    } else if (key == "goal") {
      if (value == "pass") {
        r.goal = scenario::GoalResult::kPass;
      } else if (value == "fail") {
        r.goal = scenario::GoalResult::kFail;
      } else if (!value.is_null()) {
        read.Wrong(key, value, "pass, fail or null");
      }
    } else if (key == "expected") {
      read.Bool(key, value, r.expected);
    } else if (key == "transitions") {
      read.Integer(key, value, r.transitions);
    } else if (key == "sim_time") {
      read.Number(key, value, r.sim_time);
    } else if (key == "wall_time") {
      read.Number(key, value, r.wall_time);
    } else if (key == "steps") {
      read.Integer(key, value, r.steps);
    } else if (key == "edges") {
      read.CountsOf(key, value, r.edges);
    } else if (key == "outcomes") {
      read.CountsOf(key, value, r.outcomes);
    } else if (key == "error") {
      read.String(key, value, r.error);
    } else if (key == "versions") {
      if (value.is_null()) continue;
      if (!value.is_object() || value.size() != 2 || !value.contains("roboflow") ||
          !value.contains("mujoco") || !value["roboflow"].is_string() || !value["mujoco"].is_string()) {
        read.Wrong(key, value, "{roboflow, mujoco}");
        continue;
      }
      r.versions = Versions{value["roboflow"].get<std::string>(), value["mujoco"].get<std::string>()};
    } else if (key == "trace") {
      read.String(key, value, r.trace);
    } else if (key == "worker") {
      if (value.is_null()) continue;
      if (!value.is_object()) {
        read.Wrong(key, value, "an object");
        continue;
      }
      WorkerInfo worker;
      for (auto field = value.begin(); field != value.end(); ++field) {
        if (field.key() == "exit_code") {
          read.Integer("worker.exit_code", field.value(), worker.exit_code);
        } else if (field.key() == "signal") {
          read.Integer("worker.signal", field.value(), worker.signal);
        } else if (field.key() == "log") {
          read.String("worker.log", field.value(), worker.log);
        } else {
          parsed.problems.push_back(fmt::format("`worker` has an unknown field '{}'", field.key()));
        }
      }
      r.worker = std::move(worker);
    } else if (key == "started") {
      read.String(key, value, r.started);
    } else if (key == "host") {
      read.String(key, value, r.host);
    } else if (key == "max_rss_mb") {
      read.Number(key, value, r.max_rss_mb);
    } else if (key == "scenario_seed") {
      read.Unsigned(key, value, r.scenario_seed);
    } else if (key == "sensor") {
      read.String(key, value, r.sensor);
    } else if (key == "goal_checks") {
      if (!value.is_null()) r.goal_checks = value;
    } else if (key == "events") {
      if (!value.is_null()) r.events = value;
    } else if (key == "images") {
      read.String(key, value, r.images);
    } else if (key == "video") {
      read.String(key, value, r.video);
    } else {
      r.extra[key] = value;
    }
  }
  if (!has_status) parsed.problems.push_back("`status` is missing");
  return parsed;
}

bool Failed(const RunRecord& record) { return record.status != RunStatus::kOk || record.expected == false; }

}  // namespace roboflow::record
