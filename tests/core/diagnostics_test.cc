#include "roboflow/core/diagnostics.h"

#include <gtest/gtest.h>

namespace roboflow::core {
namespace {

TEST(DiagnosticTest, FormatsFileLineColumnRuleAndMessage) {
  Diagnostic diagnostic{Severity::kError, "R1-start", "graph 'main' has no start", {"a.flow.yaml", 3, 5}};
  EXPECT_EQ(diagnostic.Format(), "a.flow.yaml:3:5: error[R1-start]: graph 'main' has no start");
}

TEST(DiagnosticTest, WarningsAndUnknownLocations) {
  Diagnostic diagnostic{Severity::kWarning, "reachable", "graph 'g' is never called", {"b.yaml", 0, 0}};
  EXPECT_EQ(diagnostic.Format(), "b.yaml: warning[reachable]: graph 'g' is never called");
}

TEST(DiagnosticSinkTest, CountsErrorsAndWarningsSeparately) {
  DiagnosticSink sink;
  sink.Error("syntax", "bad", {"f", 1, 1});
  sink.Warning("reachable", "meh", {"f", 2, 1});
  sink.Warning("reachable", "meh", {"f", 3, 1});
  EXPECT_TRUE(sink.has_errors());
  EXPECT_EQ(sink.error_count(), 1);
  EXPECT_EQ(sink.warning_count(), 2);
  EXPECT_EQ(sink.FormatAll(),
            "f:1:1: error[syntax]: bad\nf:2:1: warning[reachable]: meh\nf:3:1: warning[reachable]: meh\n");
}

TEST(InputErrorTest, WhatJoinsEveryDiagnostic) {
  InputError error(std::vector<Diagnostic>{{Severity::kError, "syntax", "one", {"f", 1, 2}},
                                           {Severity::kError, "param", "two", {"f", 4, 7}}});
  EXPECT_STREQ(error.what(), "f:1:2: error[syntax]: one\nf:4:7: error[param]: two");
}

}  // namespace
}  // namespace roboflow::core
