#include "roboflow/core/files.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "roboflow/test_support/temp_dir.h"

namespace roboflow::core {
namespace {

TEST(FilesTest, ReadsTheBytesAsStored) {
  test_support::TempDir dir;
  const std::string bytes = std::string("line\r\nnul\0byte\n", 16) + "no newline at the end";
  const auto file = dir.Write("data.bin", bytes);
  EXPECT_EQ(ReadFile(file), bytes);
  EXPECT_EQ(ReadExistingFile(file), bytes);
  EXPECT_EQ(ReadFile(dir.Write("empty.txt", "")), "");
}

TEST(FilesTest, AMissingFileIsNoTextOrAnError) {
  test_support::TempDir dir;
  EXPECT_EQ(ReadFile(dir / "missing.txt"), std::nullopt);
  try {
    ReadExistingFile(dir / "missing.txt");
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()), "cannot read " + (dir / "missing.txt").string());
  }
}

}  // namespace
}  // namespace roboflow::core
