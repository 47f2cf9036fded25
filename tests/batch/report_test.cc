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
  job.sweep.similarity = similarity;
  job.has_expectation = true;
  return job;
}

TEST(SummaryCsvTest, OneRowPerRecordedJobWithEveryColumn) {
  std::vector<Job> jobs = {MakeJob(0, "s/a.scenario.yaml", 0, 0.075), MakeJob(1, "s/b.scenario.yaml", 1),
                           MakeJob(2, "s/c.scenario.yaml", 2)};
  std::map<std::string, Record> records;
  records["job0"] = Record::parse(R"({"job": "job0", "program": "programs/pick_block.flow.yaml",
      "scenario": "s/a.scenario.yaml", "seed": 0, "sweep": {"similarity": 0.075, "mass": 2}, "status": "ok",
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
                                               "sim_time", "wall_time", "steps", "error", "max_rss_mb",
                                               "sweep_friction", "sweep_mass", "sweep_sensor_noise"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"job0", "programs/pick_block.flow.yaml", "s/a.scenario.yaml",
                                               "0", "0.075", "ok", "success", "pass", "true", "14", "212.4",
                                               "9.8", "106200", "", "97.5", "", "2", ""}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"job1", "programs/pick_block.flow.yaml", "s/b.scenario.yaml",
                                               "1", "", "crash", "", "", "false", "", "", "0.5", "",
                                               "worker died, \"badly\"\nlast line", "", "", "", ""}));
  EXPECT_THAT(csv, HasSubstr(",\"worker died, \"\"badly\"\"\nlast line\",,,,\r\n"));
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

TEST(ReportHtmlTest, LinksImagesAndShowsGraphsRatesChartsAndLegend) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const PlanResult planned = PlanSuite(suite);
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  Manifest manifest{*planned.plan, {}, {}};
  const std::vector<Job>& jobs = manifest.plan.jobs;
  std::map<std::string, Record> records;
  std::string failed_id;
  for (const Job& job : jobs) {
    const bool failed = job.scenario == "scenarios/b.scenario.yaml" && job.seed == 1;
    Record record;
    record["job"] = job.id;
    record["status"] = "ok";
    record["result"] = failed ? "failure" : "success";
    record["goal"] = failed ? "fail" : "pass";
    record["expected"] = !failed;
    record["sim_time"] = 10.0 + job.index;
    record["wall_time"] = 1.0 + 0.5 * job.index;
    record["max_rss_mb"] = 140.0 + job.index;
    record["edges"] = failed ? Record{{"main/look.done", 1}, {"main/pick.failure", 1}}
                             : Record{{"main/look.done", 1}, {"main/pick.success", 1}};
    record["error"] = failed ? Record("pick <failed> & gave up") : Record(nullptr);
    if (job.index != 7) records[job.id] = record;  // the last job stays missing
    if (failed) {
      failed_id = job.id;
      dir.Write("out/jobs/" + job.id + "/images/0002_main_pick_head.png", testing::SmallPng());
      dir.Write("out/jobs/" + job.id + "/images/0002_main_pick_overview.png", testing::SmallPng());
      dir.Write("out/jobs/" + job.id + "/images/contact_sheet.png", testing::SmallPng());
      dir.Write("out/jobs/" + job.id + "/worker.log", "picked nothing\n");
      dir.Write("out/jobs/" + job.id + "/replay.html", "<!DOCTYPE html>");
    }
  }
  const std::string html = ReportHtml({&manifest, jobs, &records, dir / "out"});

  // Every link resolves inside the folder; nothing is fetched from outside.
  EXPECT_THAT(testing::UnresolvedReferences(html, dir / "out"), ::testing::IsEmpty());
  EXPECT_THAT(html, Not(HasSubstr("data:image/png")));
  EXPECT_THAT(html, HasSubstr("<style>"));
  EXPECT_THAT(html, HasSubstr("<svg"));
  EXPECT_THAT(html, Not(HasSubstr("<?xml")));
  // The verdict: one unexpected failure, one job without a record.
  EXPECT_THAT(html,
              HasSubstr("6 of 8 jobs ended as expected; 1 unexpected, 0 crash/timeout/error, 1 without a "
                        "record"));
  EXPECT_THAT(html, HasSubstr("id=\"legend\""));
  // The workers' peak memory over the 7 recorded jobs (140 + index MB).
  EXPECT_THAT(html, HasSubstr("<p id=\"memory\">Workers' peak resident memory (<code>max_rss_mb</code>) over "
                              "7 jobs: median 143.0 MB, largest 146.0 MB (job " +
                              jobs[6].id + ").</p>"));
  // The failed job, escaped, with one embedded thumbnail of its last head
  // frame linked to the full image, its other frames and replay linked.
  EXPECT_THAT(html, HasSubstr("pick &lt;failed&gt; &amp; gave up"));
  const std::string images = "jobs/" + failed_id + "/images/";
  EXPECT_THAT(html, HasSubstr("<a href=\"" + images +
                              "0002_main_pick_head.png\"><img alt=\"0002_main_pick_head.png\" "
                              "src=\"data:image/jpeg;base64,"));
  EXPECT_THAT(html, HasSubstr("href=\"" + images + "0002_main_pick_overview.png\">last overview frame</a>"));
  EXPECT_THAT(html, HasSubstr("href=\"" + images + "contact_sheet.png\">contact sheet</a>"));
  EXPECT_THAT(html, HasSubstr("href=\"jobs/" + failed_id + "/replay.html\">replay</a>"));
  EXPECT_THAT(html, HasSubstr("picked nothing"));
  // Cells coloured by outcome.
  EXPECT_THAT(html, HasSubstr("<td class=\"cell unexpected\" title=\"job " + failed_id + "\">"));
  EXPECT_THAT(html, HasSubstr("<td class=\"cell ok\""));
  // Edge coverage: unlike pick.success and pick.failure, not_found and
  // unreachable were never taken, nor the import's edge.
  EXPECT_THAT(html,
              HasSubstr("Never taken: <code>main/pick.not_found</code>, <code>main/pick.unreachable</code>, "
                        "<code>helpers.glance/look.done</code>."));
  EXPECT_THAT(html, HasSubstr("<a href=\"#program-0\">The program's graph, coloured by edge coverage</a>"));
  // Row rates with their Wilson interval: scenario b passed on seed 0 only.
  EXPECT_THAT(html, HasSubstr("<td>scenarios/b.scenario.yaml</td>"));
  EXPECT_THAT(html, HasSubstr("<td>1/2 (50 %, 95 % CI 9\u201391 %)</td>"));
  EXPECT_THAT(html, HasSubstr("<th>sweep</th>"));
  EXPECT_THAT(html, HasSubstr("similarity 0.05"));
  // The charts: rate per scenario, rate against the sweep, two histograms.
  EXPECT_THAT(html, HasSubstr("<title>Program success rate per scenario</title>"));
  EXPECT_THAT(html, HasSubstr("<title>scenarios/b.scenario.yaml: 1/2 (50 %, 95 % CI 9\u201391 %)</title>"));
  EXPECT_THAT(html, HasSubstr("<title>Program success rate against the similarity threshold</title>"));
  EXPECT_THAT(html, HasSubstr("<title>Wall time per job</title>"));
  EXPECT_THAT(html, HasSubstr("<title>Simulated time per job</title>"));
  EXPECT_THAT(html, HasSubstr("7 jobs; tallest bar"));
  // The missing job is listed.
  EXPECT_THAT(html, HasSubstr("1 jobs have no record"));
  EXPECT_THAT(html, HasSubstr("<li>" + jobs[7].id + ":"));
  // No scratch files of the graph drawing are left behind.
  for (const auto& entry : std::filesystem::directory_iterator(dir / "out"))
    EXPECT_THAT(entry.path().filename().string(), Not(HasSubstr(".report-graph"))) << entry.path();
}

// Unexpected failures come first, in full; failures their scenario expects
// follow, one muted line each, never painted as failures.
// An entry sweeping friction and mass: a rate per combination, per value of
// each quantity (pooled over the other) and a rate-against-value chart for
// each, with intervals.
TEST(ReportHtmlTest, RobustnessSweepsHaveRatesAndAChartPerQuantity) {
  Scratch dir;
  testing::WriteSuite(dir);
  const auto suite = dir.Write("robust.suite.yaml", R"(roboflow_suite: 1
name: robust
entries:
  - program: programs/pick_block.flow.yaml
    scenarios: [scenarios/a.scenario.yaml]
    seeds: 2
    sweep: {friction: [0.3, 1], mass: [1, 4]}
)");
  const PlanResult planned = PlanSuite(suite);
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  Manifest manifest{*planned.plan, {}, {}};
  const std::vector<Job>& jobs = manifest.plan.jobs;
  ASSERT_EQ(jobs.size(), 8u);
  std::map<std::string, Record> records;
  for (const Job& job : jobs) {
    // Slippery and heavy fails on seed 1; heavy alone never.
    const bool failed = job.sweep.friction == 0.3 && job.seed == 1;
    records[job.id] = Record{{"job", job.id},
                             {"sweep", SweepJson(job.sweep)},
                             {"status", "ok"},
                             {"result", failed ? "failure" : "success"},
                             {"goal", failed ? "fail" : "pass"},
                             {"expected", !failed}};
  }
  const std::string html = ReportHtml({&manifest, jobs, &records, dir / "out"});
  EXPECT_THAT(html, HasSubstr("<td>friction 0.3, mass 4</td>"));
  EXPECT_THAT(html, HasSubstr("<th>friction</th><th>jobs</th>"));
  EXPECT_THAT(html,
              HasSubstr("<tr><td>friction 0.3</td><td>4</td><td>2/4 (50 %, 95 % CI 15\u201385 %)</td>"));
  EXPECT_THAT(html,
              HasSubstr("<tr><td>friction 1</td><td>4</td><td>4/4 (100 %, 95 % CI 51\u2013100 %)</td>"));
  EXPECT_THAT(html, HasSubstr("<tr><td>mass 4</td><td>4</td><td>3/4 (75 %, 95 % CI 30\u201395 %)</td>"));
  EXPECT_THAT(html, HasSubstr("<title>Program success rate against the object friction scale</title>"));
  EXPECT_THAT(html, HasSubstr("<title>Program success rate against the object mass scale</title>"));
  EXPECT_THAT(html, HasSubstr("<title>object friction scale 0.3: 2/4 (50 %, 95 % CI 15\u201385 %)</title>"));
  EXPECT_THAT(html, HasSubstr("Rates by friction are over every value of the other swept quantities."));
  EXPECT_THAT(html, Not(HasSubstr("similarity threshold")));
}

TEST(ReportHtmlTest, UnexpectedFailuresComeFirst) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const PlanResult planned = PlanSuite(suite);
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  Manifest manifest{*planned.plan, {}, {}};
  const std::vector<Job>& jobs = manifest.plan.jobs;
  ASSERT_GE(jobs.size(), 4u);
  std::map<std::string, Record> records;
  for (const Job& job : jobs) {
    Record record;
    record["job"] = job.id;
    record["status"] = job.index == 3 ? "timeout" : "ok";
    record["result"] = job.index < 2 ? "failure" : "success";
    record["goal"] = job.index < 2 ? "fail" : "pass";
    record["expected"] = job.index != 1 && job.index != 3;  // job 0 fails as expected, job 1 does not
    records[job.id] = record;
  }
  std::filesystem::create_directories(dir / "out");
  const std::string html = ReportHtml({&manifest, jobs, &records, dir / "out"});
  const size_t as_expected = html.find("<tr id=\"fail-" + jobs[0].id + "\" class=\"xfail\">");
  const size_t unexpected = html.find("<section class=\"job unexpected-job\" id=\"fail-" + jobs[1].id + "\"");
  const size_t broken = html.find("<section class=\"job broken-job\" id=\"fail-" + jobs[3].id + "\"");
  ASSERT_NE(as_expected, std::string::npos) << html;
  ASSERT_NE(unexpected, std::string::npos);
  ASSERT_NE(broken, std::string::npos);
  EXPECT_LT(unexpected, as_expected);
  EXPECT_LT(broken, as_expected);
  EXPECT_THAT(html,
              HasSubstr("<p>2 not as expected (or failed without an expectation, or could not be checked), "
                        "1 as their scenario expects.</p>"));
  EXPECT_THAT(html.substr(unexpected, 400), HasSubstr("(not as expected)"));
  EXPECT_THAT(html.substr(broken, 400), HasSubstr("(timeout)"));
  EXPECT_THAT(html, Not(HasSubstr("id=\"fail-" + jobs[2].id + "\"")));
  EXPECT_THAT(html, HasSubstr("<td class=\"cell xfail\" title=\"job " + jobs[0].id + "\">"));
  EXPECT_THAT(html, HasSubstr("<td class=\"cell broken\" title=\"job " + jobs[3].id + "\">"));
  EXPECT_THAT(html, HasSubstr("<tr id=\"job-" + jobs[0].id + "\" class=\"xfail\">"));
}

// However many jobs fail, at most kMaxThumbnails images are embedded, and
// only for unexpected failures.
TEST(ReportHtmlTest, EmbedsAtMostFortyThumbnails) {
  Scratch dir;
  testing::WriteSuite(dir);
  const auto suite = dir.Write("many.suite.yaml",
                               "roboflow_suite: 1\nname: many\nentries:\n"
                               "  - program: programs/pick_block.flow.yaml\n"
                               "    scenarios: [scenarios/a.scenario.yaml, scenarios/b.scenario.yaml]\n"
                               "    seeds: 50\n");
  const PlanResult planned = PlanSuite(suite);
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  Manifest manifest{*planned.plan, {}, {}};
  std::map<std::string, Record> records;
  for (const Job& job : manifest.plan.jobs) {
    const bool expected = job.scenario == "scenarios/a.scenario.yaml";  // a: 50 failures as expected
    Record record = {
        {"job", job.id}, {"status", "ok"}, {"result", "failure"}, {"goal", "fail"}, {"expected", expected}};
    records[job.id] = record;
    dir.Write("out/jobs/" + job.id + "/images/0001_main_look_head.png", testing::SmallPng());
  }
  const std::string html = ReportHtml({&manifest, manifest.plan.jobs, &records, dir / "out"});
  size_t thumbnails = 0;
  for (size_t at = html.find("data:image/jpeg"); at != std::string::npos;
       at = html.find("data:image/jpeg", at + 1))
    ++thumbnails;
  EXPECT_EQ(thumbnails, 40u);  // 40 of b's 50 unexpected failures, none of a's expected ones
  EXPECT_THAT(testing::UnresolvedReferences(html, dir / "out"), ::testing::IsEmpty());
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

// Issue 14's growth case in process: 1002 jobs, one in three failing
// unexpectedly, each with three frames. The report links its images
// instead of embedding them: under 5 MB (it was 228 MB for 1001 jobs), 40
// thumbnails, every link resolving. (The same with `roboflow batch` and the
// test worker, its time and the coordinator's memory: docs/batch.md.)
TEST(ReportHtmlTest, AThousandJobReportStaysSmallAndItsLinksResolve) {
  Scratch dir;
  testing::WriteSuite(dir);
  const auto suite =
      dir.Write("big.suite.yaml",
                "roboflow_suite: 1\nname: big\nentries:\n  - program: programs/pick_block.flow.yaml\n"
                "    scenarios: [scenarios/*.scenario.yaml]\n    seeds: 334\n");
  const PlanResult planned = PlanSuite(suite);
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  Manifest manifest{*planned.plan, {}, {}};
  ASSERT_EQ(manifest.plan.jobs.size(), 1002u);
  std::map<std::string, Record> records;
  const std::string png = testing::SmallPng();
  for (const Job& job : manifest.plan.jobs) {
    const bool failed = job.scenario == "scenarios/b.scenario.yaml";
    records[job.id] = {{"job", job.id},
                       {"status", "ok"},
                       {"result", failed ? "failure" : "success"},
                       {"goal", failed ? "fail" : "pass"},
                       {"expected", job.has_expectation ? Record(!failed) : Record(nullptr)},
                       {"sim_time", 3.0},
                       {"wall_time", 0.01 * (job.index % 17)},
                       {"error", failed ? Record("the goal failed: b1 is not inside bin") : Record(nullptr)}};
    for (const char* frame :
         {"0001_main_look_head.png", "0002_main_pick_head.png", "0002_main_pick_overview.png"})
      dir.Write("out/jobs/" + job.id + "/images/" + frame, png);
    dir.Write("out/jobs/" + job.id + "/worker.log", "test worker: picked nothing\n");
  }
  const std::string html = ReportHtml({&manifest, manifest.plan.jobs, &records, dir / "out"});
  EXPECT_LT(html.size(), 5u << 20);
  EXPECT_THAT(html, HasSubstr("668 of 1002 jobs ended as expected; 334 unexpected"));
  size_t thumbnails = 0;
  for (size_t at = html.find("data:image/jpeg"); at != std::string::npos;
       at = html.find("data:image/jpeg", at + 1))
    ++thumbnails;
  EXPECT_EQ(thumbnails, 40u);
  EXPECT_THAT(html, HasSubstr("134 more such jobs are not shown here"));  // 200 of 334 in full
  EXPECT_THAT(testing::UnresolvedReferences(html, dir / "out"), ::testing::IsEmpty());
}

// The replay page: the program drawn once with its nodes tagged, each step
// with its node highlighted when it is the address's target, the output,
// sim time, frames, perceived boxes and matches, the failed check.
TEST(ReplayHtmlTest, ShowsEveryStepWithItsNodeFramesMatchesAndFailedCheck) {
  Scratch dir;
  const auto suite = testing::WriteSuite(dir);
  const PlanResult planned = PlanSuite(suite);
  ASSERT_TRUE(planned.plan) << planned.diagnostics.FormatAll();
  const Job& job = planned.plan->jobs[0];
  const std::string folder = "out/jobs/" + job.id + "/";
  dir.Write(folder + "images/0000_run_start_head.png", testing::SmallPng());
  dir.Write(folder + "images/0001_main_look_head.png", testing::SmallPng());
  dir.Write(folder + "images/0002_main_pick_head.png", testing::SmallPng());
  dir.Write(
      folder + "trace.jsonl",
      R"({"step":1,"graph":"main","node":"look","kind":"look_at","output":"done","edge":"main/look.done","next_graph":"main","next":"pick","sim_start":0.0,"sim_end":1.25,"details":{},"images":["images/0001_main_look_head.png"]})"
      "\n"
      R"({"step":2,"graph":"main","node":"pick","kind":"manipulate","output":"not_found","edge":"main/pick.not_found","next_graph":"main","next":"stuck","sim_start":1.25,"sim_end":2.5,"details":{"perception":{"status":"ok","objects":[{"index":0,"dims":[0.3,0.22,0.12],"position":[0.8,-0.3,0.8],"yaw":0.1,"complete":true}],"markers":[]},"assignment":[{"landmark":"bin","matched":true,"object":0,"dissimilarity":0.0421},{"landmark":"b1","matched":false,"reason":"no object within the threshold"}],"total_dissimilarity":0.0421,"failed_check":"landmarks_present"},"images":["images/0002_main_pick_head.png"]})"
      "\n"
      R"({"step":3,"graph":"main","node":"stuck","kind":"failure","output":"failure","edge":null,"next_graph":null,"next":null,"sim_start":2.5,"sim_end":2.5,"details":{}})"
      "\n");
  const Record record = {
      {"job", job.id},
      {"status", "ok"},
      {"result", "failure"},
      {"goal", "fail"},
      {"expected", false},
      {"transitions", 3},
      {"sim_time", 2.5},
      {"goal_checks",
       Record::array({{{"check", "inside b1 bin"}, {"pass", false}, {"reason", "b1 is 0.41 m from bin"}}})}};
  const std::map<std::string, Record> records = {{job.id, record}};
  ASSERT_EQ(WriteReplayPages(dir / "out", {job}, records), 1);
  EXPECT_EQ(WriteReplayPages(dir / "out", {job}, records), 0);  // written once
  const std::string html = testing::ReadText(dir / folder / "replay.html");
  dir.Write("out/report.html", "");  // what the page links back to
  // Links and frames resolve from the job's folder; the only script is inline.
  EXPECT_THAT(testing::UnresolvedReferences(html, dir / folder, true), ::testing::IsEmpty());
  EXPECT_THAT(html, HasSubstr("<script>"));
  EXPECT_THAT(html, Not(HasSubstr("<script src")));
  EXPECT_THAT(html, HasSubstr("href=\"../../report.html#job-" + job.id + "\""));
  // The program once, its nodes tagged; each step's node highlighted by CSS.
  size_t graphs = 0;
  for (size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) ++graphs;
  EXPECT_EQ(graphs, 1u);
  EXPECT_THAT(html, HasSubstr("data-node=\"main/pick\""));
  EXPECT_THAT(html, HasSubstr("body:has(#step-2:target) g[data-node=\"main/pick\"]"));
  // Each step: node, output, sim time, frames, prev/next links.
  EXPECT_THAT(
      html,
      HasSubstr(
          "<section class=\"step\" id=\"step-2\">\n<h2>Step 2: main/pick <small>manipulate</small></h2>"));
  EXPECT_THAT(
      html,
      HasSubstr(
          "<td>not_found</td><td>main/pick.not_found</td><td>main/stuck</td><td>1.25 s &rarr; 2.50 s</td>"));
  EXPECT_THAT(html, HasSubstr("<a class=\"prev\" href=\"#step-1\">"));
  EXPECT_THAT(html, HasSubstr("<a class=\"next\" href=\"#step-3\">"));
  EXPECT_THAT(html, HasSubstr("src=\"images/0002_main_pick_head.png\""));
  EXPECT_THAT(html, HasSubstr("<section class=\"step\" id=\"start\">"));
  EXPECT_THAT(html, HasSubstr("src=\"images/0000_run_start_head.png\""));
  // The perceived boxes, their matches with dissimilarities, the failed check.
  EXPECT_THAT(html, HasSubstr("<tr><td>bin</td><td>yes</td><td>object 0</td><td>0.0421</td></tr>"));
  EXPECT_THAT(
      html,
      HasSubstr("<tr><td>b1</td><td><b>no</b></td><td></td><td>no object within the threshold</td></tr>"));
  EXPECT_THAT(html, HasSubstr("<td>bin (0.0421)</td>"));
  EXPECT_THAT(html, HasSubstr("Failed check landmarks_present"));
  EXPECT_THAT(html, HasSubstr("<td>inside b1 bin</td><td><span class=\"failed-check\">no</span></td><td>b1 "
                              "is 0.41 m from bin</td>"));
}

}  // namespace
}  // namespace roboflow::batch
