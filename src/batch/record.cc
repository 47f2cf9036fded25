// Result records and results.jsonl.

#include "roboflow/batch/record.h"

#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "durable.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/core/version.h"
#include "roboflow/record/run_record.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;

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

bool IsStatus(std::string_view status) { return record::ParseRunStatus(status).has_value(); }

Record SweepJson(const scenario::SweepPoint& sweep) { return record::SweepJson(sweep); }

Record MakeRecord(const Job& job, std::string_view suite, const WorkerOutcome& outcome) {
  const record::ParsedRecord worker = outcome.result && outcome.result->is_object()
                                          ? record::FromJson(*outcome.result)
                                          : record::ParsedRecord{};
  // Who decides the status: the batch when the worker did not finish
  // properly, the worker otherwise.
  std::optional<record::RunStatus> override_status;
  std::string override_error;
  if (outcome.timed_out) {
    override_status = record::RunStatus::kTimeout;
    override_error =
        WithLogTail(fmt::format("wall-clock limit of {} s (--timeout) exceeded: the batch killed the worker",
                                record::FormatNumber(outcome.timeout_s)),
                    outcome.log_tail);
  } else if (outcome.signal) {
    override_status = record::RunStatus::kCrash;
    override_error = WithLogTail(
        fmt::format("worker died from {} ({})", SignalName(*outcome.signal), strsignal(*outcome.signal)),
        outcome.log_tail);
  } else if (!outcome.result && outcome.exit_code == core::kExitOutOfMemory) {
    override_status = record::RunStatus::kOutOfMemory;
    override_error = WithLogTail(outcome.memory_limit_mb
                                     ? fmt::format("worker ran out of memory under --memory-limit {} MB",
                                                   record::FormatNumber(*outcome.memory_limit_mb))
                                     : std::string("worker ran out of memory"),
                                 outcome.log_tail);
  } else if (!outcome.result) {
    const int code = outcome.exit_code.value_or(-1);
    // Codes 2..4 are the command's own verdicts on its input (cli.md): an
    // error it understood. Anything else without a result is a crash.
    override_status = code >= 2 && code <= 4 ? record::RunStatus::kError : record::RunStatus::kCrash;
    override_error = WithLogTail(fmt::format("worker exited with code {} without a usable result.json ({})",
                                             code, outcome.result_error),
                                 outcome.log_tail);
  } else if (!worker.status_valid) {
    override_status = record::RunStatus::kError;
    override_error =
        fmt::format("worker's result.json has no valid status (got {})",
                    outcome.result->contains("status") ? (*outcome.result)["status"].dump() : "none");
  } else if (!worker.ok()) {
    override_status = record::RunStatus::kError;
    override_error =
        fmt::format("worker's result.json is not a result record: {}", fmt::join(worker.problems, "; "));
  }

  // The worker's fields, the job's where the batch knows better.
  record::RunRecord r = worker.record;
  r.job = job.id;
  r.suite = std::string(suite);
  r.program = job.program;
  r.scenario = job.scenario;
  r.seed = job.seed;
  r.sweep = job.sweep;
  if (override_status) {
    r.status = *override_status;
    r.expected = job.has_expectation ? std::optional<bool>(false) : std::nullopt;
    r.error = override_error;
  }
  if (!r.wall_time) r.wall_time = outcome.wall_time;
  if (!r.versions) r.versions = record::Versions{core::RoboflowVersion(), core::MujocoVersion()};
  r.trace = outcome.has_trace ? std::optional<std::string>("jobs/" + job.id + "/trace.jsonl") : std::nullopt;
  r.worker = record::WorkerInfo{outcome.exit_code, outcome.signal, "jobs/" + job.id + "/worker.log"};
  if (!outcome.started.empty()) r.started = outcome.started;
  if (!outcome.host.empty()) r.host = outcome.host;
  if (outcome.max_rss_mb) r.max_rss_mb = std::round(*outcome.max_rss_mb * 10.0) / 10.0;
  return record::ToJson(r);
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
    if (record.is_discarded() || !record.is_object() || !JobIdOf(record)) {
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
  struct stat before {};
  if (::fstat(fd, &before) != 0) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    Fail("cannot stat", file);
  }
  size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd, line.data() + written, line.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      // A full disk (ENOSPC) or a file size limit (EFBIG) can take part of
      // the line: cut it off, so the file keeps only whole records and the
      // rerun finds the job's folder to adopt.
      if (written > 0 && ::ftruncate(fd, before.st_size) == 0) ::fsync(fd);
      ::close(fd);
      errno = saved;
      Fail("cannot append to", file);
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) Fail("cannot fsync", file);
  if (!existed) durable::Sync(file.parent_path().empty() ? fs::path(".") : file.parent_path());
}

std::optional<std::string> JobIdOf(const Record& record) {
  const Record* job = Field(record, "job");
  if (job == nullptr || !job->is_string()) return std::nullopt;
  return job->get<std::string>();
}

bool RecordFailed(const Record& record) { return record::Failed(record::FromJson(record).record); }

}  // namespace roboflow::batch
