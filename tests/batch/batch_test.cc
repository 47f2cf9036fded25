// `roboflow batch`, `merge` and `compare` end to end: the built binary
// (ROBOFLOW_BIN) runs as a child process with the test worker
// (TEST_WORKER_BIN) standing in for `roboflow run`.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "csv.h"
#include "fixture.h"
#include "roboflow/batch/batch.h"
#include "roboflow/batch/job.h"
#include "roboflow/batch/record.h"
#include "roboflow/batch/report.h"
#include "wait.h"

extern char** environ;

namespace roboflow::batch {
namespace {

using ::testing::HasSubstr;
using testing::Lines;
using ::testing::Not;
using testing::ReadText;
using testing::Scratch;

using Environment = std::map<std::string, std::string>;

struct Ran {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Starts `roboflow ARGS...` in `dir` with stdout/stderr to files there, the
// test worker as its worker and `extra` added to the environment; under
// `wrapper` (a command that execs the rest, e.g. prlimit) when given.
pid_t Spawn(const Scratch& dir, const std::vector<std::string>& args, const Environment& extra,
            const std::vector<std::string>& wrapper = {}) {
  Environment environment;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string text = *entry;
    const size_t equals = text.find('=');
    // A Slurm job's own variables (a developer testing inside an allocation)
    // would change what `--shard slurm` and `--jobs` see.
    if (equals != std::string::npos && !text.starts_with("ROBOFLOW_TEST") && !text.starts_with("SLURM_"))
      environment[text.substr(0, equals)] = text.substr(equals + 1);
  }
  environment["ROBOFLOW_BATCH_WORKER"] = TEST_WORKER_BIN;
  for (const auto& [key, value] : extra) environment[key] = value;
  std::vector<std::string> env_strings;
  for (const auto& [key, value] : environment) env_strings.push_back(key + "=" + value);
  std::vector<char*> envp;
  for (std::string& text : env_strings) envp.push_back(text.data());
  envp.push_back(nullptr);
  std::vector<std::string> argv_strings = wrapper;
  argv_strings.push_back(ROBOFLOW_BIN);
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& text : argv_strings) argv.push_back(text.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.path().c_str());
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, (dir / "stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, (dir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(error, 0) << "cannot spawn " << argv_strings[0];
  return pid;
}

Ran Finish(const Scratch& dir, pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  Ran ran;
  ran.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  ran.out = ReadText(dir / "stdout.txt");
  ran.err = ReadText(dir / "stderr.txt");
  return ran;
}

Ran Roboflow(const Scratch& dir, const std::vector<std::string>& args, const Environment& extra = {}) {
  return Finish(dir, Spawn(dir, args, extra));
}

// Workers sleep a little so that several run at once; milliseconds, so the
// whole file stays fast.
const Environment kQuick = {{"ROBOFLOW_TEST_WORKER_SLEEP_MS", "5"}};

Environment With(Environment environment, const std::string& key, const std::string& value) {
  environment[key] = value;
  return environment;
}

std::vector<Record> Records(const std::filesystem::path& out) {
  return ReadResults(out / "results.jsonl", false).records;
}

std::map<std::string, Record> ById(const std::filesystem::path& out) {
  std::map<std::string, Record> by_id;
  for (Record& record : Records(out)) {
    const std::string id = record["job"];
    EXPECT_TRUE(by_id.emplace(id, std::move(record)).second) << "job " << id << " recorded twice";
  }
  return by_id;
}

std::vector<Job> PlannedJobs(const std::filesystem::path& suite) {
  const PlanResult planned = PlanSuite(suite);
  EXPECT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  return planned.plan ? planned.plan->jobs : std::vector<Job>{};
}

void ExpectAllDead(const std::filesystem::path& pid_dir) {
  ASSERT_TRUE(std::filesystem::is_directory(pid_dir));
  int pids = 0;
  for (const auto& entry : std::filesystem::directory_iterator(pid_dir)) {
    const pid_t pid = std::stoi(entry.path().filename().string());
    ++pids;
    EXPECT_TRUE(testing::WaitForExit(pid)) << "worker process " << pid << " outlived its job";
  }
  EXPECT_GT(pids, 0);
}

std::vector<std::string> TemporaryFolders(const std::filesystem::path& out) {
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(out / "jobs")) {
    if (entry.path().filename().string().starts_with(".tmp-")) found.push_back(entry.path().string());
  }
  return found;
}

// Every planned job recorded exactly once, with a whole folder of its own.
void ExpectCompleteOnce(const std::filesystem::path& out, const std::vector<Job>& jobs) {
  const std::vector<Record> records = Records(out);
  std::multiset<std::string> ids;
  for (const Record& record : records) ids.insert(record["job"].get<std::string>());
  EXPECT_EQ(records.size(), jobs.size());
  for (const Job& job : jobs) {
    EXPECT_EQ(ids.count(job.id), 1u) << job.id;
    const Record folder = Record::parse(ReadText(out / "jobs" / job.id / "result.json"), nullptr, false);
    EXPECT_EQ(folder.value("job", ""), job.id);
  }
  EXPECT_THAT(TemporaryFolders(out), ::testing::IsEmpty());
}

TEST(BatchCommandTest, RunsEveryJobAndWritesEveryOutput) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const Ran ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out", "--jobs", "2"}, kQuick);
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  const std::vector<Job> jobs = PlannedJobs(suite);
  ExpectCompleteOnce(dir / "out", jobs);
  const std::map<std::string, Record> records = ById(dir / "out");

  const Record& first = records.at(jobs[0].id);
  EXPECT_EQ(first["suite"], "small");
  EXPECT_EQ(first["program"], "programs/pick_block.flow.yaml");
  EXPECT_EQ(first["scenario"], "scenarios/a.scenario.yaml");
  EXPECT_EQ(first["seed"], 0);
  EXPECT_EQ(first["sweep"], Record::object());
  EXPECT_EQ(first["status"], "ok");
  EXPECT_EQ(first["result"], "success");
  EXPECT_EQ(first["goal"], "pass");
  EXPECT_EQ(first["expected"], true);
  EXPECT_EQ(first["edges"], Record({{"main/look.done", 1}, {"main/pick.success", 1}}));
  EXPECT_EQ(first["trace"], "jobs/" + jobs[0].id + "/trace.jsonl");
  EXPECT_EQ(first["worker"]["exit_code"], 0);
  EXPECT_EQ(first["test_worker"], true);                      // the worker's own extra field survives
  EXPECT_TRUE(records.at(jobs[4].id)["expected"].is_null());  // scenario c has no expectation
  const Record& swept = records.at(jobs[6].id);
  EXPECT_EQ(swept["sweep"], Record({{"similarity", 0.05}}));
  EXPECT_EQ(swept["seed"], 5);

  // What the worker was asked to do, and where.
  const std::filesystem::path folder = dir / "out/jobs" / jobs[6].id;
  const std::string log = ReadText(folder / "worker.log");
  EXPECT_THAT(log, HasSubstr("test_worker: run " + jobs[6].program_path.string() + " " +
                             jobs[6].scenario_path.string() + " --seed 5 --out "));
  EXPECT_THAT(log, HasSubstr(" --similarity 0.05 --images\n"));
  EXPECT_TRUE(std::filesystem::exists(folder / "trace.jsonl"));
  EXPECT_TRUE(std::filesystem::exists(folder / "images/step_001.png"));
  EXPECT_EQ(Record::parse(ReadText(folder / "result.json")), records.at(jobs[6].id));

  EXPECT_THAT(ReadText(dir / "out/suite.yaml"), HasSubstr("batch:\n  suite_file: " + suite.string()));
  EXPECT_EQ(testing::ParseCsv(ReadText(dir / "out/summary.csv")).size(), jobs.size() + 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "out/report.html"));

  // Not a terminal: one line per finished job, then the summary.
  const std::vector<std::string> lines = Lines(ran.err);
  ASSERT_EQ(lines.size(), jobs.size() + 1) << ran.err;
  for (size_t i = 0; i < jobs.size(); ++i)
    EXPECT_THAT(lines[i], HasSubstr("[" + std::to_string(i + 1) + "/8] ")) << lines[i];
  EXPECT_THAT(ran.err,
              HasSubstr(" ok result=success goal=pass expected=true: programs/pick_block.flow.yaml on "
                        "scenarios/a.scenario.yaml seed 5 similarity 0.05 ("));
  // The workers' peak memory: the test worker's few MB.
  EXPECT_THAT(
      lines.back(),
      ::testing::MatchesRegex("batch small: 8 jobs, 8 ok, 0 failed \\(8 run now, 0 done before, 0 "
                              "recovered\\); results in out; workers' peak memory \\(max_rss_mb\\) "
                              "median [0-9]+\\.[0-9] MB, largest [0-9]+\\.[0-9] MB \\(job [0-9a-f]{12}\\)"));
  EXPECT_EQ(ran.out, "");
}

// A robustness sweep: every (friction, mass, sensor_noise) combination is a
// job with its own id, the worker gets the values as options, and the
// record, summary.csv and report carry them.
TEST(BatchCommandTest, RobustnessSweepRunsEachCombinationAsItsOwnJob) {
  Scratch dir;
  testing::WriteSuite(dir);
  const auto suite = dir.Write("robust.suite.yaml", R"(roboflow_suite: 1
name: robust
entries:
  - program: programs/pick_block.flow.yaml
    scenarios: [scenarios/a.scenario.yaml]
    sweep: {friction: [0.3, 1], mass: [2], sensor_noise: [0, 1]}
)");
  const Ran ran = Roboflow(dir, {"batch", "robust.suite.yaml", "--out", "out", "--jobs", "2"},
                           With(kQuick, "ROBOFLOW_TEST_WORKER_GOAL_FAIL", "friction=0.3"));
  EXPECT_EQ(ran.exit_code, 1) << ran.err;  // the slippery jobs fail their expectation
  const std::vector<Job> jobs = PlannedJobs(suite);
  ASSERT_EQ(jobs.size(), 4u);
  ExpectCompleteOnce(dir / "out", jobs);
  const std::map<std::string, Record> records = ById(dir / "out");
  EXPECT_EQ(records.at(jobs[1].id)["sweep"],
            Record({{"friction", 0.3}, {"mass", 2.0}, {"sensor_noise", 1.0}}));
  EXPECT_EQ(records.at(jobs[1].id)["goal"], "fail");
  EXPECT_EQ(records.at(jobs[2].id)["sweep"],
            Record({{"friction", 1.0}, {"mass", 2.0}, {"sensor_noise", 0.0}}));
  EXPECT_EQ(records.at(jobs[2].id)["goal"], "pass");
  EXPECT_THAT(ReadText(dir / "out/jobs" / jobs[1].id / "worker.log"),
              HasSubstr(" --friction-scale 0.3 --mass-scale 2 --sensor-noise 1 --images\n"));
  EXPECT_THAT(ran.err, HasSubstr("scenarios/a.scenario.yaml seed 0 friction 0.3, mass 2, sensor_noise 1 ("));

  const auto rows = testing::ParseCsv(ReadText(dir / "out/summary.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(std::vector<std::string>(rows[0].end() - 3, rows[0].end()),
            (std::vector<std::string>{"sweep_friction", "sweep_mass", "sweep_sensor_noise"}));
  EXPECT_EQ(std::vector<std::string>(rows[2].end() - 3, rows[2].end()),
            (std::vector<std::string>{"0.3", "2", "1"}));
  EXPECT_EQ(rows[2][4], "");  // no similarity sweep

  const std::string report = ReadText(dir / "out/report.html");
  EXPECT_THAT(report, HasSubstr("<title>Program success rate against the object friction scale</title>"));
  EXPECT_THAT(report, HasSubstr("<title>object friction scale 0.3: 0/2 (0 %, 95 % CI 0\u201366 %)</title>"));
  EXPECT_THAT(report, HasSubstr("<title>Program success rate against the sensor noise scale</title>"));
  EXPECT_THAT(report, HasSubstr("<title>sensor noise scale 0: 1/2 (50 %, 95 % CI 9\u201391 %)</title>"));

  // A rerun finds every job done; compare matches the jobs value by value.
  const Ran again = Roboflow(dir, {"batch", "robust.suite.yaml", "--out", "out"}, kQuick);
  EXPECT_THAT(again.err, HasSubstr("(0 run now, 4 done before, 0 recovered)"));
  ASSERT_EQ(Roboflow(dir, {"batch", "robust.suite.yaml", "--out", "fixed"}, kQuick).exit_code, 0);
  const Ran compared = Roboflow(dir, {"compare", "out", "fixed"});
  EXPECT_THAT(compared.out,
              HasSubstr("IMPROVED   programs/pick_block.flow.yaml  scenarios/a.scenario.yaml  seed 0 "
                        "friction 0.3 mass 2 sensor_noise 0\n"));
  EXPECT_THAT(compared.out,
              HasSubstr("4 jobs: 0 regressed, 2 improved, 0 changed, 2 unchanged, 0 added, 0 removed\n"));
}

// A batch folder written before the robustness sweeps (the committed
// baseline) still compares, merges and compares again unchanged.
TEST(BatchCommandTest, AnOldBatchFolderStillComparesAndMerges) {
  Scratch dir;
  const std::string baseline = (std::filesystem::path(ROBOFLOW_SOURCE_DIR) / "results" / "baseline").string();
  const std::size_t jobs = Lines(ReadText(std::filesystem::path(baseline) / "results.jsonl")).size();
  const std::string clean = std::to_string(jobs) + " jobs: 0 regressed, 0 improved, 0 changed, " +
                            std::to_string(jobs) + " unchanged, 0 added, 0 removed\n";
  const Ran itself = Roboflow(dir, {"compare", baseline, baseline});
  EXPECT_EQ(itself.exit_code, 0) << itself.err;
  EXPECT_THAT(itself.out, HasSubstr(clean));
  const Ran merged = Roboflow(dir, {"merge", baseline, "-o", "merged"});
  EXPECT_EQ(merged.exit_code, 0) << merged.err;
  const auto rows = testing::ParseCsv(ReadText(dir / "merged/summary.csv"));
  ASSERT_EQ(rows.size(), jobs + 1);
  EXPECT_EQ(rows[0].back(), "sweep_sensor_noise");
  EXPECT_EQ(rows[1].back(), "");
  const Ran compared = Roboflow(dir, {"compare", baseline, "merged"});
  EXPECT_EQ(compared.exit_code, 0) << compared.err;
  EXPECT_THAT(compared.out, HasSubstr(clean));
}

TEST(BatchCommandTest, RerunSkipsFinishedJobsAndRunsOnlyChangedOnes) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  ASSERT_EQ(Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"}, kQuick).exit_code, 0);
  const std::string results = ReadText(dir / "out/results.jsonl");

  Ran again = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"}, kQuick);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err,
              ::testing::StartsWith("batch small: 8 jobs, 8 ok, 0 failed (0 run now, 8 done before, 0 "
                                    "recovered); results in out; workers' peak memory (max_rss_mb) median "));
  EXPECT_EQ(Lines(again.err).size(), 1u) << again.err;
  EXPECT_EQ(ReadText(dir / "out/results.jsonl"), results);

  // A changed scenario file gives its jobs new ids: only they run again.
  dir.Write("scenarios/b.scenario.yaml", testing::ScenarioText("b", true) + "# moved the bin\n");
  again = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"}, kQuick);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err,
              HasSubstr("8 jobs, 8 ok, 0 failed (2 run now, 6 done before, 0 recovered); results in "
                        "out; 2 records of jobs no longer in the suite ignored; workers' peak memory"));
  EXPECT_EQ(Records(dir / "out").size(), 10u);
  EXPECT_EQ(testing::ParseCsv(ReadText(dir / "out/summary.csv")).size(), 9u);
}

TEST(BatchCommandTest, CrashedWorkerIsRecordedAndTheOthersComplete) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const Ran ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out", "--jobs", "2"},
                           With(kQuick, "ROBOFLOW_TEST_FAULT", "crash@b.scenario.yaml"));
  EXPECT_EQ(ran.exit_code, 1) << ran.err;
  const std::vector<Job> jobs = PlannedJobs(suite);
  ExpectCompleteOnce(dir / "out", jobs);
  const std::map<std::string, Record> records = ById(dir / "out");
  for (const Job& job : jobs) {
    const Record& record = records.at(job.id);
    if (job.scenario == "scenarios/b.scenario.yaml") {
      EXPECT_EQ(record["status"], "crash");
      EXPECT_EQ(record["worker"]["signal"], SIGABRT);
      EXPECT_EQ(record["expected"], false);
      const std::string error = record["error"];
      EXPECT_THAT(error, HasSubstr("worker died from SIGABRT (Aborted); last lines of worker.log:\n"));
      EXPECT_THAT(error, HasSubstr("test_worker: injected crash, aborting"));
    } else {
      EXPECT_EQ(record["status"], "ok") << job.scenario;
    }
  }
  EXPECT_THAT(ran.err, HasSubstr("batch small: 8 jobs, 6 ok, 2 failed (8 run now"));
  EXPECT_THAT(ran.err,
              HasSubstr(" crash result=null goal=null expected=false: programs/pick_block.flow.yaml on "
                        "scenarios/b.scenario.yaml seed 1"));
}

TEST(BatchCommandTest, WorkerExitingWithoutAResultIsAnError) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const Ran ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"},
                           With(kQuick, "ROBOFLOW_TEST_FAULT", "exit@c.scenario.yaml#1"));
  EXPECT_EQ(ran.exit_code, 1) << ran.err;
  const std::vector<Job> jobs = PlannedJobs(suite);
  const Record record = ById(dir / "out").at(jobs[5].id);
  EXPECT_EQ(record["status"], "error");
  EXPECT_TRUE(record["expected"].is_null());
  EXPECT_THAT(
      record["error"].get<std::string>(),
      HasSubstr("worker exited with code 4 without a usable result.json (no result.json); last lines of "
                "worker.log:\n"));
  EXPECT_THAT(record["error"].get<std::string>(), HasSubstr("test_worker: injected exit without a result"));
}

TEST(BatchCommandTest, JobOverItsTimeoutIsKilledWithEverythingItStarted) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  std::filesystem::create_directories(dir / "pids");
  Environment environment = With(kQuick, "ROBOFLOW_TEST_FAULT", "hang@a.scenario.yaml#0");
  environment["ROBOFLOW_TEST_WORKER_PID_DIR"] = (dir / "pids").string();
  const Ran ran = Roboflow(
      dir, {"batch", "suite.suite.yaml", "--out", "out", "--jobs", "2", "--timeout", "3"}, environment);
  EXPECT_EQ(ran.exit_code, 1) << ran.err;
  const std::vector<Job> jobs = PlannedJobs(suite);
  const std::map<std::string, Record> records = ById(dir / "out");
  const Record& hung = records.at(jobs[0].id);
  EXPECT_EQ(hung["status"], "timeout");
  EXPECT_THAT(
      hung["error"].get<std::string>(),
      HasSubstr("wall-clock limit of 3 s (--timeout) exceeded: the batch killed the worker; last lines "
                "of worker.log:\n"));
  EXPECT_THAT(hung["error"].get<std::string>(), HasSubstr("test_worker: injected hang"));
  EXPECT_GE(hung["wall_time"].get<double>(), 3.0);
  for (size_t i = 1; i < jobs.size(); ++i) EXPECT_EQ(records.at(jobs[i].id)["status"], "ok");
  ExpectAllDead(dir / "pids");  // the hung worker and the child it forked
}

TEST(BatchCommandTest, KilledCoordinatorLosesNoFinishedJobAndRecordsEachOnce) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const std::vector<Job> jobs = PlannedJobs(suite);
  std::filesystem::create_directories(dir / "pids");
  Environment environment = {{"ROBOFLOW_TEST_WORKER_SLEEP_MS", "40"},
                             {"ROBOFLOW_TEST_WORKER_PID_DIR", (dir / "pids").string()}};
  const std::vector<std::string> command = {"batch", "suite.suite.yaml", "--out", "out", "--jobs", "2"};

  // First a kill once some jobs are recorded, so the batch is surely mid-way.
  std::filesystem::create_directories(dir / "out");  // watched from the start
  pid_t pid = Spawn(dir, command, environment);
  ASSERT_TRUE(testing::WaitForChange(
      dir / "out", [&] { return Lines(ReadText(dir / "out/results.jsonl")).size() >= 2; }, pid));
  ::kill(pid, SIGKILL);
  Finish(dir, pid);
  const size_t after_first_kill = Records(dir / "out").size();
  EXPECT_GE(after_first_kill, 2u);
  EXPECT_LT(after_first_kill, jobs.size());
  ExpectAllDead(dir / "pids");  // workers die with their coordinator (PR_SET_PDEATHSIG)

  // Then kills at assorted moments of later runs (startup, adoption,
  // mid-job): right away, and after the k-th wake-up on a change in the
  // output folder (its own lock, job folders, renames, appends).
  for (int changes : {0, 1, 2, 4, 7, 11, 16}) {
    pid = Spawn(dir, command, environment);
    int seen = 0;
    testing::WaitForChange(
        dir / "out", [&] { return seen++ >= changes || !testing::Alive(pid); }, pid);
    ::kill(pid, SIGKILL);
    Finish(dir, pid);
    std::set<std::string> ids;
    for (const Record& record : Records(dir / "out"))
      EXPECT_TRUE(ids.insert(record["job"].get<std::string>()).second) << "recorded twice after a kill";
  }

  const Ran last = Roboflow(dir, command, environment);
  EXPECT_EQ(last.exit_code, 0) << last.err;
  ExpectCompleteOnce(dir / "out", jobs);
  EXPECT_THAT(last.err, HasSubstr("batch small: 8 jobs, 8 ok, 0 failed ("));
}

// SIGTERM, then SIGINT (a Ctrl-C), to the coordinator mid-way: it stops its
// workers, keeps what finished, says how to go on and exits 128 + signal;
// the rerun records the rest, each job once.
TEST(BatchCommandTest, TerminatedCoordinatorStopsItsWorkersAndARerunResumes) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const std::vector<Job> jobs = PlannedJobs(suite);
  std::filesystem::create_directories(dir / "pids");
  const Environment environment = {{"ROBOFLOW_TEST_WORKER_SLEEP_MS", "300"},
                                   {"ROBOFLOW_TEST_WORKER_PID_DIR", (dir / "pids").string()}};
  const std::vector<std::string> command = {"batch", "suite.suite.yaml", "--out", "out", "--jobs", "2"};
  std::filesystem::create_directories(dir / "out");
  size_t recorded = 0;
  for (const auto& [signal_number, name] : {std::pair{SIGTERM, "SIGTERM"}, std::pair{SIGINT, "SIGINT"}}) {
    SCOPED_TRACE(name);
    const pid_t pid = Spawn(dir, command, environment);
    ASSERT_TRUE(testing::WaitForChange(
        dir / "out", [&] { return Lines(ReadText(dir / "out/results.jsonl")).size() >= recorded + 2; }, pid));
    ::kill(pid, signal_number);
    const Ran stopped = Finish(dir, pid);
    EXPECT_EQ(stopped.exit_code, 128 + signal_number) << stopped.err;
    EXPECT_THAT(stopped.err, HasSubstr(std::string("roboflow batch: interrupted by ") + name + ": "));
    EXPECT_THAT(stopped.err,
                HasSubstr(" of 8 jobs recorded in " + (dir / "out/results.jsonl").string() + ", "));
    EXPECT_THAT(stopped.err, HasSubstr("run the same command again to run the rest\n"));
    ExpectAllDead(dir / "pids");
    EXPECT_THAT(TemporaryFolders(dir / "out"), ::testing::IsEmpty());
    std::set<std::string> ids;
    for (const Record& record : Records(dir / "out"))
      EXPECT_TRUE(ids.insert(record["job"].get<std::string>()).second) << "recorded twice";
    EXPECT_GE(ids.size(), recorded + 2);
    EXPECT_LT(ids.size(), jobs.size());
    recorded = ids.size();
  }
  const Ran last = Roboflow(dir, command, environment);
  EXPECT_EQ(last.exit_code, 0) << last.err;
  ExpectCompleteOnce(dir / "out", jobs);
}

// A worker, not the coordinator, is sent SIGTERM mid-job, as `scancel`
// signals every process of a Slurm task and the worker can die before the
// coordinator takes its own signal: that is the batch being stopped, not a
// crash of the job. The coordinator stops as if signalled itself (exit
// 128 + 15, the same message), the job is not recorded (no "worker died
// from SIGTERM" record that a compare would call a regression), its folder
// is gone, and the rerun runs it and records every job once.
TEST(BatchCommandTest, AWorkerTerminatedFromOutsideStopsTheBatchWithoutARecord) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const std::vector<Job> jobs = PlannedJobs(suite);
  std::filesystem::create_directories(dir / "pids");
  // Workers that take 2 s: the one found running below is still in its job
  // when the signal reaches it.
  const Environment environment = {{"ROBOFLOW_TEST_WORKER_SLEEP_MS", "2000"},
                                   {"ROBOFLOW_TEST_WORKER_PID_DIR", (dir / "pids").string()}};
  const std::vector<std::string> command = {"batch", "suite.suite.yaml", "--out", "out", "--jobs", "2"};
  std::filesystem::create_directories(dir / "out");
  const pid_t pid = Spawn(dir, command, environment);
  // A worker running now: its pid file is there and it is neither gone nor
  // a zombie (kill(pid, 0) alone would take one that has just ended).
  const auto running_worker = [&]() -> pid_t {
    for (const auto& entry : std::filesystem::directory_iterator(dir / "pids")) {
      const pid_t candidate = std::stoi(entry.path().filename().string());
      const std::string stat = ReadText("/proc/" + std::to_string(candidate) + "/stat");
      const std::size_t name_end = stat.rfind(')');
      if (name_end != std::string::npos && name_end + 2 < stat.size() && stat[name_end + 2] != 'Z')
        return candidate;
    }
    return 0;
  };
  pid_t worker = 0;
  ASSERT_TRUE(testing::WaitForChange(
      dir / "pids", [&] { return (worker = running_worker()) > 0; }, pid))
      << "no worker started";
  ::kill(worker, SIGTERM);
  const Ran stopped = Finish(dir, pid);
  EXPECT_EQ(stopped.exit_code, 128 + SIGTERM) << stopped.err;
  EXPECT_THAT(stopped.err, HasSubstr("roboflow batch: interrupted by SIGTERM: "));
  EXPECT_THAT(stopped.err, HasSubstr("run the same command again to run the rest\n"));
  ExpectAllDead(dir / "pids");
  EXPECT_THAT(TemporaryFolders(dir / "out"), ::testing::IsEmpty());
  const std::vector<Record> records = Records(dir / "out");
  EXPECT_LT(records.size(), jobs.size());
  for (const Record& record : records) {
    EXPECT_EQ(record["status"], "ok") << record.dump();
    EXPECT_TRUE(record["error"].is_null()) << record.dump();
  }
  const Ran last = Roboflow(dir, command, environment);
  EXPECT_EQ(last.exit_code, 0) << last.err;
  ExpectCompleteOnce(dir / "out", jobs);
}

// results.jsonl cannot grow past 3000 bytes (RLIMIT_FSIZE, as a disk that
// fills up): the batch stops with the error, the file holds only whole
// records, and a rerun with room completes every job once (the job whose
// line did not fit is adopted from its folder).
TEST(BatchCommandTest, AFullDiskStopsTheBatchWithWholeRecordsAndARerunCompletes) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const std::vector<Job> jobs = PlannedJobs(suite);
  const std::vector<std::string> command = {"batch", "suite.suite.yaml", "--out", "out", "--no-images"};
  const Ran full = Finish(dir, Spawn(dir, command, kQuick, {"/usr/bin/prlimit", "--fsize=3000", "--"}));
  EXPECT_EQ(full.exit_code, 4) << full.err;
  EXPECT_THAT(full.err, HasSubstr("roboflow batch: cannot append to " + (dir / "out/results.jsonl").string() +
                                  ": File too large\n"));
  const std::string text = ReadText(dir / "out/results.jsonl");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_LE(text.size(), 3000u);
  const std::vector<std::string> lines = Lines(text);
  EXPECT_LT(lines.size(), jobs.size());
  for (const std::string& line : lines)
    EXPECT_FALSE(Record::parse(line, nullptr, false).is_discarded()) << line;
  const Ran rerun = Roboflow(dir, command, kQuick);
  EXPECT_EQ(rerun.exit_code, 0) << rerun.err;
  ExpectCompleteOnce(dir / "out", jobs);
}

// An output folder the batch may not write into: a clear error, exit 4,
// nothing run. (As root, permissions do not stop writes: the batch then
// runs as nobody.)
TEST(BatchCommandTest, AnOutputFolderItCannotWriteIsAClearError) {
  Scratch dir;
  testing::WriteSuite(dir);
  std::filesystem::create_directories(dir / "out");
  std::filesystem::permissions(dir / "out",
                               std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec |
                                   std::filesystem::perms::group_read | std::filesystem::perms::group_exec |
                                   std::filesystem::perms::others_read | std::filesystem::perms::others_exec);
  // The scratch folder itself is root's 0755: stdout and stderr are opened
  // by the test before the wrapper drops its rights.
  std::vector<std::string> wrapper;
  if (::geteuid() == 0)
    wrapper = {"/usr/bin/setpriv", "--reuid=65534", "--regid=65534", "--clear-groups", "--"};
  const Ran ran = Finish(dir, Spawn(dir, {"batch", "suite.suite.yaml", "--out", "out"}, kQuick, wrapper));
  EXPECT_EQ(ran.exit_code, 4) << ran.err;
  EXPECT_THAT(ran.err, HasSubstr("roboflow batch: cannot write into the output folder " +
                                 (dir / "out").string() + ": Permission denied\n"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out/results.jsonl"));
}

// --memory-limit: the job whose worker runs out of memory gets status
// out_of_memory with the reason, the others finish; --retry-failed runs it
// again.
TEST(BatchCommandTest, AWorkerPastTheMemoryLimitIsRecordedAsOutOfMemory) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const std::vector<Job> jobs = PlannedJobs(suite);
  const Ran ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out", "--memory-limit", "512"},
                           With(kQuick, "ROBOFLOW_TEST_FAULT", "oom@b.scenario.yaml#1"));
  EXPECT_EQ(ran.exit_code, 1) << ran.err;
  std::map<std::string, Record> by_id = ById(dir / "out");
  ASSERT_EQ(by_id.size(), jobs.size());
  int out_of_memory = 0;
  for (const Job& job : jobs) {
    const Record& record = by_id[job.id];
    if (job.scenario == "scenarios/b.scenario.yaml" && job.seed == 1) {
      ++out_of_memory;
      EXPECT_EQ(record["status"], "out_of_memory");
      EXPECT_EQ(record["worker"]["exit_code"], 5);
      EXPECT_THAT(record["error"].get<std::string>(),
                  HasSubstr("worker ran out of memory under --memory-limit 512 MB"));
      EXPECT_THAT(record["error"].get<std::string>(), HasSubstr("roboflow: out of memory"));
    } else {
      EXPECT_EQ(record["status"], "ok") << job.scenario;
    }
  }
  EXPECT_EQ(out_of_memory, 1);
  const Ran retried = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out", "--retry-failed"}, kQuick);
  EXPECT_EQ(retried.exit_code, 0) << retried.err;
  EXPECT_THAT(retried.err, HasSubstr("1 crash/timeout/error jobs run again (--retry-failed)"));
  ExpectCompleteOnce(dir / "out", jobs);
}

TEST(BatchCommandTest, TornLastLineIsRepairedAndItsJobRecoveredFromItsFolder) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  ASSERT_EQ(Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"}, kQuick).exit_code, 0);
  // A kill in the middle of the last append.
  const std::string text = ReadText(dir / "out/results.jsonl");
  const size_t last_start = text.rfind('\n', text.size() - 2) + 1;
  const size_t torn = (text.size() - last_start) / 2;
  std::filesystem::resize_file(dir / "out/results.jsonl", last_start + torn);

  const Ran ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"}, kQuick);
  EXPECT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_THAT(ran.err, HasSubstr("roboflow batch: warning: " + (dir / "out/results.jsonl").string() +
                                 ": cut a torn last line of " + std::to_string(torn) +
                                 " bytes (the previous run was killed while appending)\n"));
  EXPECT_THAT(ran.err, HasSubstr("(0 run now, 7 done before, 1 recovered)"));
  ExpectCompleteOnce(dir / "out", PlannedJobs(suite));
  EXPECT_EQ(ReadText(dir / "out/results.jsonl").size(), text.size());
}

// The record without what legitimately differs between two runs.
Record Verdict(Record record) {
  for (const char* key : {"wall_time", "started", "host", "worker", "max_rss_mb", "test_worker"})
    record.erase(key);
  return record;
}

TEST(BatchCommandTest, ShardsMergedEqualOneFullRun) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const Environment environment = With(kQuick, "ROBOFLOW_TEST_WORKER_GOAL_FAIL", "c.scenario.yaml#1");
  ASSERT_EQ(Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "full"}, environment).exit_code, 0);
  for (int k = 1; k <= 3; ++k) {
    const std::string shard = std::to_string(k) + "/3";
    const Ran ran = Roboflow(
        dir, {"batch", "suite.suite.yaml", "--out", "s" + std::to_string(k), "--shard", shard}, environment);
    EXPECT_EQ(ran.exit_code, 0) << ran.err;
    EXPECT_EQ(Records(dir / ("s" + std::to_string(k))).size(), k == 3 ? 2u : 3u);
  }
  const Ran merged = Roboflow(dir, {"merge", "s1", "s2", "s3", "-o", "merged"});
  EXPECT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.err,
            "merge: 8 jobs, 8 recorded, 0 missing, 0 duplicate records dropped; results in merged\n");

  const std::map<std::string, Record> full = ById(dir / "full");
  const std::map<std::string, Record> combined = ById(dir / "merged");
  ASSERT_EQ(combined.size(), full.size());
  for (const auto& [id, record] : full) {
    ASSERT_TRUE(combined.contains(id)) << id;
    EXPECT_EQ(Verdict(combined.at(id)), Verdict(record)) << id;
    EXPECT_TRUE(std::filesystem::exists(dir / "merged/jobs" / id / "trace.jsonl"));
  }
  // summary.csv agrees but for what is measured: wall time and peak memory.
  auto rows = [](const std::filesystem::path& file) {
    auto table = testing::ParseCsv(ReadText(file));
    for (auto& row : table) {
      row.erase(row.begin() + 14);
      row.erase(row.begin() + 11);
    }
    return table;
  };
  EXPECT_EQ(rows(dir / "merged/summary.csv"), rows(dir / "full/summary.csv"));

  const Ran partial = Roboflow(dir, {"merge", "s1", "s2", "-o", "partial"});
  EXPECT_EQ(partial.exit_code, 1);
  const std::vector<Job> jobs = PlannedJobs(suite);
  EXPECT_EQ(partial.err,
            "missing: " + jobs[2].id +
                " programs/pick_block.flow.yaml on scenarios/b.scenario.yaml "
                "seed 0\nmissing: " +
                jobs[5].id +
                " programs/pick_block.flow.yaml on "
                "scenarios/c.scenario.yaml seed 1\nmerge: 8 jobs, 6 recorded, 2 missing, 0 duplicate "
                "records dropped; results in partial\n");
}

// `--shard slurm` inside task 2 of `sbatch --array=1-3`: the same share as
// `--shard 2/3`; outside an array task, or with Slurm's CPU count unusable
// as the default of --jobs, a bad command line.
TEST(BatchCommandTest, ShardSlurmRunsTheArrayTasksShare) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const Environment task = With(With(With(With(kQuick, "SLURM_JOB_ID", "31"), "SLURM_ARRAY_TASK_ID", "2"),
                                     "SLURM_ARRAY_TASK_COUNT", "3"),
                                "SLURM_ARRAY_TASK_MIN", "1");
  Ran ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "task2", "--shard", "slurm"},
                     With(task, "SLURM_CPUS_PER_TASK", "2"));
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_THAT(ReadText(dir / "task2/suite.yaml"), HasSubstr("\n  shard: 2/3\n"));
  std::set<std::string> recorded;
  for (const auto& [id, record] : ById(dir / "task2")) recorded.insert(id);
  std::set<std::string> share;
  for (const Job& job : JobsOfShard(PlannedJobs(suite), {2, 3})) share.insert(job.id);
  EXPECT_EQ(recorded, share);

  ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "none", "--shard", "slurm"},
                 With(kQuick, "SLURM_JOB_ID", "31"));
  EXPECT_EQ(ran.exit_code, 2);
  EXPECT_EQ(ran.err,
            "roboflow batch: --shard slurm: SLURM_ARRAY_TASK_ID is not set: Slurm job 31 is not a job array "
            "(submit it with sbatch --array=1-N, or give --shard K/N)\n");
  ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "none", "--shard", "slurm"},
                 With(task, "SLURM_ARRAY_TASK_ID", "4"));
  EXPECT_EQ(ran.exit_code, 2);
  EXPECT_EQ(ran.err,
            "roboflow batch: --shard slurm: SLURM_ARRAY_TASK_ID=4 is outside the array's ids 1 to 3 "
            "(SLURM_ARRAY_TASK_MIN=1, SLURM_ARRAY_TASK_COUNT=3)\n");
  ran =
      Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "none"}, With(kQuick, "SLURM_CPUS_PER_TASK", "0"));
  EXPECT_EQ(ran.exit_code, 2);
  EXPECT_EQ(ran.err,
            "roboflow batch: SLURM_CPUS_PER_TASK='0' (the default of --jobs in a Slurm job) is not a whole "
            "number from 1 to 1024; give --jobs N\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "none"));
  // An explicit --jobs does not look at it.
  ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "explicit", "--jobs", "2"},
                 With(kQuick, "SLURM_CPUS_PER_TASK", "0"));
  EXPECT_EQ(ran.exit_code, 0) << ran.err;
}

TEST(BatchCommandTest, CompareFindsARegressionAndExitsOne) {
  Scratch dir;
  testing::WriteSuite(dir);
  ASSERT_EQ(Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "baseline"}, kQuick).exit_code, 0);
  const Ran worse = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "new"},
                             With(kQuick, "ROBOFLOW_TEST_WORKER_GOAL_FAIL", "b.scenario.yaml"));
  EXPECT_EQ(worse.exit_code, 1);

  const Ran compared = Roboflow(dir, {"compare", "baseline", "new"});
  EXPECT_EQ(compared.exit_code, 1) << compared.err;
  EXPECT_THAT(compared.out,
              HasSubstr("REGRESSED  programs/pick_block.flow.yaml  scenarios/b.scenario.yaml  seed 0\n"
                        "           goal pass -> fail\n           expected true -> false\n"
                        "           result success -> failure\n"
                        "           edges no longer taken: main/pick.success\n"
                        "           edges newly taken: main/pick.failure\n"));
  EXPECT_THAT(compared.out,
              HasSubstr("8 jobs: 2 regressed, 0 improved, 0 changed, 6 unchanged, 0 added, 0 removed\n"));
  EXPECT_EQ(compared.err, "compare: 2 regressed, 0 improved, 0 changed, 6 unchanged, 0 added, 0 removed\n");

  const Ran json = Roboflow(dir, {"compare", "baseline", "new", "--json"});
  EXPECT_EQ(json.exit_code, 1);
  const Record parsed = Record::parse(json.out, nullptr, false);
  ASSERT_FALSE(parsed.is_discarded()) << json.out;
  EXPECT_EQ(parsed["summary"]["regressed"], 2);

  // The other way round the same jobs improved; a folder against itself is clean.
  EXPECT_EQ(Roboflow(dir, {"compare", "new", "baseline"}).exit_code, 0);
  EXPECT_EQ(Roboflow(dir, {"compare", "baseline", "baseline"}).exit_code, 0);
}

TEST(BatchCommandTest, CompareMatchesJobsAcrossFileEdits) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  ASSERT_EQ(Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "baseline"}, kQuick).exit_code, 0);
  const std::vector<Job> before = PlannedJobs(suite);
  dir.Write("programs/pick_block.flow.yaml", std::string(testing::kProgram) + "# reworded nothing\n");
  const std::vector<Job> after = PlannedJobs(suite);
  for (size_t i = 0; i < before.size(); ++i) ASSERT_NE(before[i].id, after[i].id);
  ASSERT_EQ(Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "new"}, kQuick).exit_code, 0);
  const Ran compared = Roboflow(dir, {"compare", "baseline", "new"});
  EXPECT_EQ(compared.exit_code, 0) << compared.err;
  EXPECT_EQ(compared.out,
            "5 success rates: 0 regressed, 0 improved, 5 overlap the baseline's (95 % Wilson intervals)\n"
            "8 jobs: 0 regressed, 0 improved, 0 changed, 8 unchanged, 0 added, 0 removed\n");
}

TEST(BatchCommandTest, SummaryCsvQuotesErrorTexts) {
  Scratch dir;
  testing::WriteSuite(dir);
  const std::string error = "gripper slipped, \"twice\"\nthen gave up";
  ASSERT_EQ(Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"},
                     With(kQuick, "ROBOFLOW_TEST_WORKER_ERROR_TEXT", error))
                .exit_code,
            0);
  const auto rows = testing::ParseCsv(ReadText(dir / "out/summary.csv"));
  ASSERT_EQ(rows.size(), 9u);
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), kSummaryColumns.size());
    EXPECT_EQ(rows[i][13], error);
    EXPECT_EQ(rows[i][5], "ok");
  }
}

TEST(BatchCommandTest, ReportLinksImagesAndReplayPagesFromTheFolder) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const Ran ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"},
                           With(kQuick, "ROBOFLOW_TEST_WORKER_GOAL_FAIL", "b.scenario.yaml#1"));
  EXPECT_EQ(ran.exit_code, 1) << ran.err;
  std::set<std::string> top;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "out"))
    top.insert(entry.path().filename());
  EXPECT_EQ(top, (std::set<std::string>{".lock", "jobs", "report.html", "results.jsonl", "suite.yaml",
                                        "summary.csv"}));
  const std::string html = ReadText(dir / "out/report.html");
  EXPECT_THAT(testing::UnresolvedReferences(html, dir / "out"), ::testing::IsEmpty());
  EXPECT_THAT(html, HasSubstr("<svg"));
  const std::vector<Job> jobs = PlannedJobs(suite);
  EXPECT_THAT(html, HasSubstr("<section class=\"job unexpected-job\" id=\"fail-" + jobs[3].id + "\">"));
  // Its last frame as the one embedded thumbnail, linked to the image in
  // its folder; no image is embedded as it is.
  EXPECT_THAT(html, HasSubstr("<a href=\"jobs/" + jobs[3].id + "/images/step_002.png\"><img"));
  EXPECT_THAT(html, Not(HasSubstr("data:image/png")));
  size_t thumbnails = 0;
  for (size_t at = html.find("data:image/jpeg"); at != std::string::npos;
       at = html.find("data:image/jpeg", at + 1))
    ++thumbnails;
  EXPECT_EQ(thumbnails, 1u);
  // Every job with a trace has its replay page, linked from the report.
  for (const Job& job : jobs) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "out/jobs" / job.id / "replay.html")) << job.id;
    EXPECT_THAT(html, HasSubstr("<a href=\"jobs/" + job.id + "/replay.html\">replay</a>"));
  }
}

// --video all passes --video to every worker; --video failed keeps only the
// videos of jobs that failed, and says so in the others' records.
TEST(BatchCommandTest, VideoOfFailedJobsOrOfAll) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const Environment fail_one = With(kQuick, "ROBOFLOW_TEST_WORKER_GOAL_FAIL", "b.scenario.yaml#1");
  EXPECT_EQ(Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "failed", "--video", "failed"}, fail_one)
                .exit_code,
            1);
  EXPECT_EQ(
      Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "all", "--video", "all"}, fail_one).exit_code, 1);
  const std::vector<Job> jobs = PlannedJobs(suite);
  for (const Job& job : jobs) {
    const bool failed = job.scenario == "scenarios/b.scenario.yaml" && job.seed == 1;
    EXPECT_THAT(ReadText(dir / "failed/jobs" / job.id / "worker.log"), HasSubstr(" --video"));
    EXPECT_EQ(std::filesystem::exists(dir / "failed/jobs" / job.id / "video.mp4"), failed) << job.id;
    EXPECT_TRUE(std::filesystem::exists(dir / "all/jobs" / job.id / "video.mp4")) << job.id;
  }
  for (const Record& record : Records(dir / "failed")) {
    const bool failed = record["expected"] == false;
    EXPECT_EQ(record["video"], failed ? Record("video.mp4") : Record(nullptr)) << record.dump();
  }
  for (const Record& record : Records(dir / "all")) EXPECT_EQ(record["video"], "video.mp4");
  const Ran bad = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "bad", "--video", "some"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--video"));
}

// A crashed job stays recorded as a crash on a plain rerun; with
// --retry-failed it runs again and its new record replaces the old line.
TEST(BatchCommandTest, RetryFailedRunsCrashedJobsAgain) {
  Scratch dir;
  testing::WriteSuite(dir);
  const Ran crashed = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"},
                               With(kQuick, "ROBOFLOW_TEST_FAULT", "crash@b.scenario.yaml#1"));
  EXPECT_EQ(crashed.exit_code, 1);
  const Ran again = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"}, kQuick);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_THAT(again.err, HasSubstr("(0 run now, 8 done before, 0 recovered)"));
  const Ran retried = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out", "--retry-failed"}, kQuick);
  EXPECT_EQ(retried.exit_code, 0) << retried.err;
  EXPECT_THAT(retried.err, HasSubstr("(1 run now, 7 done before, 0 recovered)"));
  EXPECT_THAT(retried.err, HasSubstr("; 1 crash/timeout/error jobs run again (--retry-failed)"));
  const std::vector<Record> records = Records(dir / "out");
  ASSERT_EQ(records.size(), static_cast<size_t>(testing::kSuiteJobs));  // one line per job, still
  for (const Record& record : records) EXPECT_EQ(record["status"], "ok") << record.dump();
}

// Each record says when and on which host its worker started.
TEST(BatchCommandTest, RecordsCarryStartTimeAndHost) {
  Scratch dir;
  testing::WriteSuite(dir);
  ASSERT_EQ(Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"}, kQuick).exit_code, 0);
  char host[256] = {};
  ASSERT_EQ(::gethostname(host, sizeof(host) - 1), 0);
  for (const Record& record : Records(dir / "out")) {
    ASSERT_TRUE(record.contains("started")) << record.dump();
    const std::string started = record["started"];
    EXPECT_EQ(started.size(), 24u) << started;  // 2026-12-21T14:52:07.123Z
    EXPECT_EQ(started[10], 'T');
    EXPECT_EQ(started.back(), 'Z');
    EXPECT_EQ(record["host"], std::string(host));
    // After the worker's fields, before the extra ones the worker added.
    std::vector<std::string> keys;
    for (auto it = record.begin(); it != record.end(); ++it) keys.push_back(it.key());
    const auto at = [&](const std::string& key) {
      return std::find(keys.begin(), keys.end(), key) - keys.begin();
    };
    EXPECT_LT(at("worker"), at("started"));
    EXPECT_LT(at("host"), at("test_worker"));
  }
}

TEST(BatchCommandTest, BadInputsGiveTheirExitCodesAndMessages) {
  Scratch dir;
  testing::WriteSuite(dir);
  dir.Write("bad.suite.yaml",
            "roboflow_suite: 1\nname: bad\nentries:\n  - program: programs/pick_block.flow.yaml\n"
            "    scenarios: [scenarios/none*.scenario.yaml]\n");
  Ran ran = Roboflow(dir, {"batch", "bad.suite.yaml", "--out", "out"});
  EXPECT_EQ(ran.exit_code, 3);
  EXPECT_THAT(ran.err,
              HasSubstr("bad.suite.yaml:5:17: error[suite]: scenario pattern 'scenarios/none*.scenario.yaml' "
                        "matches no file"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));

  ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--shard", "4/3"});
  EXPECT_EQ(ran.exit_code, 2);
  EXPECT_EQ(ran.err, "roboflow batch: --shard 4/3: need 1 <= K <= N <= 100000\n");
  EXPECT_EQ(Roboflow(dir, {"batch", "suite.suite.yaml", "--jobs", "0"}).exit_code, 2);
  EXPECT_EQ(Roboflow(dir, {"batch", "suite.suite.yaml", "--timeout", "-1"}).exit_code, 2);

  ran = Roboflow(dir, {"compare", "nowhere", "nowhere"});
  EXPECT_EQ(ran.exit_code, 3);
  EXPECT_EQ(ran.err, "roboflow compare: nowhere: not a folder\n");
  ran = Roboflow(dir, {"merge", "nowhere", "-o", "m"});
  EXPECT_EQ(ran.exit_code, 3);
}

TEST(BatchCommandTest, AFolderInUseByAnotherBatchIsRefused) {
  Scratch dir;
  testing::WriteSuite(dir);
  std::filesystem::create_directories(dir / "out");
  const int fd = ::open((dir / "out/.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  const Ran ran = Roboflow(dir, {"batch", "suite.suite.yaml", "--out", "out"}, kQuick);
  ::close(fd);
  EXPECT_EQ(ran.exit_code, 2);
  EXPECT_EQ(ran.err, "roboflow batch: out is in use by another roboflow batch (its .lock is held)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out/results.jsonl"));
}

// The real worker, `roboflow run` of this same binary, on a one-node
// program: what the batch relies on in a real record, and the fault flag
// that `run` honours for these tests.
TEST(BatchCommandTest, RealRunWorkerEndToEnd) {
  Scratch dir;
  testing::WriteSuite(dir);
  dir.Write("programs/look.flow.yaml",
            "roboflow: 1\nname: look\nmain: main\ngraphs:\n  main:\n    start: look\n"
            "    nodes:\n      look:\n        look_at: {pan: 0.2, tilt: 0.8}\n"
            "        next: done\n      done: success\n");
  dir.Write("real.suite.yaml",
            "roboflow_suite: 1\nname: real\nentries:\n  - program: programs/look.flow.yaml\n"
            "    scenarios: [scenarios/c.scenario.yaml]\n");
  const Environment real = {{"ROBOFLOW_BATCH_WORKER", ""}};
  const Ran ran = Roboflow(dir, {"batch", "real.suite.yaml", "--out", "out", "--timeout", "600"}, real);
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  const std::vector<Record> records = Records(dir / "out");
  ASSERT_EQ(records.size(), 1u);
  const Record& record = records[0];
  const std::string id = record["job"];
  EXPECT_EQ(record["program"], "programs/look.flow.yaml");
  EXPECT_EQ(record["status"], "ok");
  EXPECT_EQ(record["result"], "success");
  EXPECT_EQ(record["goal"], "fail");  // the block was never put in the bin
  EXPECT_TRUE(record["expected"].is_null());
  EXPECT_EQ(record["edges"], Record({{"main/look.done", 1}}));
  EXPECT_EQ(record["versions"]["mujoco"], "2.2.2");
  EXPECT_GT(record["steps"].get<long long>(), 0);
  EXPECT_EQ(record["trace"], "jobs/" + id + "/trace.jsonl");
  EXPECT_FALSE(Lines(ReadText(dir / "out/jobs" / id / "trace.jsonl")).empty());
  int images = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "out/jobs" / id / "images"))
    images += entry.path().extension() == ".png";
  EXPECT_GT(images, 0);
  // The goal failed: the report shows the job with its images.
  const std::string html = ReadText(dir / "out/report.html");
  EXPECT_THAT(html, HasSubstr("id=\"fail-" + id + "\""));
  EXPECT_THAT(html,
              HasSubstr("src=\"data:image/jpeg;base64,"));  // the one thumbnail of an unexpected failure
  EXPECT_THAT(html, HasSubstr("_head.png\">last head frame</a>"));
  EXPECT_THAT(testing::UnresolvedReferences(html, dir / "out"), ::testing::IsEmpty());
  // Its replay page: every step of the trace, each frame the trace lists.
  const std::string replay = ReadText(dir / "out/jobs" / id / "replay.html");
  EXPECT_THAT(testing::UnresolvedReferences(replay, dir / "out/jobs" / id, true), ::testing::IsEmpty());
  for (const std::string& line : Lines(ReadText(dir / "out/jobs" / id / "trace.jsonl"))) {
    const Record step = Record::parse(line);
    EXPECT_THAT(replay, HasSubstr("id=\"step-" + step["step"].dump() + "\"")) << line;
    for (const Record& image : step.value("images", Record::array()))
      EXPECT_THAT(replay, HasSubstr("src=\"" + image.get<std::string>() + "\""));
  }

  const Ran crashed = Roboflow(dir, {"batch", "real.suite.yaml", "--out", "crashed"},
                               {{"ROBOFLOW_BATCH_WORKER", ""}, {"ROBOFLOW_TEST_FAULT", "crash"}});
  EXPECT_EQ(crashed.exit_code, 1) << crashed.err;
  const std::vector<Record> crash_records = Records(dir / "crashed");
  ASSERT_EQ(crash_records.size(), 1u);
  EXPECT_EQ(crash_records[0]["status"], "crash");
  EXPECT_EQ(crash_records[0]["worker"]["signal"], SIGABRT);

  // A real worker that never ends (the program looks around for ever, so the
  // worker is stepping MuJoCo when its time is up) is killed at --timeout.
  dir.Write("programs/forever.flow.yaml",
            "roboflow: 1\nname: forever\nmain: main\ngraphs:\n  main:\n    start: left\n"
            "    nodes:\n      left:\n        look_at: {pan: 0.4, tilt: 0.8}\n        next: right\n"
            "      right:\n        look_at: {pan: -0.4, tilt: 0.8}\n        next: stay\n"
            "      stay:\n        navigate: {to: table_1}\n        outputs: {success: left, failure: done}\n"
            "      done: success\n");
  dir.Write("forever.suite.yaml",
            "roboflow_suite: 1\nname: forever\nentries:\n  - program: programs/forever.flow.yaml\n"
            "    scenarios: [scenarios/c.scenario.yaml]\n");
  const Ran timed_out = Roboflow(
      dir, {"batch", "forever.suite.yaml", "--out", "forever", "--timeout", "3", "--no-images"}, real);
  EXPECT_EQ(timed_out.exit_code, 1) << timed_out.err;
  const std::vector<Record> forever = Records(dir / "forever");
  ASSERT_EQ(forever.size(), 1u);
  EXPECT_EQ(forever[0]["status"], "timeout");
  EXPECT_GE(forever[0]["wall_time"].get<double>(), 3.0);
  EXPECT_THAT(forever[0]["error"].get<std::string>(),
              HasSubstr("wall-clock limit of 3 s (--timeout) exceeded"));

  // A real worker given too little address space (it needs about 1.2 GB)
  // fails in an allocation of its own, which ends it as out of memory.
  const Ran starved =
      Roboflow(dir, {"batch", "real.suite.yaml", "--out", "starved", "--memory-limit", "400"}, real);
  EXPECT_EQ(starved.exit_code, 1) << starved.err;
  const std::vector<Record> starved_records = Records(dir / "starved");
  ASSERT_EQ(starved_records.size(), 1u);
  EXPECT_EQ(starved_records[0]["status"], "out_of_memory");
  EXPECT_EQ(starved_records[0]["worker"]["exit_code"], 5);
}

TEST(ProgressPrinterTest, WithoutATerminalPrintsOneLinePerFinishedJob) {
  char* buffer = nullptr;
  size_t size = 0;
  std::FILE* stream = open_memstream(&buffer, &size);
  ProgressPrinter printer(stream, false);
  Job job;
  job.id = "0123456789ab";
  job.program = "p.flow.yaml";
  job.scenario = "s.scenario.yaml";
  job.seed = 3;
  const Record record = {{"status", "timeout"}, {"result", nullptr}, {"goal", nullptr},
                         {"expected", false},   {"wall_time", 2.25}, {"error", "wall-clock limit\nmore"}};
  printer(Progress{nullptr, nullptr, 0, 4, 0, 4, 0, 0, 0.5});  // ticks print nothing
  printer(Progress{&job, &record, 1, 4, 1, 4, 0, 1, 2.5});
  printer.Finish();
  std::fclose(stream);
  EXPECT_EQ(std::string(buffer, size),
            "[1/4] 0123456789ab timeout result=null goal=null expected=false: p.flow.yaml on s.scenario.yaml "
            "seed 3 "
            "(2.2 s): wall-clock limit\n");
  std::free(buffer);
}

TEST(ProgressPrinterTest, OnATerminalRewritesOneLiveLine) {
  char* buffer = nullptr;
  size_t size = 0;
  std::FILE* stream = open_memstream(&buffer, &size);
  ProgressPrinter printer(stream, true);
  printer(Progress{nullptr, nullptr, 2, 10, 0, 8, 2, 0, 1.0});
  const Record record = {{"status", "ok"}};
  Job job;
  printer(Progress{&job, &record, 4, 10, 2, 8, 3, 1, 65.0});
  printer.Finish();
  std::fclose(stream);
  EXPECT_EQ(std::string(buffer, size),
            "\r\033[Kbatch: 2/10 done, 2 ok, 0 failed, 00:01 elapsed, ETA ?"
            "\r\033[Kbatch: 4/10 done, 3 ok, 1 failed, 01:05 elapsed, ETA 03:15\n");
  std::free(buffer);
}

}  // namespace
}  // namespace roboflow::batch
