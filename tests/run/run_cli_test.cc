// Runs the built `roboflow run` / `roboflow demo` on bad input and with the
// batch's test faults: exit codes, stderr and the stdout verdict.
#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Outcome {
  int exit_code = -1;
  int signal = 0;
  std::string out;
  std::string err;
};

std::string ReadAll(const fs::path& file) {
  std::ifstream stream(file);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

fs::path Scratch() {
  const fs::path folder =
      fs::current_path() / "scratch_cli" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(folder);
  return folder;
}

Outcome Roboflow(const std::string& args, const std::string& environment = "") {
  const fs::path folder = Scratch();
  const fs::path out = folder / "stdout.txt";
  const fs::path err = folder / "stderr.txt";
  const std::string command = "cd '" + folder.string() + "' && " + environment + " '" ROBOFLOW_BINARY "' " +
                              args + " > '" + out.string() + "' 2> '" + err.string() + "' < /dev/null";
  const int status = std::system(command.c_str());
  Outcome run;
  // The shell reports a child killed by signal S as exit code 128 + S.
  if (WIFEXITED(status)) {
    run.exit_code = WEXITSTATUS(status);
    if (run.exit_code > 128) run.signal = run.exit_code - 128;
  }
  run.out = ReadAll(out);
  run.err = ReadAll(err);
  return run;
}

TEST(RunCommand, MissingProgramIsBadInputWithResultJson) {
  const Outcome run = Roboflow("run missing.flow.yaml missing.scenario.yaml --out out");
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_THAT(run.err, HasSubstr("missing.flow.yaml: error[io]: cannot read file: no such file\n"));
  EXPECT_EQ(run.out, "error: the program is not valid (see the diagnostics above)\n");
  EXPECT_THAT(ReadAll(Scratch() / "out" / "result.json"), HasSubstr("\"status\": \"error\""));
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

}  // namespace
