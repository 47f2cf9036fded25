#include "roboflow/batch/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "csv.h"
#include "fixture.h"

namespace roboflow::batch {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::Scratch;

TEST(CsvFieldTest, QuotesOnlyWhatRfc4180Needs) {
  EXPECT_EQ(CsvField("plain"), "plain");
  EXPECT_EQ(CsvField(""), "");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvField("cr\rhere"), "\"cr\rhere\"");
  EXPECT_EQ(CsvField(" padded"), "\" padded\"");
}

TEST(Base64Test, MatchesRfc4648Vectors) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(HtmlEscapeTest, EscapesMarkupAndQuotes) {
  EXPECT_EQ(HtmlEscape("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
}

Job MakeJob(int index, std::string scenario, std::uint64_t seed,
            std::optional<double> similarity = std::nullopt) {
  Job job;
  job.id = "job" + std::to_string(index);
  job.index = index;
  job.program = "programs/pick_block.flow.yaml";
  job.scenario = std::move(scenario);
  job.seed = seed;
  job.similarity = similarity;
  job.has_expectation = true;
  return job;
}

TEST(SummaryCsvTest, OneRowPerRecordedJobWithEveryColumn) {
  std::vector<Job> jobs = {MakeJob(0, "s/a.scenario.yaml", 0, 0.075), MakeJob(1, "s/b.scenario.yaml", 1),
                           MakeJob(2, "s/c.scenario.yaml", 2)};
  std::map<std::string, Record> records;
  records["job0"] = Record::parse(R"({"job": "job0", "program": "programs/pick_block.flow.yaml",
      "scenario": "s/a.scenario.yaml", "seed": 0, "sweep": {"similarity": 0.075}, "status": "ok",
      "result": "success", "goal": "pass", "expected": true, "transitions": 14, "sim_time": 212.4,
      "wall_time": 9.8, "steps": 106200, "error": null, "max_rss_mb": 97.5})");
  records["job1"] = Record::parse(R"({"job": "job1", "program": "programs/pick_block.flow.yaml",
      "scenario": "s/b.scenario.yaml", "seed": 1, "sweep": {}, "status": "crash", "result": null,
      "goal": null, "expected": false, "transitions": null, "sim_time": null, "wall_time": 0.5,
      "steps": null, "error": "worker died, \"badly\"\nlast line"})");
  const std::string csv = SummaryCsv(jobs, records);
  const auto rows = testing::ParseCsv(csv);
  ASSERT_EQ(rows.size(), 3u) << csv;  // header + two recorded jobs; job2 has no record
  EXPECT_EQ(rows[0], (std::vector<std::string>{"job", "program", "scenario", "seed", "sweep_similarity",
                                               "status", "result", "goal", "expected", "transitions",
                                               "sim_time", "wall_time", "steps", "error", "max_rss_mb"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"job0", "programs/pick_block.flow.yaml", "s/a.scenario.yaml",
                                               "0", "0.075", "ok", "success", "pass", "true", "14", "212.4",
                                               "9.8", "106200", "", "97.5"}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"job1", "programs/pick_block.flow.yaml", "s/b.scenario.yaml",
                                               "1", "", "crash", "", "", "false", "", "", "0.5", "",
                                               "worker died, \"badly\"\nlast line", ""}));
  EXPECT_THAT(csv, HasSubstr(",\"worker died, \"\"badly\"\"\nlast line\",\r\n"));
}

// The check the report tests rely on finds what a browser would fetch.
TEST(ExternalReferencesTest, FindsWhatABrowserWouldFetch) {
  EXPECT_THAT(testing::ExternalReferences("<img alt=\"x\" src=\"http://example.com/a.png\">"),
              ::testing::SizeIs(1));
  EXPECT_THAT(testing::ExternalReferences("<a href='images/a.png'>"), ::testing::SizeIs(1));
  EXPECT_THAT(testing::ExternalReferences("<svg><a xlink:href=\"x.svg\"/></svg>"), ::testing::SizeIs(1));
  EXPECT_THAT(testing::ExternalReferences("<link rel=stylesheet href=s.css>"), ::testing::SizeIs(2));
  EXPECT_THAT(testing::ExternalReferences("<p style=\"background: url(a.png)\">"), ::testing::SizeIs(1));
  EXPECT_THAT(testing::ExternalReferences("<a href=\"#job-1\"><img src=\"data:image/png;base64,AAAA\"></a>"),
              ::testing::IsEmpty());
}

TEST(ReportHtmlTest, IsSelfContainedWithGraphsImagesAndRates) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const PlanResult planned = PlanSuite(suite);
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  Manifest manifest{*planned.plan, {}, {}};
  const std::vector<Job>& jobs = manifest.plan.jobs;
  std::map<std::string, Record> records;
  for (const Job& job : jobs) {
    const bool failed = job.scenario == "scenarios/b.scenario.yaml" && job.seed == 1;
    Record record;
    record["job"] = job.id;
    record["status"] = "ok";
    record["result"] = failed ? "failure" : "success";
    record["goal"] = failed ? "fail" : "pass";
    record["expected"] = !failed;
    record["edges"] = failed ? Record{{"main/look.done", 1}, {"main/pick.failure", 1}}
                             : Record{{"main/look.done", 1}, {"main/pick.success", 1}};
    record["error"] = failed ? Record("pick <failed> & gave up") : Record(nullptr);
    if (job.index != 7) records[job.id] = record;  // the last job stays missing
    if (failed) {
      const std::string png = "\x89PNG\r\n\x1a\nnot really, but bytes";
      dir.Write("out/jobs/" + job.id + "/images/step_001.png", png);
      dir.Write("out/jobs/" + job.id + "/worker.log", "picked nothing\n");
    }
  }
  std::filesystem::create_directories(dir / "out");
  const std::string html = ReportHtml({&manifest, jobs, &records, dir / "out"});

  EXPECT_THAT(testing::ExternalReferences(html), ::testing::IsEmpty());
  EXPECT_THAT(html, HasSubstr("<style>"));
  EXPECT_THAT(html, HasSubstr("<svg"));
  EXPECT_THAT(html, Not(HasSubstr("<?xml")));
  // The failed job, escaped, with its embedded image and log.
  EXPECT_THAT(html, HasSubstr("pick &lt;failed&gt; &amp; gave up"));
  EXPECT_THAT(html,
              HasSubstr("src=\"data:image/png;base64," + Base64("\x89PNG\r\n\x1a\nnot really, but bytes")));
  EXPECT_THAT(html, HasSubstr("picked nothing"));
  // Edge coverage: unlike pick.success and pick.failure, not_found and
  // unreachable were never taken, nor the import's edge.
  EXPECT_THAT(html,
              HasSubstr("Never taken: <code>main/pick.not_found</code>, <code>main/pick.unreachable</code>, "
                        "<code>helpers.glance/look.done</code>."));
  // Row rates: scenario b passed on seed 0 only; entry 2's sweep table.
  EXPECT_THAT(html, HasSubstr("<td>scenarios/b.scenario.yaml</td>"));
  EXPECT_THAT(html, HasSubstr("<td>1/2 (50%)</td>"));
  EXPECT_THAT(html, HasSubstr("<th>sweep</th>"));
  EXPECT_THAT(html, HasSubstr("similarity 0.05"));
  // The missing job is listed.
  EXPECT_THAT(html, HasSubstr("1 jobs have no record"));
  EXPECT_THAT(html, HasSubstr("<li>" + jobs[7].id + ":"));
  // No scratch files of the graph drawing are left behind.
  for (const auto& entry : std::filesystem::directory_iterator(dir / "out"))
    EXPECT_THAT(entry.path().filename().string(), Not(HasSubstr(".report-graph"))) << entry.path();
}

// Failed jobs that did not end as expected come before those that failed as
// their scenario expects, each tagged.
TEST(ReportHtmlTest, UnexpectedFailuresComeFirst) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const PlanResult planned = PlanSuite(suite);
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  Manifest manifest{*planned.plan, {}, {}};
  const std::vector<Job>& jobs = manifest.plan.jobs;
  ASSERT_GE(jobs.size(), 3u);
  std::map<std::string, Record> records;
  for (const Job& job : jobs) {
    Record record;
    record["job"] = job.id;
    record["status"] = "ok";
    record["result"] = job.index < 2 ? "failure" : "success";
    record["goal"] = job.index < 2 ? "fail" : "pass";
    record["expected"] = job.index != 1;  // job 0 fails as expected, job 1 does not
    records[job.id] = record;
  }
  std::filesystem::create_directories(dir / "out");
  const std::string html = ReportHtml({&manifest, jobs, &records, dir / "out"});
  const size_t as_expected = html.find("id=\"fail-" + jobs[0].id + "\"");
  const size_t unexpected = html.find("id=\"fail-" + jobs[1].id + "\"");
  ASSERT_NE(as_expected, std::string::npos);
  ASSERT_NE(unexpected, std::string::npos);
  EXPECT_LT(unexpected, as_expected);
  EXPECT_THAT(
      html, HasSubstr("<p>1 not as expected (or without an expectation), 1 as their scenario expects.</p>"));
  EXPECT_THAT(html.substr(unexpected, 400), HasSubstr("(not as expected)"));
  EXPECT_THAT(html.substr(as_expected, 400), HasSubstr("(as expected)"));
  EXPECT_THAT(html, Not(HasSubstr("id=\"fail-" + jobs[2].id + "\"")));
}

TEST(ReportHtmlTest, AProgramThatNoLongerLoadsIsNamedNotDrawn) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const PlanResult planned = PlanSuite(suite);
  ASSERT_TRUE(planned.plan);
  Manifest manifest{*planned.plan, {}, {}};
  dir.Write("programs/pick_block.flow.yaml", "roboflow: 1\n");
  std::map<std::string, Record> records;
  const std::string html = ReportHtml({&manifest, manifest.plan.jobs, &records, dir.path()});
  EXPECT_THAT(html, HasSubstr("The program cannot be drawn: it no longer loads."));
  EXPECT_THAT(html, HasSubstr("error["));
}

// A coordinator draws every program of its report with Graphviz, and a
// process may write several reports. With Graphviz 2.42 the second drawing
// in a process read freed memory while each had its own Graphviz context
// (docs/testing.md); scripts/test --sanitize runs this under
// AddressSanitizer.
TEST(ReportHtmlTest, DrawsTheGraphOfEveryReportOfAProcess) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const PlanResult planned = PlanSuite(suite);
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  Manifest manifest{*planned.plan, {}, {}};
  std::map<std::string, Record> records;
  std::filesystem::create_directories(dir / "out");
  for (int report = 0; report < 3; ++report) {
    const std::string html = ReportHtml({&manifest, manifest.plan.jobs, &records, dir / "out"});
    EXPECT_THAT(html, HasSubstr("<svg")) << "report " << report;
    EXPECT_THAT(html, Not(HasSubstr("could not be drawn"))) << "report " << report;
  }
}

}  // namespace
}  // namespace roboflow::batch
