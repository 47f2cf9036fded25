// The pictures contract (docs/determinism.md, issue 16): for the default
// suite's scenarios (DefaultSuiteScenarios says which), `roboflow run` with `--images --video`, with
// `--images` only and with neither writes the same trace.jsonl and
// result.json, apart from the fields that name the pictures (`images` of a
// trace line and of the result, `video`) and the wall-clock time.
//
// One run per mode and scenario, through the built binary as a user runs it,
// with the seed cycling through the suite's seeds. The video samples every
// 2 s of simulated time instead of 0.5 s: its frames are drawn by the same
// hook in the middle of procedures at any rate, and the coarser rate keeps
// the runs affordable; every scenario longer than one look still gets
// frames drawn mid-procedure.

#include <cctype>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "roboflow/scenario/suite.h"
#include "roboflow/test_support/process.h"
#include "run_files.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kDefaultSuite = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "default.suite.yaml";

struct ContractCase {
  std::string name;  // for the test's name
  fs::path program;
  fs::path scenario;
  std::uint64_t seed = 0;
};

// The default suite's cases, read when the tests are listed, so that a
// program added to the suite is covered without editing this file: every
// scenario of the blocks_in_box task (the contract's reference task: loops,
// events, navigation, every manipulation outcome), and for every other
// program the first scenario (the suite sorts an entry's scenarios by path)
// of the first entry that runs it. The pictures
// are taken by the same hooks whatever the program does, so more scenarios of
// the same program add minutes of CI without a new code path (the suite's
// other tasks cost about 390 s of test time per run: docs/testing.md).
std::vector<ContractCase> DefaultSuiteScenarios() {
  std::vector<ContractCase> cases;
  const scenario::SuiteLoadResult loaded = scenario::LoadSuite(kDefaultSuite);
  if (!loaded.suite) {
    cases.push_back({"suite_does_not_load", {}, {}, 0});
    return cases;
  }
  std::set<fs::path> programs_seen;
  for (const scenario::SuiteEntry& entry : loaded.suite->entries) {
    const bool reference_task = entry.program.path.parent_path().filename() == "blocks_in_box";
    const bool first_of_program = programs_seen.insert(entry.program.path).second;
    if (!reference_task && !first_of_program) continue;
    for (const scenario::SuitePath& scenario : entry.scenarios) {
      if (!reference_task && &scenario != &entry.scenarios.front()) break;
      // "go_and_put_cart_in_the_way": the program's file name, then the
      // scenario's path from the program's folder.
      const std::string program = entry.program.path.filename().string();
      const std::string from_program =
          fs::path(scenario.path).lexically_relative(entry.program.path.parent_path()).string();
      std::string name = program.substr(0, program.find('.')) + "_" +
                         from_program.substr(0, from_program.find(".scenario.yaml"));
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      const std::uint64_t seed = entry.seeds.empty() ? 0 : entry.seeds[cases.size() % entry.seeds.size()];
      cases.push_back({name, entry.program.path, scenario.path, seed});
    }
  }
  return cases;
}

// Runs the binary; returns its exit code (-1 when it did not exit).
test_support::ProcessOptions OneThreadedRasteriser() {
  test_support::ProcessOptions options;
  options.environment["LP_NUM_THREADS"] = "1";
  return options;
}

// What it printed goes to OUT.stdout, for a look when the test fails.
int RunRoboflow(const ContractCase& job, const fs::path& out, const std::vector<std::string>& pictures) {
  std::vector<std::string> arguments = {"run",       job.program.string(),     job.scenario.string(),
                                        "--seed",    std::to_string(job.seed), "--out",
                                        out.string()};
  arguments.insert(arguments.end(), pictures.begin(), pictures.end());
  const test_support::Ran ran = test_support::RunRoboflow(arguments, OneThreadedRasteriser());
  std::ofstream(out.string() + ".stdout") << ran.out << ran.err;
  return ran.exit_code;
}

// The trace without the lines' `images`, one JSON text per line.
std::vector<std::string> TraceWithoutPictures(const fs::path& out) {
  std::vector<std::string> lines;
  for (json line : testing::TraceLines(out / "trace.jsonl")) {
    line.erase("images");
    lines.push_back(line.dump());
  }
  return lines;
}

json ResultWithoutPicturesAndWallTime(const fs::path& out) {
  json result = json::parse(testing::ReadAll(out / "result.json"));
  for (const char* key : {"wall_time", "images", "video"}) result.erase(key);
  return result;
}

void PrintTo(const ContractCase& job, std::ostream* out) {
  *out << job.scenario.filename() << " seed " << job.seed;
}

class PicturesContract : public ::testing::TestWithParam<ContractCase> {};

TEST_P(PicturesContract, RunsWithAndWithoutPicturesWriteTheSameTraceAndResult) {
  const ContractCase& job = GetParam();
  ASSERT_FALSE(job.program.empty()) << scenario::LoadSuite(kDefaultSuite).diagnostics.FormatAll();
  const fs::path folder = testing::FreshFolder("scratch_contract", job.name);
  const fs::path plain = folder / "plain";
  const fs::path images = folder / "images";
  const fs::path video = folder / "video";
  // A job that ends with status ok exits 0; others (a timeout) exit 1, the
  // same in every mode.
  const int plain_exit = RunRoboflow(job, plain, {});
  ASSERT_TRUE(plain_exit == 0 || plain_exit == 1) << testing::ReadAll(plain.string() + ".stdout");
  EXPECT_EQ(RunRoboflow(job, images, {"--images"}), plain_exit)
      << testing::ReadAll(images.string() + ".stdout");
  EXPECT_EQ(RunRoboflow(job, video, {"--images", "--video", "--video-interval", "2"}), plain_exit)
      << testing::ReadAll(video.string() + ".stdout");

  const std::vector<std::string> trace = TraceWithoutPictures(plain);
  ASSERT_FALSE(trace.empty());
  for (const fs::path& pictured : {images, video}) {
    const std::vector<std::string> other = TraceWithoutPictures(pictured);
    ASSERT_EQ(other.size(), trace.size()) << pictured;
    for (size_t i = 0; i < trace.size(); ++i) EXPECT_EQ(other[i], trace[i]) << pictured << " line " << i + 1;
    EXPECT_EQ(ResultWithoutPicturesAndWallTime(pictured), ResultWithoutPicturesAndWallTime(plain))
        << pictured;
  }
  // The pictures were taken (the comparison is not of two plain runs).
  for (const json& line : testing::TraceLines(images / "trace.jsonl")) EXPECT_FALSE(line["images"].empty());
  EXPECT_FALSE(testing::TraceLines(plain / "trace.jsonl")[0].contains("images"));
  const json with_video = json::parse(testing::ReadAll(video / "result.json"));
  ASSERT_TRUE(with_video.contains("video")) << with_video.dump(2);
  EXPECT_TRUE(fs::exists(video / with_video["video"].get<std::string>()));
}

INSTANTIATE_TEST_SUITE_P(DefaultSuite, PicturesContract, ::testing::ValuesIn(DefaultSuiteScenarios()),
                         [](const ::testing::TestParamInfo<ContractCase>& info) { return info.param.name; });

}  // namespace
}  // namespace roboflow::run
