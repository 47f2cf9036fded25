#include "roboflow/core/mujoco.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <vector>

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

// efc_AR (njmax x njmax numbers) is not resident after MakeData, still
// reads as mj_makeData's zeros, and the simulation steps as before.
TEST(MujocoTest, MakeDataLeavesTheSolverMatrixOutOfMemory) {
  const std::string xml =
      std::string(kFallingBox)
          .replace(std::string(kFallingBox).find("<worldbody>"), 11, "<size njmax=\"1500\"/><worldbody>");
  ModelPtr model = LoadModelFromXml(xml);
  ASSERT_EQ(model->njmax, 1500);
  DataPtr data = MakeData(model.get());
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const std::size_t bytes = sizeof(mjtNum) * 1500 * 1500;  // 18 MB
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data->efc_AR) + page - 1) / page * page;
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data->efc_AR) + bytes) / page * page;
  std::vector<unsigned char> resident((end - begin) / page);
  ASSERT_EQ(::mincore(reinterpret_cast<void*>(begin), end - begin, resident.data()), 0);
  std::size_t resident_pages = 0;
  for (unsigned char flags : resident) resident_pages += flags & 1;
  EXPECT_EQ(resident_pages, 0u) << "of " << resident.size();
  for (std::size_t i = 0; i < std::size_t{1500} * 1500; ++i) ASSERT_EQ(data->efc_AR[i], 0.0) << i;
  for (int i = 0; i < 500; ++i) mj_step(model.get(), data.get());
  EXPECT_NEAR(data->qpos[2], 0.05, 2e-3);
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
