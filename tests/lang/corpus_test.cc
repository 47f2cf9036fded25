// Golden tests: every corpus/NAME.flow.yaml is invalid and its diagnostics
// are exactly corpus/NAME.expected (paths relative to the corpus folder), and
// every program under valid/ is accepted.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "roboflow/core/files.h"
#include "roboflow/lang/parser.h"

namespace roboflow::lang {
namespace {

namespace fs = std::filesystem;
const fs::path kTestDir = ROBOFLOW_LANG_TEST_DIR;

std::vector<std::string> ProgramsIn(const fs::path& folder, bool recursive) {
  std::vector<std::string> names;
  auto add = [&](const fs::directory_entry& entry) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".flow.yaml")) names.push_back(fs::relative(entry.path(), folder).string());
  };
  if (recursive) {
    for (const auto& entry : fs::recursive_directory_iterator(folder)) add(entry);
  } else {
    for (const auto& entry : fs::directory_iterator(folder)) add(entry);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param.substr(0, info.param.size() - std::string(".flow.yaml").size());
  std::replace_if(
      name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

class InvalidCorpusTest : public ::testing::TestWithParam<std::string> {};

TEST_P(InvalidCorpusTest, ReportsExactlyTheExpectedDiagnostics) {
  const fs::path folder = kTestDir / "corpus";
  const fs::path program = folder / GetParam();
  const fs::path expected_file = folder / (GetParam().substr(0, GetParam().size() - 10) + ".expected");
  ASSERT_TRUE(fs::exists(expected_file)) << expected_file;

  LoadResult result = LoadProgram(program);
  EXPECT_FALSE(result.program.has_value());
  std::string actual = result.diagnostics.FormatAll();
  const std::string prefix = folder.string() + "/";
  for (size_t at = actual.find(prefix); at != std::string::npos; at = actual.find(prefix, at)) {
    actual.erase(at, prefix.size());
  }
  EXPECT_EQ(actual, core::ReadExistingFile(expected_file));
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidCorpusTest,
                         ::testing::ValuesIn(ProgramsIn(kTestDir / "corpus", false)), TestName);

TEST(InvalidCorpusSizeTest, HasAtLeast25Programs) {
  EXPECT_GE(ProgramsIn(kTestDir / "corpus", false).size(), 25u);
}

class ValidProgramTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ValidProgramTest, IsAcceptedWithoutDiagnostics) {
  LoadResult result = LoadProgram(kTestDir / "valid" / GetParam());
  EXPECT_TRUE(result.program.has_value());
  EXPECT_EQ(result.diagnostics.FormatAll(), "");
}

INSTANTIATE_TEST_SUITE_P(Valid, ValidProgramTest, ::testing::ValuesIn(ProgramsIn(kTestDir / "valid", true)),
                         TestName);

}  // namespace
}  // namespace roboflow::lang
