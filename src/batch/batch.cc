// The batch coordinator: plans the suite, skips finished jobs, runs the rest
// in a pool of worker processes and records each as it ends.

#include "roboflow/batch/batch.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <ctime>
#include <map>
#include <set>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "durable.h"
#include "roboflow/batch/output.h"
#include "roboflow/batch/process.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/record/run_record.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::string_view kTempPrefix = ".tmp-";

// The batch was asked to stop (ProcessPool::interrupted) and did.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal_number, const std::string& message)
      : std::runtime_error(message), signal(signal_number) {}
  int signal;
};
constexpr int kLogTailLines = 20;
constexpr std::size_t kLogTailBytes = 4096;
// How often a live progress line is redrawn while no job ends.
constexpr std::chrono::milliseconds kTick{250};

// An exclusive flock on DIR/.lock for the batch's lifetime, so that two
// coordinators never append to one results.jsonl. The kernel drops it when
// the process dies, however it dies.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir) {
    const fs::path file = dir / ".lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "cannot open " + file.string());
    held_ = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_ = -1;
  bool held_ = false;
};

// A job's folder as its worker left it, read back into a WorkerOutcome.
WorkerOutcome ReadOutcome(const fs::path& folder, const ProcessExit& exit, std::optional<double> timeout_s) {
  WorkerOutcome outcome;
  outcome.exit_code = exit.exit_code;
  outcome.signal = exit.timed_out ? std::nullopt : exit.signal;
  outcome.timed_out = exit.timed_out;
  outcome.timeout_s = timeout_s.value_or(0.0);
  outcome.wall_time = exit.wall_time;
  outcome.max_rss_mb = exit.max_rss_mb;
  std::error_code error;
  const fs::path result = folder / "result.json";
  if (fs::is_regular_file(result, error)) {
    std::string text;
    try {
      text = durable::ReadFile(result);
    } catch (const std::exception& exception) {
      outcome.result_error = exception.what();
    }
    Record parsed = Record::parse(text, nullptr, false);
    if (parsed.is_discarded()) {
      outcome.result_error = "result.json is not valid JSON";
    } else if (!parsed.is_object()) {
      outcome.result_error = "result.json is not a JSON object";
    } else {
      outcome.result = std::move(parsed);
    }
  } else {
    outcome.result_error = "no result.json";
  }
  outcome.has_trace = fs::is_regular_file(folder / "trace.jsonl", error);
  outcome.log_tail = durable::ReadTail(folder / "worker.log", kLogTailLines, kLogTailBytes);
  return outcome;
}

// Now, UTC, ISO 8601 to the millisecond: "2026-12-21T14:52:07.123Z".
std::string UtcNow() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  ::gmtime_r(&seconds, &utc);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:03}Z", utc.tm_year + 1900, utc.tm_mon + 1,
                     utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, millis);
}

std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "";
  return name;
}

std::string Clock2(double seconds) {
  const long long total = static_cast<long long>(seconds + 0.5);
  if (total >= 3600) return fmt::format("{}:{:02}:{:02}", total / 3600, total / 60 % 60, total % 60);
  return fmt::format("{:02}:{:02}", total / 60, total % 60);
}

class Coordinator {
 public:
  Coordinator(const BatchOptions& options, const ProgressCallback& progress)
      : options_(options), progress_(progress), out_(fs::absolute(options.out).lexically_normal()) {}

  BatchSummary Run() {
    PlanResult planned = PlanSuite(options_.suite);
    summary_.diagnostics = planned.diagnostics;
    if (!planned.plan) {
      summary_.exit_code = core::kExitBadInput;
      return summary_;
    }
    manifest_.plan = std::move(*planned.plan);
    manifest_.shard = options_.shard;
    summary_.suite = manifest_.plan.suite;
    jobs_ = ScopeJobs(manifest_);
    summary_.total = static_cast<int>(jobs_.size());

    // A folder it may not write into (read-only, another user's) is said
    // so, in those words, before anything runs.
    std::error_code cannot;
    fs::create_directories(out_ / "jobs", cannot);
    if (cannot) {
      throw std::runtime_error(fmt::format("cannot write into the output folder {}: {}", out_.string(),
                                           std::generic_category().message(cannot.value())));
    }
    FolderLock lock(out_);
    if (!lock.held()) {
      summary_.exit_code = core::kExitBadCommandLine;
      summary_.error =
          fmt::format("{} is in use by another roboflow batch (its .lock is held)", options_.out.string());
      return summary_;
    }
    durable::WriteFile(out_ / "suite.yaml", ManifestYaml(manifest_));
    LoadRecords();
    RemoveTemporaryFolders();
    Adopt();

    std::vector<const Job*> pending;
    for (const Job& job : jobs_) {
      if (!records_.contains(job.id)) pending.push_back(&job);
    }
    to_run_ = static_cast<int>(pending.size());
    start_ = Clock::now();
    Report(nullptr, nullptr);
    RunPending(pending);

    WriteOutputs(out_, manifest_, jobs_, records_);
    std::vector<std::pair<std::string, double>> memory;
    for (const Job& job : jobs_) {
      auto found = records_.find(job.id);
      if (found == records_.end()) continue;
      (RecordFailed(found->second) ? summary_.failed : summary_.ok)++;
      const auto rss = found->second.find("max_rss_mb");
      if (rss != found->second.end() && rss->is_number()) memory.emplace_back(job.id, rss->get<double>());
    }
    summary_.memory = PeakMemoryOf(memory);
    summary_.exit_code = summary_.failed > 0 ? core::kExitCheckFailed : core::kExitOk;
    return summary_;
  }

 private:
  fs::path ResultsPath() const { return out_ / "results.jsonl"; }
  fs::path JobsPath() const { return out_ / "jobs"; }

  void LoadRecords() {
    ResultsFile results = ReadResults(ResultsPath(), true);
    summary_.repaired_bytes = results.torn_bytes;
    if (results.torn_bytes > 0) {
      summary_.warnings.push_back(
          fmt::format("{}: cut a torn last line of {} bytes (the previous run was killed while appending)",
                      ResultsPath().string(), results.torn_bytes));
    }
    for (std::string& problem : results.problems) summary_.warnings.push_back(std::move(problem));
    std::set<std::string> ids;
    for (const Job& job : manifest_.plan.jobs) ids.insert(job.id);
    std::set<std::string> in_scope;
    for (const Job& job : jobs_) in_scope.insert(job.id);
    std::set<std::string> retry;
    for (Record& record : results.records) {
      const std::string id = *JobIdOf(record);
      if (!ids.contains(id)) {
        ++summary_.stale;
        continue;
      }
      if (in_scope.contains(id) && !records_.contains(id)) {
        if (options_.retry_failed && Broken(record)) {
          retry.insert(id);
          continue;
        }
        Keep(id, std::move(record));
        ++summary_.already_done;
      }
    }
    if (!retry.empty()) Forget(retry);
    summary_.retried = static_cast<int>(retry.size());
  }

  static bool Broken(const Record& record) {
    const record::RunStatus status = record::FromJson(record).record.status;
    return status == record::RunStatus::kCrash || status == record::RunStatus::kTimeout ||
           status == record::RunStatus::kError || status == record::RunStatus::kOutOfMemory;
  }

  // --retry-failed: the lines of `ids` leave results.jsonl, every other
  // line stays byte for byte; then their folders go, so that they are not
  // adopted back. A kill in between leaves a folder to adopt: the old
  // record, as before the retry.
  void Forget(const std::set<std::string>& ids) {
    const std::string text = durable::ReadFile(ResultsPath());
    std::string kept;
    size_t start = 0;
    while (start < text.size()) {
      const size_t end = std::min(text.find('\n', start), text.size());
      const std::string line = text.substr(start, end - start);
      start = end + 1;
      const Record record = Record::parse(line, nullptr, false);
      const std::optional<std::string> id =
          record.is_discarded() || !record.is_object() ? std::nullopt : JobIdOf(record);
      if (id && ids.contains(*id) && Broken(record)) continue;
      kept += line + '\n';
    }
    durable::WriteFile(ResultsPath(), kept);
    for (const std::string& id : ids) fs::remove_all(JobsPath() / id);
    durable::Sync(JobsPath());
  }

  // Folders of workers an earlier, killed coordinator left behind.
  void RemoveTemporaryFolders() {
    for (const fs::directory_entry& entry : fs::directory_iterator(JobsPath())) {
      if (entry.path().filename().string().starts_with(kTempPrefix)) fs::remove_all(entry.path());
    }
  }

  // A coordinator killed between renaming a job's folder into place and
  // appending its line leaves a finished job without a record; its
  // result.json was synced before the rename, so it is whole.
  void Adopt() {
    for (const Job& job : jobs_) {
      if (records_.contains(job.id)) continue;
      const fs::path file = JobsPath() / job.id / "result.json";
      std::error_code error;
      if (!fs::is_regular_file(file, error)) continue;
      Record record = Record::parse(durable::ReadFile(file), nullptr, false);
      if (record.is_discarded() || !record.is_object()) continue;
      const record::ParsedRecord parsed = record::FromJson(record);
      if (parsed.record.job != job.id || !parsed.status_valid) {
        continue;  // not a record this batch wrote: the job runs again
      }
      AppendRecord(ResultsPath(), record);
      Keep(job.id, std::move(record));
      ++summary_.adopted;
    }
  }

  std::vector<std::string> WorkerArguments(const Job& job, const fs::path& folder) const {
    std::vector<std::string> argv = options_.worker;
    argv.push_back(job.program_path.string());
    argv.push_back(job.scenario_path.string());
    argv.push_back("--seed");
    argv.push_back(std::to_string(job.seed));
    argv.push_back("--out");
    argv.push_back(folder.string());
    for (scenario::SweepQuantity quantity : scenario::kSweepQuantities) {
      if (!job.sweep[quantity]) continue;
      argv.emplace_back(record::SweepRunOption(quantity));
      argv.push_back(record::FormatNumber(*job.sweep[quantity]));
    }
    if (options_.images) argv.push_back("--images");
    if (options_.video != VideoJobs::kNone) argv.push_back("--video");
    return argv;
  }

  fs::path TemporaryFolder(const Job& job) const {
    return JobsPath() / fmt::format("{}{}-{}", kTempPrefix, job.id, ::getpid());
  }

  // Starts workers for pending jobs until every slot is busy.
  void FillSlots(ProcessPool& pool, const std::vector<const Job*>& pending, size_t& next) {
    while (pool.running() < static_cast<size_t>(std::max(options_.jobs, 1)) && next < pending.size()) {
      const Job& job = *pending[next];
      const fs::path folder = TemporaryFolder(job);
      fs::remove_all(folder);
      fs::create_directories(folder);
      ProcessSpec spec{WorkerArguments(job, folder), folder, folder / "worker.log", options_.memory_limit_mb};
      started_[pending[next]->id] = UtcNow();
      if (std::optional<std::string> error = pool.Start(static_cast<int>(next), spec, options_.worker_main))
        throw std::runtime_error(*error);
      ++next;
    }
  }

  void RunPending(const std::vector<const Job*>& pending) {
    ProcessPool pool(options_.timeout_s);
    size_t next = 0;
    while (next < pending.size() || pool.running() > 0) {
      FillSlots(pool, pending, next);
      const std::vector<ProcessExit> ended = pool.Wait(kTick);
      // A worker ended by SIGTERM, SIGINT or SIGHUP was stopped from
      // outside, not a crash of its job: a scheduler cancelling the task
      // (scancel) signals every process of it, and the worker often dies
      // before this process takes its own signal. The batch stops as if it
      // had been signalled itself; the job is not recorded, a rerun runs it.
      std::optional<int> stop_signal = pool.interrupted();
      std::vector<int> stopped;
      for (const ProcessExit& exit : ended) {
        if (!exit.timed_out && exit.signal && IsTerminationSignal(*exit.signal)) {
          stopped.push_back(exit.tag);
          if (!stop_signal) stop_signal = *exit.signal;
        }
      }
      // The freed slots get their next jobs before the ended ones are made
      // durable: Finish waits ~15 fsyncs per job (~85 ms on this disk), time
      // in which a worker can already run. A kill in between leaves the
      // states a kill anywhere leaves (docs/batch.md "The output folder").
      if (!ended.empty() && !stop_signal) FillSlots(pool, pending, next);
      for (const ProcessExit& exit : ended) {
        if (std::find(stopped.begin(), stopped.end(), exit.tag) == stopped.end())
          Finish(*pending[static_cast<size_t>(exit.tag)], exit);
      }
      if (stop_signal) Stop(pool, pending, *stop_signal, stopped);
      if (ended.empty()) Report(nullptr, nullptr);
    }
  }

  // A SIGTERM, SIGINT or SIGHUP (to this process, or one that ended the
  // workers `stopped`): the workers still running are killed and their
  // folders removed, as the stopped ones' are (they had not finished: a
  // rerun runs them), what finished stays recorded.
  [[noreturn]] void Stop(ProcessPool& pool, const std::vector<const Job*>& pending, int signal_number,
                         const std::vector<int>& stopped) {
    std::vector<int> running = pool.running_tags();
    pool.KillAll();
    running.insert(running.end(), stopped.begin(), stopped.end());
    for (int tag : running) {
      const Job& job = *pending[static_cast<size_t>(tag)];
      fs::remove_all(TemporaryFolder(job));
      started_.erase(job.id);
    }
    const char* name = sigabbrev_np(signal_number);
    throw Interrupted(signal_number,
                      fmt::format("interrupted by SIG{}: {} of {} jobs recorded in {}, {} stopped; run the "
                                  "same command again to run the rest",
                                  name != nullptr ? std::string(name) : std::to_string(signal_number),
                                  records_.size(), jobs_.size(), ResultsPath().string(), running.size()));
  }

  void Finish(const Job& job, const ProcessExit& exit) {
    const fs::path folder = TemporaryFolder(job);
    WorkerOutcome outcome = ReadOutcome(folder, exit, options_.timeout_s);
    outcome.started = started_[job.id];
    started_.erase(job.id);
    outcome.host = host_;
    outcome.memory_limit_mb = options_.memory_limit_mb;
    Record record = MakeRecord(job, manifest_.plan.suite, outcome);
    if (options_.video == VideoJobs::kFailed && !RecordFailed(record)) {
      std::error_code ignored;
      for (const char* video : {"video.mp4", "video.gif"}) fs::remove(folder / video, ignored);
      if (record.contains("video")) record["video"] = nullptr;
    }
    durable::WriteFile(folder / "result.json",
                       record.dump(2, ' ', false, Record::error_handler_t::replace) + "\n");
    durable::SyncTree(folder);
    const fs::path final_folder = JobsPath() / job.id;
    fs::remove_all(final_folder);  // an attempt whose result.json was unusable
    fs::rename(folder, final_folder);
    durable::Sync(JobsPath());
    AppendRecord(ResultsPath(), record);
    const Record& kept = Keep(job.id, record);
    ++summary_.ran;
    Report(&job, &kept);
  }

  // Records a job of the shard once; the tallies follow, so that progress
  // costs nothing per event however large the suite.
  const Record& Keep(const std::string& id, Record record) {
    auto [it, inserted] = records_.emplace(id, std::move(record));
    if (inserted) (RecordFailed(it->second) ? failed_ : ok_)++;
    return it->second;
  }

  void Report(const Job* job, const Record* record) {
    if (!progress_) return;
    Progress progress;
    progress.job = job;
    progress.record = record;
    progress.total = static_cast<int>(jobs_.size());
    progress.ran = summary_.ran;
    progress.to_run = to_run_;
    progress.done = static_cast<int>(records_.size());
    progress.ok = ok_;
    progress.failed = failed_;
    progress.elapsed_s = std::chrono::duration<double>(Clock::now() - start_).count();
    progress_(progress);
  }

  const BatchOptions& options_;
  const ProgressCallback& progress_;
  // Absolute: workers run in their own folders.
  const fs::path out_;
  BatchSummary summary_;
  Manifest manifest_;
  std::vector<Job> jobs_;                  // of the shard
  std::map<std::string, Record> records_;  // of the shard's jobs, by id
  int ok_ = 0;                             // of records_: not RecordFailed
  int failed_ = 0;                         // of records_: RecordFailed
  int to_run_ = 0;
  Clock::time_point start_ = Clock::now();
  std::map<std::string, std::string> started_;  // of the running jobs, by id: UtcNow() at their start
  const std::string host_ = HostName();
};

}  // namespace

BatchSummary RunBatch(const BatchOptions& options, const ProgressCallback& progress) {
  try {
    return Coordinator(options, progress).Run();
  } catch (const Interrupted& interrupted) {
    BatchSummary summary;
    summary.exit_code = 128 + interrupted.signal;  // the shell's convention for a death by that signal
    summary.error = interrupted.what();
    return summary;
  } catch (const std::exception& exception) {
    BatchSummary summary;
    summary.exit_code = core::kExitInternalError;
    summary.error = exception.what();
    return summary;
  }
}

void ProgressPrinter::operator()(const Progress& progress) {
  if (live_) {
    std::string eta = "?";
    if (progress.ran > 0 && progress.to_run >= progress.ran)
      eta = Clock2(progress.elapsed_s / progress.ran * (progress.to_run - progress.ran));
    std::fprintf(stream_, "\r\033[Kbatch: %d/%d done, %d ok, %d failed, %s elapsed, ETA %s", progress.done,
                 progress.total, progress.ok, progress.failed, Clock2(progress.elapsed_s).c_str(),
                 eta.c_str());
    std::fflush(stream_);
    line_open_ = true;
    return;
  }
  if (progress.job == nullptr || progress.record == nullptr) return;
  const Job& job = *progress.job;
  const record::RunRecord record = record::FromJson(*progress.record).record;
  std::string line = fmt::format(
      "[{}/{}] {} {} result={} goal={} expected={}: {} on {} seed {}", progress.done, progress.total, job.id,
      record::RunStatusName(record.status), record.result ? record::ResultName(*record.result) : "null",
      record.goal ? record::GoalName(*record.goal) : "null",
      !record.expected ? "null" : (*record.expected ? "true" : "false"), job.program, job.scenario, job.seed);
  if (!job.sweep.empty()) line += " " + scenario::SweepPointText(job.sweep);
  if (record.wall_time) line += fmt::format(" ({:.1f} s)", *record.wall_time);
  if (record.error) line += ": " + record.error->substr(0, record.error->find('\n'));
  std::fprintf(stream_, "%s\n", line.c_str());
  std::fflush(stream_);
}

void ProgressPrinter::Finish() {
  if (line_open_) std::fprintf(stream_, "\n");
  line_open_ = false;
}

std::optional<PeakMemory> PeakMemoryOf(const std::vector<std::pair<std::string, double>>& jobs) {
  if (jobs.empty()) return std::nullopt;
  PeakMemory memory;
  memory.jobs = static_cast<int>(jobs.size());
  std::vector<double> values;
  for (const auto& [job, mb] : jobs) {
    values.push_back(mb);
    if (memory.max_job.empty() || mb > memory.max_mb) {
      memory.max_mb = mb;
      memory.max_job = job;
    }
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  memory.median_mb = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return memory;
}

std::string SummaryLine(const BatchSummary& summary, const fs::path& out) {
  std::string line = fmt::format(
      "batch {}: {} jobs, {} ok, {} failed ({} run now, {} done before, {} recovered); results in {}",
      summary.suite, summary.total, summary.ok, summary.failed, summary.ran, summary.already_done,
      summary.adopted, out.string());
  if (summary.stale > 0)
    line += fmt::format("; {} records of jobs no longer in the suite ignored", summary.stale);
  if (summary.retried > 0)
    line += fmt::format("; {} crash/timeout/error jobs run again (--retry-failed)", summary.retried);
  if (summary.memory) {
    line += fmt::format("; workers' peak memory (max_rss_mb) median {:.1f} MB, largest {:.1f} MB (job {})",
                        summary.memory->median_mb, summary.memory->max_mb, summary.memory->max_job);
  }
  return line;
}

}  // namespace roboflow::batch
