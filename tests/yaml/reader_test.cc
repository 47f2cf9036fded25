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

// Found by fuzzing scenario files: a name in another encoding was accepted
// and `run` failed writing it back (JSON holds UTF-8 only). Escapes cannot
// make such text: yaml-cpp rejects "\uD800" itself.
TEST(ParseTextTest, TextThatIsNotUtf8IsLocated) {
  core::DiagnosticSink sink;
  EXPECT_FALSE(
      ParseText("name: d\xe5mo\nb: [ok, \"\xed\xa0\x80\"]\n\xc0\xaf: 1\n", "f.yaml", sink).has_value());
  EXPECT_EQ(
      sink.FormatAll(),
      "f.yaml:1:7: error[syntax]: text that is not valid UTF-8 (byte 2 of the value is 0xe5); files are "
      "read as UTF-8\n"
      "f.yaml:2:9: error[syntax]: text that is not valid UTF-8 (byte 1 of the value is 0xed); files are "
      "read as UTF-8\n"
      "f.yaml:3:1: error[syntax]: text that is not valid UTF-8 (byte 1 of the value is 0xc0); files are "
      "read as UTF-8\n");
  core::DiagnosticSink escaped;
  EXPECT_FALSE(ParseText("a: \"\\uD800\"\n", "f.yaml", escaped).has_value());
  EXPECT_EQ(escaped.FormatAll(), "f.yaml:1:11: error[syntax]: not valid YAML: invalid unicode: 55296\n");
  core::DiagnosticSink fine;
  EXPECT_TRUE(ParseText("name: \"bl\xc3\xa9 \\u00e9 \xf0\x9f\xa4\x96\"\n", "f.yaml", fine).has_value());
  EXPECT_EQ(fine.FormatAll(), "");
}

// Editors on Windows save UTF-8 with a byte order mark; it is not part of
// the text and does not shift the columns of the first line.
TEST(ParseTextTest, ByteOrderMarkIsIgnored) {
  core::DiagnosticSink sink;
  std::optional<YAML::Node> root = ParseText("\xEF\xBB\xBFname: demo\nb: 1\n", "f.yaml", sink);
  ASSERT_TRUE(root.has_value()) << sink.FormatAll();
  EXPECT_EQ((*root)["name"].Scalar(), "demo");
  Context context{"f.yaml", &sink, "param"};
  EXPECT_FALSE(ReadInt((*root)["name"], context, "seed").has_value());
  EXPECT_EQ(sink.FormatAll(), "f.yaml:1:7: error[param]: seed must be an integer, not 'demo'\n");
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

// One reader takes every number of every file, so this is every file's rule.
TEST(ReadTest, NotANumberInfinityAndOverflowAreNotNumbers) {
  core::DiagnosticSink sink;
  Context context{"f.yaml", &sink, "param"};
  YAML::Node root =
      *ParseText("a: nan\nb: .nan\nc: inf\nd: -.inf\ne: 1e999\nf: -1e400\ng: 1e308\n", "f.yaml", sink);
  for (const char* key : {"a", "b", "c", "d", "e", "f"}) {
    EXPECT_FALSE(ReadDouble(root[key], context, key).has_value()) << key;
  }
  EXPECT_EQ(ReadDouble(root["g"], context, "g"), 1e308);  // finite: the readers' own bounds judge it
  EXPECT_EQ(sink.FormatAll(),
            "f.yaml:1:4: error[param]: a must be a number, not 'nan'\n"
            "f.yaml:2:4: error[param]: b must be a number, not '.nan'\n"
            "f.yaml:3:4: error[param]: c must be a number, not 'inf'\n"
            "f.yaml:4:4: error[param]: d must be a number, not '-.inf'\n"
            "f.yaml:5:4: error[param]: e must be a number, not '1e999'\n"
            "f.yaml:6:4: error[param]: f must be a number, not '-1e400'\n");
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
