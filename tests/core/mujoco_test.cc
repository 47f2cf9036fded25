#include "roboflow/core/mujoco.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "roboflow/core/data_pages.h"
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

// Pages of [begin, begin + bytes) that are resident (whole pages only).
std::size_t ResidentPages(const void* array, std::size_t bytes, std::size_t* pages = nullptr) {
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(array) + page - 1) / page * page;
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(array) + bytes) / page * page;
  std::vector<unsigned char> resident((end - begin) / page);
  EXPECT_EQ(::mincore(reinterpret_cast<void*>(begin), end - begin, resident.data()), 0);
  if (pages != nullptr) *pages = resident.size();
  std::size_t count = 0;
  for (unsigned char flags : resident) count += flags & 1;
  return count;
}

// The njmax-sized constraint arrays of `data` that have resident pages, by
// MuJoCo's names.
std::string ResidentConstraintArrays(const mjModel& model, const mjData& data) {
  const auto rows = static_cast<std::size_t>(model.njmax);
  const auto dofs = static_cast<std::size_t>(model.nv);
  std::string resident;
  auto check = [&](const char* name, const void* array, std::size_t bytes) {
    std::size_t pages = 0;
    if (ResidentPages(array, bytes, &pages) > 0) resident += std::string(" ") + name;
    EXPECT_GT(pages, 0u) << name;
  };
  check("efc_AR", data.efc_AR, sizeof(mjtNum) * rows * rows);
  check("efc_AR_colind", data.efc_AR_colind, sizeof(int) * rows * rows);
  check("efc_J", data.efc_J, sizeof(mjtNum) * rows * dofs);
  check("efc_JT", data.efc_JT, sizeof(mjtNum) * rows * dofs);
  check("efc_J_colind", data.efc_J_colind, sizeof(int) * rows * dofs);
  check("efc_JT_colind", data.efc_JT_colind, sizeof(int) * rows * dofs);
  return resident;
}

ModelPtr FallingBoxWithRows(int njmax) {
  std::string xml = kFallingBox;
  xml.replace(xml.find("<worldbody>"), 11, "<size njmax=\"" + std::to_string(njmax) + "\"/><worldbody>");
  ModelPtr model = LoadModelFromXml(xml);
  EXPECT_EQ(model->njmax, njmax);
  return model;
}

// The constraint arrays (efc_AR and its column indices, njmax x njmax; the
// Jacobians, njmax x nv) are not resident after MakeData, still read as
// mj_makeData's zeros, and the simulation steps as before.
TEST(MujocoTest, MakeDataLeavesTheConstraintArraysOutOfMemory) {
  ModelPtr model = FallingBoxWithRows(1500);  // efc_AR 18 MB, efc_AR_colind 9 MB
  DataPtr data = MakeData(model.get());
  EXPECT_EQ(ResidentConstraintArrays(*model, *data), "");
  for (int i = 0; i < 500; ++i) mj_step(model.get(), data.get());
  EXPECT_NEAR(data->qpos[2], 0.05, 2e-3);
  // A box resting on a plane: 4 contacts, a few dozen rows of 1500.
  EXPECT_LT(ResidentPages(data->efc_AR, sizeof(mjtNum) * 1500 * 1500), 8u);
  // (Reading maps the pages, so last.) Past the rows in use, the zeros.
  for (std::size_t i = 0; i < std::size_t{1500} * 1500; ++i) {
    if (i >= static_cast<std::size_t>(data->nefc) * data->nefc) {
      ASSERT_EQ(data->efc_AR[i], 0.0) << i;
    }
    ASSERT_EQ(data->efc_AR_colind[i], 0) << i;
  }
}

// The contacts and the small njmax-sized arrays between them and efc_AR go
// too (whole pages of the span); a run on such data is the same bit for bit
// as on data fresh from mj_makeData.
TEST(MujocoTest, MakeDataLeavesTheContactsAndSmallConstraintArraysOutOfMemory) {
  std::string xml = kFallingBox;
  xml.replace(xml.find("<worldbody>"), 11, "<size njmax=\"1500\" nconmax=\"600\"/><worldbody>");
  ModelPtr model = LoadModelFromXml(xml);
  DataPtr data = MakeData(model.get());
  std::size_t pages = 0;
  EXPECT_EQ(ResidentPages(data->contact, sizeof(mjContact) * 600, &pages), 0u);
  EXPECT_GT(pages, 50u);
  // efc_pos, efc_margin, efc_frictionloss, efc_diagApprox, efc_KBIP, efc_D
  // and efc_R follow each other: 10 numbers a row.
  EXPECT_EQ(ResidentPages(data->efc_pos, sizeof(mjtNum) * 1500 * 10, &pages), 0u);
  EXPECT_GT(pages, 20u);
  EXPECT_EQ(ResidentPages(data->efc_vel, sizeof(mjtNum) * 1500, &pages), 0u);
  DataPtr fresh(mj_makeData(model.get()));
  for (int i = 0; i < 500; ++i) {
    mj_step(model.get(), fresh.get());
    mj_step(model.get(), data.get());
  }
  ASSERT_GT(data->ncon, 0);
  for (int i = 0; i < model->nq; ++i) EXPECT_EQ(data->qpos[i], fresh->qpos[i]) << i;
  for (int i = 0; i < model->nv; ++i) EXPECT_EQ(data->qacc_warmstart[i], fresh->qacc_warmstart[i]) << i;
}

// mj_resetData zeroes the arena again (touching every page); released, the
// arrays are out of memory again and the run after the reset is the same
// bit for bit as on a data fresh from mj_makeData.
TEST(MujocoTest, ReleasedAfterAResetTheRunIsTheSame) {
  ModelPtr model = FallingBoxWithRows(1500);
  DataPtr fresh(mj_makeData(model.get()));
  DataPtr reset = MakeData(model.get());
  for (int i = 0; i < 300; ++i) mj_step(model.get(), reset.get());
  mj_resetData(model.get(), reset.get());
  EXPECT_NE(ResidentConstraintArrays(*model, *reset), "");
  ReleaseZeroConstraintPages(model.get(), reset.get());
  EXPECT_EQ(ResidentConstraintArrays(*model, *reset), "");
  for (int i = 0; i < 500; ++i) {
    mj_step(model.get(), fresh.get());
    mj_step(model.get(), reset.get());
  }
  for (int i = 0; i < model->nq; ++i) EXPECT_EQ(reset->qpos[i], fresh->qpos[i]) << i;
  for (int i = 0; i < model->nv; ++i) EXPECT_EQ(reset->qacc_warmstart[i], fresh->qacc_warmstart[i]) << i;
}

// Boxes resting on a plane and on each other, for contacts.
constexpr const char* kBoxPile = R"(
<mujoco>
  <size njmax="1500"/>
  <worldbody>
    <geom type="plane" size="1 1 0.1"/>
    <body pos="0 0 0.06"><freejoint/><geom type="box" size="0.05 0.05 0.05"/></body>
    <body pos="0.02 0.01 0.17" euler="0 0 0.4"><freejoint/><geom type="box" size="0.05 0.04 0.05"/></body>
    <body pos="0.3 0 0.2"><freejoint/><geom type="capsule" size="0.03 0.1"/></body>
  </worldbody>
</mujoco>)";

// A scratch for kinematics and collisions has no constraint arrays (its
// arena is smaller by them) and finds the same contacts, bit for bit, as a
// full mjData at the same state.
TEST(MujocoTest, CollisionScratchFindsTheContactsAFullDataFinds) {
  ModelPtr model = LoadModelFromXml(kBoxPile);
  DataPtr live = MakeData(model.get());
  for (int i = 0; i < 400; ++i) mj_step(model.get(), live.get());
  DataPtr full = MakeData(model.get());
  CollisionScratch scratch = MakeCollisionScratch(*model);
  EXPECT_EQ(scratch.model.njmax, 1);
  EXPECT_EQ(scratch.model.nconmax, model->nconmax);
  EXPECT_EQ(model->njmax, 1500);  // the original keeps its bound
  // efc_AR and its column indices (njmax x njmax) are most of what is left out.
  const std::size_t constraint_bytes = sizeof(mjtNum) * 1499 * 1499 + sizeof(int) * 1499 * 1499;
  EXPECT_LT(static_cast<std::size_t>(scratch.data->nbuffer) + constraint_bytes,
            static_cast<std::size_t>(full->nbuffer) + 1);
  for (auto [m, d] : {std::pair<const mjModel*, mjData*>{model.get(), full.get()},
                      std::pair<const mjModel*, mjData*>{&scratch.model, scratch.data.get()}}) {
    mju_copy(d->qpos, live->qpos, m->nq);
    mj_kinematics(m, d);
    mj_collision(m, d);
  }
  ASSERT_GT(full->ncon, 4);
  ASSERT_EQ(scratch.data->ncon, full->ncon);
  for (int c = 0; c < full->ncon; ++c) {
    const mjContact& a = full->contact[c];
    const mjContact& b = scratch.data->contact[c];
    EXPECT_EQ(a.geom1, b.geom1) << c;
    EXPECT_EQ(a.geom2, b.geom2) << c;
    EXPECT_EQ(a.dist, b.dist) << c;
    EXPECT_EQ(std::memcmp(a.pos, b.pos, sizeof(a.pos)), 0) << c;
    EXPECT_EQ(std::memcmp(a.frame, b.frame, sizeof(a.frame)), 0) << c;
  }
  EXPECT_EQ(std::memcmp(full->geom_xpos, scratch.data->geom_xpos, sizeof(mjtNum) * 3 * model->ngeom), 0);
  EXPECT_FALSE(DescribeDataWarnings(scratch.data.get()).has_value());
}

// Stepped with its own model by mistake, the scratch makes no constraint
// rows and raises MuJoCo's warning (a sim_error in a run), instead of
// writing past its arrays or letting the boxes fall through the floor
// silently (which MuJoCo 2.2.2 does with njmax 0).
TEST(MujocoTest, ACollisionScratchSteppedMakesNoConstraintRows) {
  test_support::AllowMujocoWarnings allowed;
  ModelPtr model = LoadModelFromXml(kBoxPile);
  CollisionScratch scratch = MakeCollisionScratch(*model);
  for (int i = 0; i < 100; ++i) mj_step(&scratch.model, scratch.data.get());
  EXPECT_GT(scratch.data->ncon, 0);
  EXPECT_EQ(scratch.data->nefc, 0);
  const std::optional<std::string> warnings = DescribeDataWarnings(scratch.data.get());
  ASSERT_TRUE(warnings.has_value());
  EXPECT_NE(warnings->find("constraint buffer full"), std::string::npos) << *warnings;
  const std::vector<std::string> raised = TakeMujocoWarnings();
  ASSERT_FALSE(raised.empty());
  EXPECT_NE(raised.front().find("constraint buffer is full"), std::string::npos) << raised.front();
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
