// BM_DefaultSuite: the real default suite (scenarios/default.suite.yaml, 33
// `roboflow run` jobs with trace images, as scripts/run runs it) through the
// `roboflow` binary with 1 and 2 workers, each iteration twice from an empty
// folder, alternated so that both see the same machine load: this build's
// binary, and as the baseline in the same run either another `roboflow`
// binary (ROBOFLOW_BENCH_BASELINE_BIN=PATH, e.g. a copy of the binary built
// from the commit before a change: "before" against "after") or, without
// it, this binary with fork + exec of `roboflow run` per job
// (ROBOFLOW_BATCH_EXEC=1). Counters: jobs_per_min, baseline_jobs_per_min,
// speedup_vs_baseline = baseline time / time, fixed_ms_per_job and
// baseline_fixed_ms_per_job = (batch time x workers - the jobs' own
// wall_time) / jobs: worker-slot time per job beyond the job itself
// (process start-up and exit, the coordinator's start, planning, records
// and report, amortised), max_rss_mb / baseline_max_rss_mb: the largest
// max_rss_mb of any job, and median_rss_mb / baseline_median_rss_mb: the
// median over the jobs. ROBOFLOW_BENCH_SUITE=PATH runs another suite
// instead; ROBOFLOW_BENCH_SHARD=K/N runs only that shard of it (`batch
// --shard`, a documented subset when the whole suite is too slow); with
// ROBOFLOW_BENCH_KEEP=DIR the batch folders stay in
// DIR/{new,baseline}-<workers> (e.g. for `roboflow compare results/baseline
// DIR/new-2`).
//
// Throughput of the batch coordinator (batch::RunBatch) running a 16-job
// suite with the tests' worker double, with 1 and 2 workers, against a
// baseline measured in the same run: the same 16 worker processes started
// and waited for one after the other with the bare ProcessPool (no planning,
// no records, no fsync, no report).
//
//   build-batch/bench/batch_bench
//
// Two job kinds: `spin` burns ROBOFLOW_TEST_WORKER_SPIN_MS of CPU per job
// (like a simulation: the 2-worker speed-up is bounded by free cores), and
// `sleep` waits that long (the coordinator's own overhead shows). Counters
// (wall clock): jobs_per_min, baseline_jobs_per_min (serial bare processes),
// speedup_vs_serial = baseline time / batch time, overhead_ms_per_job =
// (batch time x workers - baseline time) / jobs: worker-slot time per job
// beyond the bare processes. The scaling ratio is jobs_per_min(2 workers) /
// jobs_per_min(1 worker).

#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "roboflow/batch/batch.h"
#include "roboflow/batch/process.h"

namespace {

namespace fs = std::filesystem;
using namespace roboflow;

constexpr int kJobs = 16;
constexpr int kWorkMs = 100;

// A suite of kJobs jobs: one program, one scenario, seeds 0..kJobs-1.
fs::path WriteSuite(const fs::path& dir) {
  fs::create_directories(dir / "actions");
  std::ofstream(dir / "p.flow.yaml")
      << "roboflow: 1\nname: p\nmain: main\ngraphs:\n  main:\n    start: look\n"
         "    nodes:\n      look:\n        look_at: {pan: 0.0, tilt: 0.9}\n"
         "        next: done\n      done: success\n";
  std::ofstream(dir / "s.scenario.yaml")
      << "roboflow_scenario: 1\nname: s\nworld:\n  furniture:\n"
         "    - {type: table, name: table_1, pos: [0.85, 0.0], size: [0.6, 1.2, 0.74]}\n";
  std::ofstream(dir / "b.suite.yaml")
      << "roboflow_suite: 1\nname: bench\nentries:\n  - program: p.flow.yaml\n"
         "    scenarios: [s.scenario.yaml]\n    seeds: "
      << kJobs << "\n";
  return dir / "b.suite.yaml";
}

const char* WorkVariable(int kind) {
  return kind == 0 ? "ROBOFLOW_TEST_WORKER_SPIN_MS" : "ROBOFLOW_TEST_WORKER_SLEEP_MS";
}

double SerialBaseline(const fs::path& dir, const fs::path& suite) {
  const auto start = std::chrono::steady_clock::now();
  batch::ProcessPool pool(std::nullopt);
  for (int i = 0; i < kJobs; ++i) {
    const fs::path out = dir / ("base" + std::to_string(i));
    fs::create_directories(out);
    pool.Start(i, {{TEST_WORKER_BIN, "run", (suite.parent_path() / "p.flow.yaml").string(),
                    (suite.parent_path() / "s.scenario.yaml").string(), "--seed", std::to_string(i), "--out",
                    out.string()},
                   out,
                   out / "worker.log"});
    while (pool.running() > 0) pool.Wait(std::chrono::milliseconds(100));
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_Batch(benchmark::State& state) {
  const int kind = static_cast<int>(state.range(0));
  const int workers = static_cast<int>(state.range(1));
  const fs::path dir = fs::temp_directory_path() / ("roboflow_batch_bench_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path suite = WriteSuite(dir);
  ::setenv(WorkVariable(kind), std::to_string(kWorkMs).c_str(), 1);
  ::unsetenv(WorkVariable(1 - kind));
  double batch_seconds = 0.0;
  double baseline_seconds = 0.0;
  int runs = 0;
  for (auto _ : state) {
    const fs::path out = dir / ("out" + std::to_string(runs));
    batch::BatchOptions options;
    options.suite = suite;
    options.out = out;
    options.jobs = workers;
    options.images = false;
    options.worker = {TEST_WORKER_BIN, "run"};
    const auto start = std::chrono::steady_clock::now();
    const batch::BatchSummary summary = batch::RunBatch(options);
    batch_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (summary.exit_code != 0 || summary.ok != kJobs) {
      state.SkipWithError(("batch failed: " + summary.error).c_str());
      break;
    }
    // Alternated with the measured runs so both see the same machine load.
    baseline_seconds += SerialBaseline(dir, suite);
    ++runs;
  }
  fs::remove_all(dir);
  if (runs == 0) return;
  state.counters["jobs_per_min"] = 60.0 * kJobs * runs / batch_seconds;
  state.counters["baseline_jobs_per_min"] = 60.0 * kJobs * runs / baseline_seconds;
  state.counters["speedup_vs_serial"] = baseline_seconds / batch_seconds;
  state.counters["overhead_ms_per_job"] =
      1000.0 * (batch_seconds * workers - baseline_seconds) / (static_cast<double>(kJobs) * runs);
}

BENCHMARK(BM_Batch)
    ->ArgNames({"sleep", "workers"})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

struct SuiteRun {
  double seconds = 0.0;
  int jobs = 0;
  double job_seconds = 0.0;  // sum of the records' wall_time
  double max_rss_mb = 0.0;
  std::vector<double> rss_mb;  // every job's max_rss_mb
  int exit_code = 0;
};

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

const char* NonEmptyEnv(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : nullptr;
}

// `exec`: ROBOFLOW_BATCH_EXEC=1 (fork + exec workers) instead of forked ones.
SuiteRun RunSuite(const std::string& binary, const fs::path& suite, const fs::path& out, int workers,
                  bool exec) {
  fs::remove_all(out);
  const char* shard = NonEmptyEnv("ROBOFLOW_BENCH_SHARD");
  const std::string command = std::string(exec ? "ROBOFLOW_BATCH_EXEC=1 " : "ROBOFLOW_BATCH_EXEC= ") +
                              "LP_NUM_THREADS=1 '" + binary + "' batch '" + suite.string() + "' --jobs " +
                              std::to_string(workers) +
                              (shard != nullptr ? std::string(" --shard ") + shard : "") + " --out '" +
                              out.string() + "' > '" + out.string() + ".log' 2>&1";
  SuiteRun run;
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  std::ifstream results(out / "results.jsonl");
  for (std::string line; std::getline(results, line);) {
    const nlohmann::json record = nlohmann::json::parse(line);
    ++run.jobs;
    run.job_seconds += record.value("wall_time", 0.0);
    run.max_rss_mb = std::max(run.max_rss_mb, record.value("max_rss_mb", 0.0));
    run.rss_mb.push_back(record.value("max_rss_mb", 0.0));
  }
  return run;
}

void BM_DefaultSuite(benchmark::State& state) {
  const int workers = static_cast<int>(state.range(0));
  const char* other = NonEmptyEnv("ROBOFLOW_BENCH_SUITE");
  const fs::path suite =
      other != nullptr ? fs::absolute(other) : fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios/default.suite.yaml";
  const char* baseline_bin = NonEmptyEnv("ROBOFLOW_BENCH_BASELINE_BIN");
  const char* keep = NonEmptyEnv("ROBOFLOW_BENCH_KEEP");
  const fs::path dir =
      keep != nullptr ? fs::absolute(keep)
                      : fs::temp_directory_path() / ("roboflow_suite_bench_" + std::to_string(::getpid()));
  const std::string suffix = "-" + std::to_string(workers);
  fs::create_directories(dir);  // the batches' logs go next to their folders
  SuiteRun current, baseline;
  int runs = 0;
  for (auto _ : state) {
    // Alternated so that both see the same machine load.
    const SuiteRun a = RunSuite(ROBOFLOW_BIN, suite, dir / ("new" + suffix), workers, false);
    const SuiteRun b = baseline_bin != nullptr
                           ? RunSuite(baseline_bin, suite, dir / ("baseline" + suffix), workers, false)
                           : RunSuite(ROBOFLOW_BIN, suite, dir / ("baseline" + suffix), workers, true);
    // Exit 1 is a job that did not meet its expectation: an outcome, which
    // both must share; 2-4 is a batch that could not run.
    if (a.exit_code > 1 || b.exit_code != a.exit_code || a.jobs == 0 || a.jobs != b.jobs) {
      state.SkipWithError(("a batch failed; see " + (dir / ("new" + suffix + ".log")).string()).c_str());
      return;  // the folder stays for a look
    }
    for (auto [total, one] : {std::pair{&current, &a}, std::pair{&baseline, &b}}) {
      total->seconds += one->seconds;
      total->jobs += one->jobs;
      total->job_seconds += one->job_seconds;
      total->max_rss_mb = std::max(total->max_rss_mb, one->max_rss_mb);
      total->rss_mb.insert(total->rss_mb.end(), one->rss_mb.begin(), one->rss_mb.end());
    }
    ++runs;
  }
  if (keep == nullptr) fs::remove_all(dir);
  if (runs == 0) return;
  auto fixed_ms = [workers](const SuiteRun& run) {
    return 1000.0 * (run.seconds * workers - run.job_seconds) / run.jobs;
  };
  state.counters["jobs"] = static_cast<double>(current.jobs) / runs;
  state.counters["jobs_per_min"] = 60.0 * current.jobs / current.seconds;
  state.counters["baseline_jobs_per_min"] = 60.0 * baseline.jobs / baseline.seconds;
  state.counters["speedup_vs_baseline"] = baseline.seconds / current.seconds;
  state.counters["fixed_ms_per_job"] = fixed_ms(current);
  state.counters["baseline_fixed_ms_per_job"] = fixed_ms(baseline);
  state.counters["job_s_per_job"] = current.job_seconds / current.jobs;
  state.counters["baseline_job_s_per_job"] = baseline.job_seconds / baseline.jobs;
  state.counters["max_rss_mb"] = current.max_rss_mb;
  state.counters["baseline_max_rss_mb"] = baseline.max_rss_mb;
  state.counters["median_rss_mb"] = Median(current.rss_mb);
  state.counters["baseline_median_rss_mb"] = Median(baseline.rss_mb);
}

BENCHMARK(BM_DefaultSuite)
    ->ArgNames({"workers"})
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
