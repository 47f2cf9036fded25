#include "roboflow/yaml/reader.h"

#include <gtest/gtest.h>

namespace roboflow::yaml {
namespace {

TEST(ParseTextTest, SyntaxErrorsAreLocated) {
  core::DiagnosticSink sink;
  EXPECT_FALSE(ParseText("a: [1, 2\n", "f.yaml", sink).has_value());
  EXPECT_EQ(sink.FormatAll(), "f.yaml:2:1: error[syntax]: not valid YAML: end of sequence flow not found\n");
}

TEST(ParseTextTest, DuplicateKeysAreRejectedAtEveryDepth) {
  core::DiagnosticSink sink;
  EXPECT_FALSE(ParseText("a: 1\nb:\n  - {x: 1, x: 2}\na: 3\n", "f.yaml", sink).has_value());
  EXPECT_EQ(sink.FormatAll(),
            "f.yaml:3:12: error[syntax]: duplicate key 'x'\n"
            "f.yaml:4:1: error[syntax]: duplicate key 'a'\n");
}

TEST(ParseTextTest, AliasBombIsRefusedQuickly) {
  // Each level doubles the expanded size: 2^30 nodes if walked as a tree.
  std::string text = "a0: &a0 [x, x]\n";
  for (int i = 1; i <= 30; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) + ", *a" +
            std::to_string(i - 1) + "]\n";
  }
  core::DiagnosticSink sink;
  EXPECT_FALSE(ParseText(text, "bomb.yaml", sink).has_value());
  EXPECT_EQ(
      sink.FormatAll(),
      "bomb.yaml:1:1: error[syntax]: document too large: its aliases expand to more than 200000 nodes\n");
}

TEST(ParseFileTest, UnreadableFileIsOneDiagnostic) {
  core::DiagnosticSink sink;
  EXPECT_FALSE(ParseFile("/nonexistent/x.yaml", sink, "version").has_value());
  EXPECT_EQ(sink.FormatAll(), "/nonexistent/x.yaml: error[version]: cannot read file\n");
}

TEST(ReadTest, NumbersMustBePlainScalars) {
  core::DiagnosticSink sink;
  Context context{"f.yaml", &sink, "param"};
  YAML::Node root = *ParseText("a: 1.5\nb: '1.5'\nc: [1, 2]\nd: 7\ne: 1e-3\n", "f.yaml", sink);
  EXPECT_EQ(ReadDouble(root["a"], context, "a"), 1.5);
  EXPECT_EQ(ReadDouble(root["e"], context, "e"), 1e-3);
  EXPECT_EQ(ReadInt(root["d"], context, "d"), 7);
  EXPECT_FALSE(ReadDouble(root["b"], context, "tilt").has_value());
  EXPECT_FALSE(ReadInt(root["a"], context, "seed").has_value());
  EXPECT_EQ(sink.FormatAll(),
            "f.yaml:2:4: error[param]: tilt must be a number, not '1.5'\n"
            "f.yaml:1:4: error[param]: seed must be an integer, not '1.5'\n");
}

TEST(ReadTest, ArraysCheckTheirLength) {
  core::DiagnosticSink sink;
  Context context{"f.yaml", &sink, "syntax"};
  YAML::Node root = *ParseText("p: [1, 2, 3]\nq: [1, 2]\n", "f.yaml", sink);
  auto p = ReadArray<3>(root["p"], context, "pose");
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ((*p)[2], 3.0);
  EXPECT_FALSE(ReadArray<3>(root["q"], context, "pose").has_value());
  EXPECT_EQ(sink.FormatAll(),
            "f.yaml:2:4: error[syntax]: pose must be a list of 3 numbers, not a sequence\n");
}

TEST(ReadTest, BooleansAreOnlyTrueAndFalse) {
  core::DiagnosticSink sink;
  Context context{"f.yaml", &sink, "syntax"};
  YAML::Node root = *ParseText("a: true\nb: yes\n", "f.yaml", sink);
  EXPECT_EQ(ReadBool(root["a"], context, "a"), true);
  EXPECT_FALSE(ReadBool(root["b"], context, "flag").has_value());
  EXPECT_EQ(sink.FormatAll(), "f.yaml:2:4: error[syntax]: flag must be true or false, not 'yes'\n");
}

TEST(MapReaderTest, ReportsMissingAndUnknownKeys) {
  core::DiagnosticSink sink;
  Context context{"f.yaml", &sink, "scenario"};
  YAML::Node root = *ParseText("name: x\nnmae: y\n", "f.yaml", sink);
  MapReader reader(root, context, "the scenario");
  EXPECT_TRUE(reader.Required("name").has_value());
  EXPECT_FALSE(reader.Required("seed").has_value());
  EXPECT_FALSE(reader.Optional("robot").has_value());
  reader.Finish();
  EXPECT_EQ(sink.FormatAll(),
            "f.yaml:1:1: error[scenario]: missing key 'seed' in the scenario\n"
            "f.yaml:2:1: error[scenario]: unknown key 'nmae' in the scenario (expected one of: name, robot, "
            "seed)\n");
}

TEST(MapReaderTest, NonMappingIsAnError) {
  core::DiagnosticSink sink;
  Context context{"f.yaml", &sink, "syntax"};
  YAML::Node root = *ParseText("- 1\n- 2\n", "f.yaml", sink);
  MapReader reader(root, context, "a program");
  EXPECT_FALSE(reader.ok());
  EXPECT_EQ(sink.FormatAll(), "f.yaml:1:1: error[syntax]: a program must be a mapping, not a sequence\n");
}

TEST(IdentifierTest, FollowsTheNameRule) {
  EXPECT_TRUE(IsIdentifier("put_block2"));
  EXPECT_FALSE(IsIdentifier("Put"));
  EXPECT_FALSE(IsIdentifier("2x"));
  EXPECT_FALSE(IsIdentifier("a-b"));
  EXPECT_FALSE(IsIdentifier(""));
}

}  // namespace
}  // namespace roboflow::yaml
