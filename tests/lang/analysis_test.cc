#include "roboflow/lang/analysis.h"

#include <gtest/gtest.h>

#include "memory_files.h"

namespace roboflow::lang {
namespace {

using testing::MemoryFiles;

// Loads p.flow.yaml from `files` and returns every diagnostic; the program
// must still be valid, warnings being not fatal.
std::string Warnings(MemoryFiles& files, const std::string& text) {
  files.Add("p.flow.yaml", text);
  LoadResult result = files.Load("p.flow.yaml");
  EXPECT_TRUE(result.program.has_value()) << result.diagnostics.FormatAll();
  EXPECT_EQ(result.diagnostics.error_count(), 0);
  return result.diagnostics.FormatAll();
}

std::string Warnings(const std::string& text) {
  MemoryFiles files;
  return Warnings(files, text);
}

TEST(AnalysisTest, GraphNeverCalledFromMain) {
  EXPECT_EQ(
      Warnings(R"(roboflow: 1
name: p
main: main
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      ok: success
  spare:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      ok: success
)"),
      "p.flow.yaml:10:3: warning[unused-graph]: graph 'spare' is never called from main graph 'main'\n");
}

TEST(AnalysisTest, GraphThatCanNeverSucceed) {
  // `always` has no failure terminal, so main's only way to success (the
  // call's failure output) is never taken.
  EXPECT_EQ(Warnings(R"(roboflow: 1
name: p
main: main
graphs:
  main:
    start: try
    nodes:
      try: {call: always, outputs: {success: bad, failure: ok}}
      ok: success
      bad: failure
  always:
    start: look
    nodes:
      look: {look_at: {pan: 0.0, tilt: 0.5}, next: ok}
      ok: success
)"),
            "p.flow.yaml:5:3: warning[no-success]: graph 'main' can never reach a success terminal\n");
}

TEST(AnalysisTest, CycleWithoutManipulateOrNavigate) {
  // `look_twice` only looks: it always succeeds, so a -> b -> a never ends.
  EXPECT_EQ(
      Warnings(R"(roboflow: 1
name: p
main: main
graphs:
  main:
    start: a
    nodes:
      a: {look_at: {pan: 0.5, tilt: 0.5}, next: b}
      b: {call: look_twice, outputs: {success: a, failure: c}}
      c: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      ok: success
  look_twice:
    start: left
    nodes:
      left: {look_at: {pan: -0.5, tilt: 0.5}, next: right}
      right: {look_at: {pan: 0.5, tilt: 0.5}, next: ok}
      ok: success
)"),
      "p.flow.yaml:5:3: warning[no-success]: graph 'main' can never reach a success terminal\n"
      "p.flow.yaml:8:7: warning[idle-cycle]: cycle a -> b -> a in graph 'main' has no manipulate or navigate "
      "node; it can only end by the transition limit\n");
}

TEST(AnalysisTest, CycleThroughAnActingCallIsFine) {
  EXPECT_EQ(Warnings(R"(roboflow: 1
name: p
main: main
graphs:
  main:
    start: a
    nodes:
      a: {look_at: {pan: 0.5, tilt: 0.5}, next: b}
      b: {call: move, outputs: {success: a, failure: ok}}
      ok: success
  move:
    start: go
    nodes:
      go: {navigate: {pose: [1, 0, 0]}, outputs: {success: ok, failure: bad}}
      ok: success
      bad: failure
)"),
            "");
}

TEST(AnalysisTest, RecursionAmongGraphs) {
  EXPECT_EQ(
      Warnings(R"(roboflow: 1
name: p
main: main
graphs:
  main:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: again}}
      again: {call: retry, outputs: {success: ok, failure: bad}}
      ok: success
      bad: failure
  retry:
    start: back
    nodes:
      back: {call: main, outputs: {success: ok, failure: bad}}
      ok: success
      bad: failure
)"),
      "p.flow.yaml:9:7: warning[recursion]: recursion among graphs: main -> retry -> main (a run that calls "
      "deeper than 64 stops with an error)\n");
}

TEST(AnalysisTest, SelfRecursionWithoutBaseCaseAlsoNeverSucceeds) {
  EXPECT_EQ(Warnings(R"(roboflow: 1
name: p
main: main
graphs:
  main:
    start: deeper
    nodes:
      deeper: {call: main, outputs: {success: ok, failure: ok}}
      ok: success
)"),
            "p.flow.yaml:5:3: warning[no-success]: graph 'main' can never reach a success terminal\n"
            "p.flow.yaml:8:7: warning[recursion]: recursion among graphs: main -> main (a run that calls "
            "deeper than "
            "64 stops with an error)\n");
}

TEST(AnalysisTest, UnusedGraphsOfAnImportAreNotWarnedAbout) {
  MemoryFiles files;
  // The library's `loop` graph is idle and unused: not this program's concern.
  files.Add("lib.flow.yaml", R"(roboflow: 1
name: lib
main: go
graphs:
  go:
    start: go
    nodes:
      go: {navigate: {to: home}, outputs: {success: ok, failure: ok}}
      ok: success
  loop:
    start: again
    nodes:
      again: {call: loop, outputs: {success: ok, failure: ok}}
      ok: success
)");
  EXPECT_EQ(Warnings(files, R"(roboflow: 1
name: p
main: main
imports: [lib.flow.yaml]
graphs:
  main:
    start: go
    nodes:
      go: {call: lib, outputs: {success: ok, failure: ok}}
      ok: success
)"),
            "");
}

TEST(AnalysisTest, UsedGraphsOfAnImportAreJudged) {
  MemoryFiles files;
  files.Add("lib.flow.yaml", R"(roboflow: 1
name: lib
main: loop
graphs:
  loop:
    start: again
    nodes:
      again: {call: loop, outputs: {success: ok, failure: ok}}
      ok: success
)");
  EXPECT_EQ(
      Warnings(files, R"(roboflow: 1
name: p
main: main
imports: [lib.flow.yaml]
graphs:
  main:
    start: go
    nodes:
      go: {call: lib, outputs: {success: ok, failure: bad}}
      ok: success
      bad: failure
)"),
      "p.flow.yaml:6:3: warning[no-success]: graph 'main' can never reach a success terminal\n"
      "lib.flow.yaml:5:3: warning[no-success]: graph 'lib.loop' can never reach a success terminal\n"
      "lib.flow.yaml:8:7: warning[recursion]: recursion among graphs: lib.loop -> lib.loop (a run that calls "
      "deeper than 64 stops with an error)\n");
}

TEST(AnalysisTest, WarningsAreNotErrors) {
  MemoryFiles files;
  files.Add("p.flow.yaml", R"(roboflow: 1
name: p
main: main
graphs:
  main:
    start: deeper
    nodes:
      deeper: {call: main, outputs: {success: ok, failure: ok}}
      ok: success
)");
  LoadResult result = files.Load("p.flow.yaml");
  ASSERT_TRUE(result.program.has_value());
  EXPECT_EQ(result.diagnostics.warning_count(), 2);
  EXPECT_FALSE(result.diagnostics.has_errors());
}

}  // namespace
}  // namespace roboflow::lang
