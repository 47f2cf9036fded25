#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "roboflow/render/image.h"

namespace roboflow::traceviz::testing {

// A fresh folder for the current test, removed when it goes out of scope,
// so that parallel ctest runs (one process per test) never share files.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = std::filesystem::temp_directory_path() / ("roboflow_traceviz_" + std::to_string(::getpid()));
    path_ = root_ / (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path root_;
  std::filesystem::path path_;
};

inline std::vector<char> ReadBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

inline render::RgbImage SolidImage(int width, int height, std::array<std::uint8_t, 3> rgb) {
  render::RgbImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
    image.pixels[i] = rgb[0];
    image.pixels[i + 1] = rgb[1];
    image.pixels[i + 2] = rgb[2];
  }
  return image;
}

}  // namespace roboflow::traceviz::testing
