// Runs the built `roboflow run` / `roboflow demo` on bad input and with the
// batch's test faults: exit codes, stderr and the stdout verdict. Also what
// every command shares (docs/cli.md): the -o/--out spellings, an unknown
// command, errors on stderr only; and what `scene` reports of objects.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "roboflow/core/files.h"
#include "roboflow/test_support/process.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using Outcome = roboflow::test_support::Ran;

// The file's bytes, "" when it is missing.
std::string ReadAll(const std::filesystem::path& file) { return roboflow::core::ReadFile(file).value_or(""); }

fs::path Scratch() {
  const fs::path folder =
      fs::current_path() / "scratch_cli" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(folder);
  return folder;
}

// `roboflow ARGS` in the test's scratch folder; `environment` is one
// NAME=VALUE setting or empty.
Outcome Roboflow(const std::string& args, const std::string& environment = "") {
  roboflow::test_support::ProcessOptions options = roboflow::test_support::InDirectory(Scratch());
  if (const size_t equals = environment.find('='); equals != std::string::npos) {
    options.environment[environment.substr(0, equals)] = environment.substr(equals + 1);
  }
  return roboflow::test_support::RunRoboflow(args, options);
}

TEST(RunCommand, MissingProgramIsBadInputWithResultJson) {
  const Outcome run = Roboflow("run missing.flow.yaml missing.scenario.yaml --out out");
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_THAT(run.err, HasSubstr("missing.flow.yaml: error[io]: cannot read file: no such file\n"));
  // The run never simulated: its verdict is an error, on stderr, last.
  EXPECT_THAT(run.err, ::testing::EndsWith("error: the program is not valid (see the diagnostics above)\n"));
  EXPECT_EQ(run.out, "");
  EXPECT_THAT(ReadAll(Scratch() / "out" / "result.json"), HasSubstr("\"status\": \"error\""));
}

// The record without its wall-clock time, the one field two runs differ in.
nlohmann::json RecordWithoutWallTime(const fs::path& file) {
  nlohmann::json record = nlohmann::json::parse(ReadAll(file));
  record.erase("wall_time");
  return record;
}

TEST(RunCommand, OutHasTheShortSpellingO) {
  const Outcome long_form = Roboflow("run missing.flow.yaml missing.scenario.yaml --out long");
  const Outcome short_form = Roboflow("run missing.flow.yaml missing.scenario.yaml -o short");
  EXPECT_EQ(long_form.exit_code, 3);
  EXPECT_EQ(short_form.exit_code, 3);
  EXPECT_EQ(short_form.err, long_form.err);
  const nlohmann::json record = RecordWithoutWallTime(Scratch() / "long" / "result.json");
  EXPECT_EQ(record["status"], "error");
  EXPECT_EQ(RecordWithoutWallTime(Scratch() / "short" / "result.json"), record);
}

TEST(RunCommand, MissingArgumentsAreABadCommandLine) {
  const Outcome run = Roboflow("run only_one.flow.yaml");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("SCENARIO is required"));
}

TEST(RunCommand, NonPositiveVideoIntervalIsABadCommandLine) {
  const Outcome run = Roboflow("run p.flow.yaml s.scenario.yaml --video-interval 0");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("--video-interval: must be a positive time in s, not 0\n"));
}

TEST(RunCommand, UnknownSensorIsABadCommandLine) {
  const Outcome run = Roboflow("run p.flow.yaml s.scenario.yaml --sensor perfect");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("--sensor: must be kinect or ideal, not perfect\n"));
}

TEST(RunCommand, TestFaultsFollowTheBatchContract) {
  // exit: code 4, no result written.
  Outcome run = Roboflow("run p.flow.yaml s.scenario.yaml --out out", "ROBOFLOW_TEST_FAULT=exit");
  EXPECT_EQ(run.exit_code, 4);
  EXPECT_FALSE(fs::exists(Scratch() / "out" / "result.json"));
  // crash@PATTERN applies only to jobs whose "<scenario>#<seed>" contains it.
  run = Roboflow("run p.flow.yaml s.scenario.yaml --seed 3", "ROBOFLOW_TEST_FAULT=crash@other.scenario");
  EXPECT_EQ(run.exit_code, 3);  // no fault: the missing files are reported
  run = Roboflow("run p.flow.yaml s.scenario.yaml --seed 3",
                 "ROBOFLOW_TEST_FAULT=hang@x,crash@s.scenario.yaml#3");
  EXPECT_EQ(run.signal, SIGABRT);
}

TEST(DemoCommand, MissingDemonstrationIsBadInput) {
  const Outcome run = Roboflow("demo missing.demo.yaml");
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_THAT(run.err, HasSubstr("missing.demo.yaml"));
  EXPECT_EQ(run.out, "");
}

TEST(DemoCommand, OutputFolderTakesEverySpelling) {
  // Each spelling is accepted (a bad command line would exit 2) and leads
  // to the same handling of the demonstration.
  const Outcome reference = Roboflow("demo missing.demo.yaml");
  for (const char* spelling : {"-o", "--out", "--output"}) {
    const Outcome run = Roboflow(std::string("demo missing.demo.yaml ") + spelling + " recorded");
    EXPECT_EQ(run.exit_code, 3) << spelling;
    EXPECT_EQ(run.err, reference.err) << spelling;
    EXPECT_EQ(run.out, "") << spelling;
  }
}

TEST(RoboflowCommand, UnknownCommandIsNamedWithTheKnownOnes) {
  const Outcome run = Roboflow("bogus missing.flow.yaml");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "roboflow: unknown command 'bogus' (commands: batch, compare, demo, dot, merge, reach, run, "
            "scene, validate)\n");
  EXPECT_EQ(run.out, "");
}

TEST(RoboflowCommand, NoCommandAtAllIsABadCommandLine) {
  const Outcome run = Roboflow("");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("A subcommand is required"));
  EXPECT_EQ(run.out, "");
}

// Every command, failing on a missing input or a bad option: the error is
// on stderr and stdout stays empty (a script piping stdout gets no error
// text mixed into its data).
TEST(RoboflowCommand, FailingCommandsPrintTheirErrorsOnStderrOnly) {
  struct Case {
    const char* args;
    int exit_code;
    const char* error;
  };
  const Case cases[] = {
      {"validate missing.flow.yaml", 1, "missing.flow.yaml: error[io]: cannot read file"},
      {"validate missing.flow.yaml --json --bogus", 2, "--bogus"},
      {"dot missing.flow.yaml", 3, "missing.flow.yaml: error[io]: cannot read file"},
      {"scene missing.scenario.yaml", 3, "missing.scenario.yaml: error[scenario]: cannot read file"},
      {"scene missing.scenario.yaml --size 0x10", 2, "--size"},
      {"reach missing.scenario.yaml", 3, "missing.scenario.yaml: error[scenario]: cannot read file"},
      {"demo missing.demo.yaml -o out", 3, "missing.demo.yaml"},
      {"run missing.flow.yaml missing.scenario.yaml", 3, "error: the program is not valid"},
      {"batch missing.suite.yaml -o out", 3, "missing.suite.yaml"},
      {"batch missing.suite.yaml --shard 4/3", 2, "roboflow batch: "},
      {"merge missing_a missing_b -o merged", 3, "roboflow merge: "},
      {"compare missing_a missing_b", 3, "roboflow compare: "},
  };
  for (const Case& c : cases) {
    const Outcome run = Roboflow(c.args);
    EXPECT_EQ(run.exit_code, c.exit_code) << c.args << "\n" << run.err;
    EXPECT_THAT(run.err, HasSubstr(c.error)) << c.args;
    EXPECT_EQ(run.out, "") << c.args;
  }
}

TEST(RoboflowCommand, SceneHelpShowsTheSizeFormat) {
  const Outcome run = Roboflow("scene --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_THAT(run.out, ::testing::ContainsRegex("--size WxH +image size for --render"));
}

}  // namespace

namespace {

// `scene` says which objects are fixed and what the others weigh, in text
// and in JSON (a fixed object's mass moves nothing).
TEST(SceneCommand, ReportsFixedObjectsAndGivenMasses) {
  std::ofstream(Scratch() / "fixed.scenario.yaml")
      << "roboflow_scenario: 1\n"
         "name: fixed\n"
         "world:\n"
         "  furniture:\n"
         "    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}\n"
         "  objects:\n"
         "    - {type: block, name: post, surface: table_1, at: [0.0, -0.3], size: [0.05, 0.05, 0.10], "
         "fixed: "
         "true}\n"
         "    - {type: bottle, name: heavy, surface: table_1, at: [0.0, 0.3], radius: 0.03, height: 0.2, "
         "mass: "
         "1.5}\n";
  const Outcome text = Roboflow("scene fixed.scenario.yaml");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_THAT(text.out,
              HasSubstr("  post             block   at (0.75, -0.3, 0.79) yaw 0 size (0.05, 0.05, 0.1) "
                        "fixed on table_1\n"));
  EXPECT_THAT(text.out, HasSubstr(" mass 1.5 kg on table_1\n"));
  const Outcome json = Roboflow("scene fixed.scenario.yaml --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json scene = nlohmann::json::parse(json.out);
  EXPECT_EQ(scene["objects"][0]["fixed"], true);
  EXPECT_FALSE(scene["objects"][1].contains("fixed"));
  EXPECT_EQ(scene["objects"][1]["mass"], 1.5);
}

}  // namespace
