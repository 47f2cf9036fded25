// report.html and a replay page opened in a real browser (Debian's
// chromium-headless-shell, installed by scripts/setup): the DOM it builds
// has the verdict, rate table, charts and legend, every image and link it
// would follow resolves inside the batch folder, and its screenshot is not
// blank. Both pages are also checked with `tidy` when it is installed.
// Skipped, saying why, only when the browser (or tidy) is absent.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "fixture.h"

namespace roboflow::batch {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::ReadText;
using testing::Scratch;

std::string FindProgram(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string list = path == nullptr ? "/usr/bin:/bin" : path;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t end = std::min(list.find(':', start), list.size());
    const fs::path candidate = fs::path(list.substr(start, end - start)) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

// Runs a shell command; its exit code (-1 if it did not exit).
int Shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Not blank: some pixels differ from the page's background, in more than a
// handful of colours (text, table borders, chart bars).
void ExpectNotBlank(const fs::path& screenshot) {
  const cv::Mat image = cv::imread(screenshot.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << screenshot;
  const cv::Vec3b background = image.at<cv::Vec3b>(0, 0);
  int differing = 0;
  std::set<int> colours;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b pixel = image.at<cv::Vec3b>(y, x);
      if (pixel != background) ++differing;
      if (colours.size() < 64) colours.insert(pixel[0] << 16 | pixel[1] << 8 | pixel[2]);
    }
  }
  EXPECT_GT(differing, image.rows * image.cols / 50) << screenshot << ": mostly one colour";
  EXPECT_GE(colours.size(), 16u) << screenshot;
}

class ReportBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    browser_ = FindProgram("chromium-headless-shell");
    testing::WriteSuite(dir_);
    ::setenv("ROBOFLOW_BATCH_WORKER", TEST_WORKER_BIN, 1);
    ::setenv("ROBOFLOW_TEST_WORKER_GOAL_FAIL", "b.scenario.yaml#1", 1);
    const int code = Shell("cd " + dir_.path().string() + " && " + ROBOFLOW_BIN +
                           " batch suite.suite.yaml --out out --jobs 2 >batch.out 2>batch.err");
    ::unsetenv("ROBOFLOW_TEST_WORKER_GOAL_FAIL");
    ASSERT_EQ(code, 1) << ReadText(dir_ / "batch.err");  // the one unexpected failure
  }

  // The DOM the browser built from `page` (a file:// URL with an optional
  // fragment), and a screenshot of it.
  std::string DumpDom(const std::string& url) {
    const fs::path dom = dir_ / "dom.html";
    const int code = Shell(Browser() + " --dump-dom '" + url + "' >" + dom.string() + " 2>" +
                           (dir_ / "browser.err").string());
    EXPECT_EQ(code, 0) << ReadText(dir_ / "browser.err");
    return ReadText(dom);
  }
  fs::path Screenshot(const std::string& url, const std::string& name) {
    const fs::path file = dir_ / name;
    const int code = Shell(Browser() + " --window-size=1280,1600 --screenshot=" + file.string() + " '" + url +
                           "' >/dev/null 2>" + (dir_ / "browser.err").string());
    EXPECT_EQ(code, 0) << ReadText(dir_ / "browser.err");
    return file;
  }
  std::string Browser() const {
    // --no-sandbox: CI runs as root; a profile of its own keeps runs apart.
    return browser_ +
           " --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir=" + (dir_ / "profile").string();
  }
  std::string JobWithReplay() const {
    for (const auto& entry : fs::directory_iterator(dir_ / "out/jobs"))
      if (fs::is_regular_file(entry.path() / "replay.html")) return entry.path().filename().string();
    return "";
  }

  Scratch dir_;
  std::string browser_;
};

constexpr const char* kNoBrowser =
    "chromium-headless-shell is not installed (scripts/setup installs it): the report is not checked in a "
    "browser";

TEST_F(ReportBrowserTest, ReportOpensWithVerdictRatesChartsLegendAndResolvingImages) {
  if (browser_.empty()) FAIL() << kNoBrowser;
  const std::string url = "file://" + (dir_ / "out/report.html").string();
  const std::string dom = DumpDom(url);
  EXPECT_THAT(dom, HasSubstr("id=\"verdict\""));
  EXPECT_THAT(dom, HasSubstr("7 of 8 jobs ended as expected; 1 unexpected"));
  EXPECT_THAT(dom, HasSubstr("<table id=\"rates\">"));
  EXPECT_THAT(dom, HasSubstr("id=\"legend\""));
  size_t charts = 0;
  for (size_t at = dom.find("class=\"chart\""); at != std::string::npos;
       at = dom.find("class=\"chart\"", at + 1))
    ++charts;
  EXPECT_EQ(charts, 4u);  // rate per scenario, two histograms, the sweep's rate against threshold
  EXPECT_THAT(dom, HasSubstr("class=\"graph\""));
  EXPECT_THAT(dom, HasSubstr("src=\"data:image/jpeg;base64,"));
  EXPECT_THAT(testing::UnresolvedReferences(dom, dir_ / "out"), ::testing::IsEmpty());
  ExpectNotBlank(Screenshot(url, "report.png"));
}

TEST_F(ReportBrowserTest, ReplayPageOpensWithStepsGraphAndResolvingFrames) {
  if (browser_.empty()) FAIL() << kNoBrowser;
  const std::string job = JobWithReplay();
  ASSERT_FALSE(job.empty());
  const fs::path folder = dir_ / "out/jobs" / job;
  const std::string url = "file://" + (folder / "replay.html").string() + "#step-2";
  const std::string dom = DumpDom(url);
  EXPECT_THAT(dom, HasSubstr("id=\"verdict\""));
  EXPECT_THAT(dom, HasSubstr("<section class=\"step\" id=\"step-1\">"));
  EXPECT_THAT(dom, HasSubstr("<section class=\"step\" id=\"step-2\">"));
  EXPECT_THAT(dom, HasSubstr("data-node=\"main/pick\""));
  EXPECT_THAT(dom, HasSubstr("src=\"images/step_002.png\""));
  EXPECT_THAT(testing::UnresolvedReferences(dom, folder, true), ::testing::IsEmpty());
  ExpectNotBlank(Screenshot(url, "replay.png"));
}

TEST_F(ReportBrowserTest, ReportAndReplayAreTidyClean) {
  const std::string tidy = FindProgram("tidy");
  if (tidy.empty()) FAIL() << "tidy is not installed (scripts/setup installs it): HTML not checked";
  const std::string job = JobWithReplay();
  ASSERT_FALSE(job.empty());
  for (const fs::path& page : {dir_ / "out/report.html", dir_ / "out/jobs" / job / "replay.html"}) {
    // -e: errors and warnings only; exit 0 means neither.
    const int code = Shell(tidy + " -q -e " + page.string() + " 2>" + (dir_ / "tidy.txt").string());
    EXPECT_EQ(code, 0) << page << ":\n" << ReadText(dir_ / "tidy.txt");
  }
}

}  // namespace
}  // namespace roboflow::batch
