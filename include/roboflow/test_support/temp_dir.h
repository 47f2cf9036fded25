// Test helpers shared by the test folders: a scratch folder per test and a
// valid action file.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace roboflow::test_support {

// A fresh folder for the running test, removed when it ends.
class TempDir {
 public:
  TempDir() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() / ("roboflow_" + std::string(test->test_suite_name()) +
                                                      "_" + test->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& relative) const { return path_ / relative; }

  // Writes `text` to path()/relative, creating folders.
  std::filesystem::path Write(const std::string& relative, const std::string& text) const {
    const std::filesystem::path file = path_ / relative;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  std::filesystem::path path_;
};

// A valid action file (actions.md §1) named `name`.
inline std::string ActionFileText(const std::string& name) {
  return "roboflow_action: 1\nname: " + name +
         "\narm: right\nlandmarks:\n  block: {dims: [0.05, 0.05, 0.05]}\nsteps:\n"
         "  - {frame: block, position: [0, 0, 0.1], orientation: [1, 0, 0, 0], gripper: open}\n"
         "  - {frame: block, position: [0, 0, 0.0], orientation: [1, 0, 0, 0], gripper: closed}\n";
}

}  // namespace roboflow::test_support
