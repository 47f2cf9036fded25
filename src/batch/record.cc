// Result records and results.jsonl.

#include "roboflow/batch/record.h"

#include <fcntl.h>
#include <string.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <system_error>

#include <fmt/format.h>

#include "durable.h"
#include "roboflow/core/version.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::string_view, 5> kStatuses = {"ok", "timeout", "sim_error", "error", "crash"};

// The §4 fields in the spec's order.
constexpr std::array<std::string_view, 20> kRecordFields = {
    "job",    "suite",    "program",  "scenario",    "seed",     "sweep",     "status",
    "result", "goal",     "expected", "transitions", "sim_time", "wall_time", "steps",
    "edges",  "outcomes", "error",    "versions",    "trace",    "worker"};

std::string SignalName(int signal) {
  const char* abbreviation = sigabbrev_np(signal);
  return abbreviation != nullptr ? fmt::format("SIG{}", abbreviation) : fmt::format("signal {}", signal);
}

std::string WithLogTail(std::string message, const std::string& tail) {
  if (tail.empty()) return message + "; worker.log is empty";
  return message + "; last lines of worker.log:\n" + tail;
}

const Record* Field(const Record& record, std::string_view key) {
  if (!record.is_object()) return nullptr;
  auto found = record.find(std::string(key));
  if (found == record.end() || found->is_null()) return nullptr;
  return &*found;
}

[[noreturn]] void Fail(const std::string& what, const fs::path& path) {
  throw std::system_error(errno, std::generic_category(), what + " " + path.string());
}

}  // namespace

bool IsStatus(std::string_view status) {
  for (std::string_view known : kStatuses) {
    if (status == known) return true;
  }
  return false;
}

Record SweepJson(const std::optional<double>& similarity) {
  Record sweep = Record::object();
  if (similarity) sweep["similarity"] = *similarity;
  return sweep;
}

Record MakeRecord(const Job& job, std::string_view suite, const WorkerOutcome& outcome) {
  const Record worker = outcome.result && outcome.result->is_object() ? *outcome.result : Record::object();
  auto from_worker = [&worker](std::string_view key, Record fallback) {
    const Record* value = Field(worker, key);
    return value != nullptr ? *value : fallback;
  };

  // Who decides the status: the batch when the worker did not finish
  // properly, the worker otherwise.
  std::optional<std::string> override_status;
  std::string override_error;
  const std::optional<std::string> worker_status = StringField(worker, "status");
  if (outcome.timed_out) {
    override_status = "timeout";
    override_error =
        WithLogTail(fmt::format("wall-clock limit of {} s (--timeout) exceeded: the batch killed the worker",
                                FormatNumber(outcome.timeout_s)),
                    outcome.log_tail);
  } else if (outcome.signal) {
    override_status = "crash";
    override_error = WithLogTail(
        fmt::format("worker died from {} ({})", SignalName(*outcome.signal), strsignal(*outcome.signal)),
        outcome.log_tail);
  } else if (!outcome.result) {
    const int code = outcome.exit_code.value_or(-1);
    // Codes 2..4 are the command's own verdicts on its input (cli.md): an
    // error it understood. Anything else without a result is a crash.
    override_status = code >= 2 && code <= 4 ? "error" : "crash";
    override_error = WithLogTail(fmt::format("worker exited with code {} without a usable result.json ({})",
                                             code, outcome.result_error),
                                 outcome.log_tail);
  } else if (!worker_status || !IsStatus(*worker_status)) {
    override_status = "error";
    override_error = fmt::format("worker's result.json has no valid status (got {})",
                                 worker.contains("status") ? worker["status"].dump() : "none");
  }

  Record record;
  record["job"] = job.id;
  record["suite"] = suite;
  record["program"] = job.program;
  record["scenario"] = job.scenario;
  record["seed"] = job.seed;
  record["sweep"] = SweepJson(job.similarity);
  record["status"] = override_status ? *override_status : *worker_status;
  record["result"] = from_worker("result", nullptr);
  record["goal"] = from_worker("goal", nullptr);
  if (override_status) {
    record["expected"] = job.has_expectation ? Record(false) : Record(nullptr);
  } else {
    record["expected"] = from_worker("expected", nullptr);
  }
  record["transitions"] = from_worker("transitions", nullptr);
  record["sim_time"] = from_worker("sim_time", nullptr);
  record["wall_time"] = from_worker("wall_time", outcome.wall_time);
  record["steps"] = from_worker("steps", nullptr);
  record["edges"] = from_worker("edges", Record::object());
  record["outcomes"] = from_worker("outcomes", Record::object());
  record["error"] = override_status ? Record(override_error) : from_worker("error", nullptr);
  record["versions"] = from_worker(
      "versions", Record{{"roboflow", core::RoboflowVersion()}, {"mujoco", core::MujocoVersion()}});
  record["trace"] = outcome.has_trace ? Record("jobs/" + job.id + "/trace.jsonl") : Record(nullptr);
  Record process;
  process["exit_code"] = outcome.exit_code ? Record(*outcome.exit_code) : Record(nullptr);
  process["signal"] = outcome.signal ? Record(*outcome.signal) : Record(nullptr);
  process["log"] = "jobs/" + job.id + "/worker.log";
  record["worker"] = process;
  // Whatever else the worker reported follows, unchanged.
  for (auto it = worker.begin(); it != worker.end(); ++it) {
    bool known = false;
    for (std::string_view field : kRecordFields) known = known || it.key() == field;
    if (!known) record[it.key()] = it.value();
  }
  return record;
}

std::string RecordLine(const Record& record) {
  // Invalid UTF-8 (e.g. from a worker's log) becomes U+FFFD instead of
  // throwing: a record is always written.
  return record.dump(-1, ' ', false, Record::error_handler_t::replace);
}

ResultsFile ReadResults(const fs::path& file, bool repair) {
  ResultsFile results;
  std::error_code error;
  if (!fs::exists(file, error)) return results;
  const std::string text = durable::ReadFile(file);
  const size_t last_newline = text.rfind('\n');
  const size_t complete = last_newline == std::string::npos ? 0 : last_newline + 1;
  results.torn_bytes = text.size() - complete;
  if (repair && results.torn_bytes > 0) {
    if (::truncate(file.c_str(), static_cast<off_t>(complete)) != 0) Fail("cannot repair", file);
    durable::Sync(file);
  }
  size_t begin = 0;
  int line = 0;
  while (begin < complete) {
    const size_t end = text.find('\n', begin);
    ++line;
    const std::string_view content(text.data() + begin, end - begin);
    begin = end + 1;
    if (content.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    Record record = Record::parse(content, nullptr, false);
    if (record.is_discarded() || !record.is_object() || !StringField(record, "job")) {
      results.problems.push_back(fmt::format(
          "{}:{}: not a result record (a JSON object with a job id); ignored", file.string(), line));
      continue;
    }
    results.records.push_back(std::move(record));
  }
  return results;
}

void AppendRecord(const fs::path& file, const Record& record) {
  const std::string line = RecordLine(record) + "\n";
  std::error_code error;
  const bool existed = fs::exists(file, error);
  const int fd = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) Fail("cannot open", file);
  size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd, line.data() + written, line.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      ::close(fd);
      errno = saved;
      Fail("cannot append to", file);
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) Fail("cannot fsync", file);
  if (!existed) durable::Sync(file.parent_path().empty() ? fs::path(".") : file.parent_path());
}

std::optional<std::string> StringField(const Record& record, std::string_view key) {
  const Record* value = Field(record, key);
  if (value == nullptr || !value->is_string()) return std::nullopt;
  return value->get<std::string>();
}

std::optional<bool> BoolField(const Record& record, std::string_view key) {
  const Record* value = Field(record, key);
  if (value == nullptr || !value->is_boolean()) return std::nullopt;
  return value->get<bool>();
}

std::optional<double> NumberField(const Record& record, std::string_view key) {
  const Record* value = Field(record, key);
  if (value == nullptr || !value->is_number()) return std::nullopt;
  return value->get<double>();
}

bool RecordFailed(const Record& record) {
  return StringField(record, "status").value_or("") != "ok" || BoolField(record, "expected") == false;
}

}  // namespace roboflow::batch
