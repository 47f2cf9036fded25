// Replays the committed fuzz inputs through the fuzz targets in the normal
// test suite: the seed corpora (corpus/TARGET/) and every input a fuzzer
// found a fault with (regressions/TARGET/, one file per fixed finding), so
// that a fixed fault stays fixed without a fuzz build.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_input.h"
#include "targets.h"

namespace roboflow::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = ROBOFLOW_FUZZ_DIR;

std::vector<fs::path> FilesIn(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Read(const fs::path& file) {
  std::ifstream stream(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

// Runs every input of corpus/NAME and regressions/NAME; returns how many.
size_t Replay(const std::string& name, const std::function<void(std::string_view)>& target) {
  std::vector<fs::path> files = FilesIn(kFuzzDir / "corpus" / name);
  const std::vector<fs::path> regressions = FilesIn(kFuzzDir / "regressions" / name);
  files.insert(files.end(), regressions.begin(), regressions.end());
  for (const fs::path& file : files) {
    try {
      target(Read(file));
    } catch (const Violation& violation) {
      ADD_FAILURE() << file.string() << ": " << violation.what();
    } catch (const std::exception& exception) {
      ADD_FAILURE() << file.string() << ": escaped exception: " << exception.what();
    }
  }
  return files.size();
}

TEST(FuzzInputsTest, Programs) { EXPECT_GT(Replay("program", ProgramInput), 20u); }
TEST(FuzzInputsTest, Scenarios) { EXPECT_GT(Replay("scenario", ScenarioInput), 20u); }
TEST(FuzzInputsTest, Actions) { EXPECT_GT(Replay("action", ActionInput), 10u); }
TEST(FuzzInputsTest, Demos) { EXPECT_GT(Replay("demo", DemoInput), 5u); }
TEST(FuzzInputsTest, Suites) { EXPECT_GT(Replay("suite", SuiteInput), 5u); }
TEST(FuzzInputsTest, BatchFolders) { EXPECT_GT(Replay("record", RecordInput), 5u); }

// The harness itself: file splitting and the outside-path filter, which
// decide what the targets see.
TEST(FuzzInputTest, SplitsFilesAndNamesTheRoot) {
  InputFiles split = SplitFiles("a: 1\n#file x/b.yaml\nb: 2\n#file ../c.yaml\nc\n", "r.yaml");
  ASSERT_TRUE(split.usable);
  EXPECT_EQ(split.root, "root/r.yaml");
  EXPECT_EQ(split.files.at("root/r.yaml"), "a: 1\n");
  EXPECT_EQ(split.files.at("root/x/b.yaml"), "b: 2\n");
  EXPECT_EQ(split.files.at("c.yaml"), "c\n");
  split = SplitFiles("#file named.action.yaml\nname: named\n", "r.yaml");
  EXPECT_EQ(split.root, "root/named.action.yaml");
  EXPECT_EQ(split.files.size(), 1u);
  EXPECT_FALSE(SplitFiles("#file ../../out.yaml\n", "r.yaml").usable);
  EXPECT_FALSE(SplitFiles("#file /etc/passwd\n", "r.yaml").usable);
}

TEST(FuzzInputTest, ValuesOutsideTheFolderAreFound) {
  const fs::path folder = "/scratch/t";
  EXPECT_FALSE(ReachesOutside(SplitFiles("scenario: ../x/s.yaml\n", "d.yaml"), folder));
  EXPECT_TRUE(ReachesOutside(SplitFiles("scenario: ../../s.yaml\n", "d.yaml"), folder));
  EXPECT_TRUE(ReachesOutside(SplitFiles("scenarios: [/usr/*/*]\n", "s.yaml"), folder));
  EXPECT_TRUE(ReachesOutside(SplitFiles("a: [ok, {b: ../../t2/x}]\n", "s.yaml"), folder));
  EXPECT_FALSE(ReachesOutside(SplitFiles("not yaml: [\n", "s.yaml"), folder));
}

}  // namespace
}  // namespace roboflow::fuzz
