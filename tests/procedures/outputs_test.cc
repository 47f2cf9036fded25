// The procedures' output names are the language's: a program's edges name
// exactly what the procedures answer.

#include "roboflow/procedures/outputs.h"

#include <algorithm>
#include <span>
#include <string_view>

#include <gtest/gtest.h>

#include "roboflow/lang/program.h"

namespace roboflow::procedures {
namespace {

bool IsOutputOf(lang::NodeKind kind, std::string_view output) {
  const std::span<const std::string_view> outputs = lang::OutputsOf(kind);
  return std::find(outputs.begin(), outputs.end(), output) != outputs.end();
}

TEST(Outputs, AreTheOutputsTheLanguageGivesEachProcedure) {
  EXPECT_EQ(lang::OutputsOf(lang::NodeKind::kLookAt).size(), 1u);
  EXPECT_TRUE(IsOutputOf(lang::NodeKind::kLookAt, output::kDone));
  EXPECT_EQ(lang::OutputsOf(lang::NodeKind::kNavigate).size(), 2u);
  EXPECT_TRUE(IsOutputOf(lang::NodeKind::kNavigate, output::kSuccess));
  EXPECT_TRUE(IsOutputOf(lang::NodeKind::kNavigate, output::kFailure));
  EXPECT_EQ(lang::OutputsOf(lang::NodeKind::kManipulate).size(), 4u);
  for (std::string_view output :
       {output::kSuccess, output::kNotFound, output::kUnreachable, output::kFailure})
    EXPECT_TRUE(IsOutputOf(lang::NodeKind::kManipulate, output)) << output;
}

}  // namespace
}  // namespace roboflow::procedures
