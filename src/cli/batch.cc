// `roboflow batch SUITE [--jobs N] [--out DIR] [--shard K/N|slurm]
// [--timeout S] [--no-images] [--video failed|all] [--retry-failed] [--memory-limit MB]`: every job of the
// suite, each in its own worker process (`roboflow run`), resumable; writes results.jsonl, summary.csv and
// report.html into DIR (docs/batch.md). Inside a Slurm job
// `--shard slurm` takes the share of the array task and `--jobs` defaults to
// the task's CPUs. Exit 0 when every job ended with
// status ok and met its expectation, 1 when any did not, 2 for a bad command
// line or a folder another batch is using, 3 for a bad suite, program or
// scenario, 4 for an internal error.

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>

#include <fmt/format.h>

#include "command.h"
#include "roboflow/batch/batch.h"
#include "roboflow/batch/slurm.h"
#include "roboflow/core/exit_codes.h"

namespace roboflow::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxJobs = 1024;

struct Options {
  std::string suite;
  int jobs = 1;
  bool jobs_given = false;  // --jobs on the command line; else Slurm's CPUs or the cores
  std::string out;
  std::string shard = "1/1";
  double timeout = 3600.0;
  bool no_images = false;
  std::string video;  // "", "failed" or "all"
  bool retry_failed = false;
  double memory_limit = 0.0;  // MB, 0: none
};

// The worker command: this very executable's `run`. ROBOFLOW_BATCH_WORKER
// (for tests, deliberately not in --help) names another executable that
// takes the same arguments.
std::vector<std::string> WorkerCommand() {
  if (const char* worker = std::getenv("ROBOFLOW_BATCH_WORKER"); worker != nullptr && *worker != '\0')
    return {worker, "run"};
  return {fs::read_symlink("/proc/self/exe").string(), "run"};
}

bool NonEmpty(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0';
}

// Threads of this process (/proc/self/task has one entry per thread).
int ThreadCount() {
  std::error_code error;
  int threads = 0;
  for (fs::directory_iterator it("/proc/self/task", error), end; !error && it != end; it.increment(error))
    ++threads;
  return threads;
}

// How a worker starts (docs/batch.md "The worker"): a fork of this process
// that runs `roboflow run` in it, so that a job pays no exec, no dynamic
// loading of ~270 libraries and no library start-up (~0.2 s a job); the old
// fork + exec with ROBOFLOW_BATCH_EXEC=1 (the benchmark's baseline) or with
// another worker executable. A fork is only safe from a process with one
// thread: with more (nothing here starts one today), exec it is.
batch::ChildMain WorkerMain() {
  const bool exec =
      NonEmpty("ROBOFLOW_BATCH_EXEC") && std::string_view(std::getenv("ROBOFLOW_BATCH_EXEC")) != "0";
  if (NonEmpty("ROBOFLOW_BATCH_WORKER") || exec || ThreadCount() != 1) return {};
  return [](const std::vector<std::string>& argv) {
    std::vector<char*> arguments;
    for (const std::string& argument : argv) arguments.push_back(const_cast<char*>(argument.c_str()));
    arguments.push_back(nullptr);
    return Main(static_cast<int>(argv.size()), arguments.data());
  };
}

// "suites/paper.suite.yaml" -> "results/paper".
std::string DefaultOut(const std::string& suite) {
  std::string name = fs::path(suite).filename().string();
  for (std::string_view suffix : {".suite.yaml", ".yaml"}) {
    if (name.size() > suffix.size() && name.ends_with(suffix)) {
      name.resize(name.size() - suffix.size());
      break;
    }
  }
  return (fs::path("results") / name).string();
}

const char* Getenv(const char* name) { return std::getenv(name); }

int Run(const Options& options) {
  // A file past the file-size limit (RLIMIT_FSIZE) must be a write error
  // the batch reports (EFBIG), as a full disk is (ENOSPC), not a silent
  // death by SIGXFSZ halfway through a record.
  std::signal(SIGXFSZ, SIG_IGN);
  std::string error;
  const std::optional<batch::Shard> shard = options.shard == "slurm"
                                                ? batch::ShardOfSlurmArrayTask(Getenv, error)
                                                : batch::ParseShard(options.shard, error);
  if (!shard) {
    std::cerr << "roboflow batch: " << error << '\n';
    return core::kExitBadCommandLine;
  }
  int jobs = options.jobs;
  // Slurm may give the task fewer CPUs than the node has: use those.
  if (!options.jobs_given) {
    if (const std::optional<int> cpus = batch::JobsFromSlurmCpus(Getenv, kMaxJobs, error)) {
      jobs = *cpus;
    } else if (!error.empty()) {
      std::cerr << "roboflow batch: " << error << '\n';
      return core::kExitBadCommandLine;
    }
  }
  batch::BatchOptions batch_options;
  batch_options.suite = options.suite;
  batch_options.out = options.out.empty() ? DefaultOut(options.suite) : options.out;
  batch_options.jobs = jobs;
  batch_options.shard = *shard;
  if (options.timeout > 0.0) {
    batch_options.timeout_s = options.timeout;
  } else {
    batch_options.timeout_s.reset();
  }
  batch_options.images = !options.no_images;
  batch_options.video = options.video == "all"      ? batch::VideoJobs::kAll
                        : options.video == "failed" ? batch::VideoJobs::kFailed
                                                    : batch::VideoJobs::kNone;
  batch_options.retry_failed = options.retry_failed;
  if (options.memory_limit > 0.0) batch_options.memory_limit_mb = options.memory_limit;
  batch_options.worker = WorkerCommand();
  batch_options.worker_main = WorkerMain();

  batch::ProgressPrinter printer(stderr, ::isatty(STDERR_FILENO) == 1);
  const batch::BatchSummary summary =
      batch::RunBatch(batch_options, [&printer](const batch::Progress& progress) { printer(progress); });
  printer.Finish();
  std::cerr << summary.diagnostics.FormatAll();
  for (const std::string& warning : summary.warnings)
    std::cerr << "roboflow batch: warning: " << warning << '\n';
  if (!summary.error.empty()) {
    std::cerr << "roboflow batch: " << summary.error << '\n';
    return summary.exit_code;
  }
  if (summary.exit_code == core::kExitBadInput) return summary.exit_code;
  std::cerr << batch::SummaryLine(summary, batch_options.out) << '\n';
  return summary.exit_code;
}

}  // namespace

void AddBatchCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<Options>();
  options->jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  CLI::App* command =
      app.add_subcommand("batch", "Run every job of a suite, each in its own worker process; resumable");
  command->add_option("SUITE", options->suite, "the *.suite.yaml file")->required();
  CLI::Option* jobs = command
                          ->add_option("-j,--jobs", options->jobs,
                                       "workers at once (default: SLURM_CPUS_PER_TASK when set, else the "
                                       "number of cores)")
                          ->check(CLI::Range(1, kMaxJobs));
  command->add_option(
      "-o,--out", options->out,
      "output folder (default: results/<suite file name>); rerunning into it skips finished jobs");
  command->add_option(
      "--shard", options->shard,
      "run only share K of N: jobs whose index mod N is K-1; 'slurm': the share of this Slurm "
      "array task (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1 of SLURM_ARRAY_TASK_COUNT)");
  command
      ->add_option("--timeout", options->timeout,
                   "wall-clock limit per job in seconds; the worker is killed and the job gets status "
                   "timeout (0: no limit; default 3600)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--no-images", options->no_images,
                    "do not ask workers for trace images (the report then shows none)");
  command
      ->add_option("--video", options->video,
                   "ask workers for video.mp4: 'all' keeps every job's, 'failed' only those of jobs that "
                   "failed (status not ok or expected false)")
      ->check(CLI::IsMember({"failed", "all"}));
  command->add_flag(
      "--retry-failed", options->retry_failed,
      "run again the jobs whose record has status crash, timeout, error or out_of_memory, instead of "
      "counting them as done");
  command
      ->add_option("--memory-limit", options->memory_limit,
                   "address-space limit per worker in MB (RLIMIT_AS); a worker that runs out of memory "
                   "ends with status out_of_memory and the others go on (0: no limit, the default)")
      ->check(CLI::NonNegativeNumber);
  command->callback([options, jobs, &context] {
    options->jobs_given = jobs->count() > 0;
    context.exit_code = Run(*options);
  });
}

}  // namespace roboflow::cli
