#include "roboflow/core/mujoco.h"

#include <gtest/gtest.h>

#include "roboflow/core/version.h"
#include "roboflow/test_support/mujoco_warnings.h"

namespace roboflow::core {
namespace {

constexpr const char* kFallingBox = R"(
<mujoco>
  <worldbody>
    <geom type="plane" size="1 1 0.1"/>
    <body pos="0 0 0.5"><freejoint/><geom type="box" size="0.05 0.05 0.05" mass="0.1"/></body>
  </worldbody>
</mujoco>)";

TEST(MujocoTest, LinksTheRequiredVersion) { EXPECT_EQ(MujocoVersion(), "2.2.2"); }

TEST(MujocoTest, LoadsFromMemoryAndSteps) {
  ModelPtr model = LoadModelFromXml(kFallingBox);
  DataPtr data = MakeData(model.get());
  for (int i = 0; i < 500; ++i) mj_step(model.get(), data.get());
  EXPECT_NEAR(data->qpos[2], 0.05, 2e-3);  // the box has come to rest on the plane
  EXPECT_FALSE(DescribeDataWarnings(data.get()).has_value());
}

TEST(MujocoTest, InMemoryIncludesResolve) {
  const std::string main_xml =
      R"(<mujoco><include file="part.xml"/><worldbody><geom type="plane" size="1 1 0.1"/></worldbody></mujoco>)";
  const std::string part_xml =
      R"(<mujoco><worldbody><body name="ball" pos="0 0 1"><freejoint/><geom type="sphere" size="0.1"/></body></worldbody></mujoco>)";
  ModelPtr model = LoadModelFromXml(main_xml, {{"part.xml", part_xml}});
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_BODY, "ball"), 0);
}

TEST(MujocoTest, CompileErrorsThrowWithTheCompilerMessage) {
  try {
    LoadModelFromXml("<mujoco><worldbody><geom type=\"nonsense\"/></worldbody></mujoco>");
    FAIL() << "expected MujocoError";
  } catch (const MujocoError& error) {
    EXPECT_NE(std::string(error.what()).find("cannot compile model.xml"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("nonsense"), std::string::npos) << error.what();
  }
}

TEST(MujocoTest, MujocoErrorsThrowInsteadOfExiting) { EXPECT_THROW(mju_error("deliberate"), MujocoError); }

TEST(MujocoTest, BadStateRaisesADataWarning) {
  ModelPtr model = LoadModelFromXml(kFallingBox);
  DataPtr data = MakeData(model.get());
  data->qvel[0] = std::numeric_limits<double>::quiet_NaN();
  {
    test_support::AllowMujocoWarnings allow;
    mj_step(model.get(), data.get());
  }
  const std::optional<std::string> description = DescribeDataWarnings(data.get());
  ASSERT_TRUE(description.has_value());
  EXPECT_NE(description->find("bad qvel"), std::string::npos) << *description;
  EXPECT_FALSE(TakeMujocoWarnings().empty());
  ClearDataWarnings(data.get());
  EXPECT_FALSE(DescribeDataWarnings(data.get()).has_value());
}

}  // namespace
}  // namespace roboflow::core
