#include "roboflow/yaml/writer.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "roboflow/yaml/reader.h"

namespace roboflow::yaml {
namespace {

// What a reader makes of `key: <scalar>`: the string, and whether it was
// written plain (tag "?") or quoted (tag "!").
struct ReadBack {
  std::string text;
  bool plain = false;
};
ReadBack Read(const std::string& scalar) {
  const YAML::Node node = YAML::Load("key: " + scalar)["key"];
  return {node.Scalar(), node.Tag() == "?"};
}

// Every word the writers quoted before they shared this rule: the program
// writer's 10 (authoring/yaml_writer.cc), the scenario writer's 9
// (scenario/write.cc) and the program-name list's 8 (authoring/names.h).
TEST(PlainScalarTest, QuotesEveryWordAnyWriterQuoted) {
  const std::vector<std::string> program_writer = {"y",   "n",    "yes",   "no",   "on",
                                                   "off", "true", "false", "null", "nan"};
  const std::vector<std::string> scenario_writer = {"true", "false", "null", "yes", "no",
                                                    "on",   "off",   "y",    "n"};
  const std::vector<std::string> program_names = {"y", "n", "yes", "no", "on", "off", "true", "false"};
  for (const auto* list : {&program_writer, &scenario_writer, &program_names}) {
    for (const std::string& word : *list) {
      std::string upper = word, capital = word;
      for (char& c : upper) c = static_cast<char>(c - 'a' + 'A');
      capital[0] = static_cast<char>(capital[0] - 'a' + 'A');
      for (const std::string& spelling : {word, upper, capital}) {
        EXPECT_EQ(PlainScalar(spelling), "\"" + spelling + "\"");
        const ReadBack back = Read(PlainScalar(spelling));
        EXPECT_EQ(back.text, spelling);
        EXPECT_FALSE(back.plain) << spelling;
      }
    }
  }
}

// The program format's name rule: exactly the lowercase words.
TEST(IsYaml11BooleanTest, TheEightLowercaseWords) {
  for (const char* word : {"y", "n", "yes", "no", "on", "off", "true", "false"}) {
    EXPECT_TRUE(IsYaml11Boolean(word)) << word;
  }
  for (const char* word : {"Yes", "TRUE", "null", "nan", "yess", "", "of"}) {
    EXPECT_FALSE(IsYaml11Boolean(word)) << word;
  }
}

TEST(PlainScalarTest, NamesAndPathsStayPlain) {
  for (const std::string text : {"block_1", "Table", "_private", "a.b", "models/pr2/pr2.xml", "../shared/",
                                 "pick-up", "yes_please", "nano", "only", "nullable", "x1"}) {
    EXPECT_EQ(PlainScalar(text), text);
    const ReadBack back = Read(PlainScalar(text));
    EXPECT_EQ(back.text, text);
    EXPECT_TRUE(back.plain) << text;
  }
}

TEST(PlainScalarTest, AnythingElseIsQuotedAndReadsBackTheSame) {
  for (const std::string text :
       {"",   "1",   "1.5", "-x",  ".inf", ".nan",       "~",         "a b",         "a: b",
        "#x", "a#b", "[x]", "{x}", "'x'",  "say \"hi\"", "tab\there", "line\nbreak", "caf\xc3\xa9",
        "*x", "&x",  "!x",  "%x",  "@x",   "`x`",        "a,b",       "/abs/path"}) {
    const std::string scalar = PlainScalar(text);
    EXPECT_EQ(scalar.front(), '"') << text;
    const ReadBack back = Read(scalar);
    EXPECT_EQ(back.text, text);
    EXPECT_FALSE(back.plain) << text;
  }
  EXPECT_EQ(PlainScalar("say \"hi\"\n"), "\"say \\\"hi\\\"\\n\"");
}

}  // namespace
}  // namespace roboflow::yaml
