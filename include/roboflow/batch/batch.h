#pragma once

#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "roboflow/batch/job.h"
#include "roboflow/batch/process.h"
#include "roboflow/batch/record.h"
#include "roboflow/core/diagnostics.h"

// `roboflow batch`: every job of a suite, each in its own worker process,
// resumable (docs/batch.md).
namespace roboflow::batch {

// Which workers get `--video` (`roboflow batch --video failed|all`).
enum class VideoJobs { kNone, kFailed, kAll };

struct BatchOptions {
  std::filesystem::path suite;
  std::filesystem::path out;
  int jobs = 1;  // workers at once
  Shard shard;
  std::optional<double> timeout_s = 3600.0;  // per job, wall clock; none when empty
  bool images = true;                        // pass --images to the worker
  // kAll and kFailed pass --video to every worker (whether a job fails is
  // known only once it ran); kFailed then removes the video of each job
  // that did not fail (record.h RecordFailed) and sets its `video` null.
  VideoJobs video = VideoJobs::kNone;
  // Jobs whose record has status crash, timeout or error run again: their
  // lines leave results.jsonl (rewritten whole, temp file + rename) and
  // their folders go, before the run.
  bool retry_failed = false;
  // Each worker's address-space limit (RLIMIT_AS), MB; none when empty. A
  // worker that runs out of memory exits with code 5 and its job gets status
  // out_of_memory.
  std::optional<double> memory_limit_mb;
  // The worker's executable and leading arguments; the batch appends
  // PROGRAM SCENARIO --seed N --out DIR [--similarity M] [--images].
  std::vector<std::string> worker;
  // When set, each worker is a fork of the coordinator that calls it with
  // that command line instead of exec'ing `worker` (ProcessSpec::child_main):
  // no loader, no library start-up per job. Isolation is the same: one
  // process per job, its own group, folder and log, the same kills.
  ChildMain worker_main;
};

// What a progress display needs after each job.
struct Progress {
  const Job* job = nullptr;        // the job just finished; nullptr for the start event
  const Record* record = nullptr;  // its record
  int done = 0;                    // jobs of the shard with a record, this run's and earlier ones
  int total = 0;                   // jobs of the shard
  int ran = 0;                     // jobs this run has finished
  int to_run = 0;                  // jobs this run started with to do
  int ok = 0;                      // of `done`: status ok and not against expectation
  int failed = 0;                  // of `done`: RecordFailed
  double elapsed_s = 0.0;          // since this run started
};
using ProgressCallback = std::function<void(const Progress&)>;

// The workers' peak resident memory over a set of recorded jobs (each
// record's max_rss_mb, MB): the median, the largest and whose it is.
struct PeakMemory {
  int jobs = 0;  // records with a max_rss_mb
  double median_mb = 0.0;
  double max_mb = 0.0;
  std::string max_job;  // the job id of the largest (the first, on a tie)
};

// nullopt when no job has a max_rss_mb. `jobs`: (job id, max_rss_mb).
std::optional<PeakMemory> PeakMemoryOf(const std::vector<std::pair<std::string, double>>& jobs);

struct BatchSummary {
  int exit_code = 0;  // core::ExitCode: 0 all ok, 1 a job failed, 2 folder in use, 3 bad input, 4 internal
  core::DiagnosticSink diagnostics;  // bad input files
  std::string error;                 // an internal or I/O error, or why the folder is unusable
  std::string suite;                 // its name
  int total = 0;                     // jobs of the shard
  int already_done = 0;              // skipped: recorded by an earlier run
  int adopted = 0;                   // finished folders an interrupted run had not yet recorded
  int ran = 0;                       // run now
  int retried = 0;                   // of `ran`: crash/timeout/error records run again (--retry-failed)
  int ok = 0;                        // status ok, expectation met or none
  int failed = 0;                    // status not ok or expected false
  int stale = 0;                     // lines in results.jsonl for jobs no longer in the suite
  std::size_t repaired_bytes = 0;    // torn last line cut from results.jsonl
  std::optional<PeakMemory> memory;  // over the shard's recorded jobs
  std::vector<std::string> warnings;
};

BatchSummary RunBatch(const BatchOptions& options, const ProgressCallback& progress = {});

// Writes progress to a stream: a live, rewritten line when `live` (a
// terminal), else one line per finished job.
class ProgressPrinter {
 public:
  ProgressPrinter(std::FILE* stream, bool live) : stream_(stream), live_(live) {}
  void operator()(const Progress& progress);
  // Ends a live line before other output.
  void Finish();

 private:
  std::FILE* stream_;
  bool live_;
  bool line_open_ = false;
};

// The one summary line printed at the end of a batch.
std::string SummaryLine(const BatchSummary& summary, const std::filesystem::path& out);

}  // namespace roboflow::batch
