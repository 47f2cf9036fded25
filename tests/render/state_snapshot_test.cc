// Drawing a running simulation must not change it (issue 16): a snapshot
// reads the live data and writes only its own copy, pictures drawn from it
// show the current state, and a run that draws from snapshots between its
// steps follows the same trajectory, bit for bit, as one that does not draw.

#include "roboflow/render/state_snapshot.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/render/offscreen_renderer.h"
#include "roboflow/test_support/data_bytes.h"

namespace roboflow::render {
namespace {

using test_support::DataBytes;

// Boxes falling onto each other and the floor (contacts, so the constraint
// solver and its warm start matter) and a pendulum, with an observer camera.
constexpr const char* kPileXml = R"(
<mujoco model="pile">
  <option timestep="0.002"/>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom type="plane" size="2 2 0.1" rgba="0.6 0.6 0.6 1"/>
    <body name="a" pos="0 0 0.12">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.1" rgba="0.9 0.1 0.1 1"/>
    </body>
    <body name="b" pos="0.05 0.02 0.4" euler="0.3 0.2 0.1">
      <freejoint/>
      <geom type="box" size="0.08 0.06 0.05" rgba="0.1 0.9 0.1 1"/>
    </body>
    <body name="c" pos="-0.04 0.03 0.7" euler="0.1 0.5 0.9">
      <freejoint/>
      <geom type="capsule" size="0.03 0.08" rgba="0.1 0.1 0.9 1"/>
    </body>
    <body name="arm" pos="0.6 0 0.5">
      <joint name="swing" type="hinge" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.02"/>
    </body>
    <camera name="observer" pos="1.5 -1.5 1.2" xyaxes="1 1 0 -0.3 0.3 1"/>
  </worldbody>
</mujoco>
)";

class StateSnapshotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = core::LoadModelFromXml(kPileXml);
    data_ = core::MakeData(model_.get());
    mj_forward(model_.get(), data_.get());
  }

  void Step(mjData* data, int steps) const {
    for (int i = 0; i < steps; ++i) mj_step(model_.get(), data);
  }

  std::vector<mjtNum> StateOf(const mjData& data) const {
    std::vector<mjtNum> state(data.qpos, data.qpos + model_->nq);
    state.insert(state.end(), data.qvel, data.qvel + model_->nv);
    state.insert(state.end(), data.qacc_warmstart, data.qacc_warmstart + model_->nv);
    state.push_back(data.time);
    return state;
  }

  core::ModelPtr model_;
  core::DataPtr data_;
};

TEST_F(StateSnapshotTest, CaptureWritesNothingIntoTheLiveData) {
  Step(data_.get(), 150);  // boxes in contact, mid-run
  ASSERT_GT(data_->ncon, 0);
  const DataBytes before(*model_, *data_);
  StateSnapshot snapshot(*model_);
  snapshot.Capture(*data_);
  EXPECT_EQ(before.ChangesIn(*data_), "");
}

TEST_F(StateSnapshotTest, TheCopyIsCurrentWhereTheLiveDataIsOneStepBehind) {
  Step(data_.get(), 150);
  // After mj_step the live poses are those computed before the integration.
  const int body = mj_name2id(model_.get(), mjOBJ_BODY, "b");
  const int qpos = model_->jnt_qposadr[model_->body_jntadr[body]];
  ASSERT_NE(data_->xpos[3 * body + 2], data_->qpos[qpos + 2]);
  StateSnapshot snapshot(*model_);
  const mjData& copy = snapshot.Capture(*data_);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(copy.xpos[3 * body + i], data_->qpos[qpos + i]);
  EXPECT_EQ(copy.time, data_->time);
  EXPECT_EQ(&copy, &snapshot.data());
}

// The issue's bug in small: drawing every few steps, from a snapshot, leaves
// the trajectory bit for bit as it is without pictures; bringing the live
// data up to date with mj_forward instead (as the trace pictures did) moves
// it, because mj_forward stores its solve as the next step's warm start.
TEST_F(StateSnapshotTest, DrawingFromSnapshotsBetweenStepsKeepsTheTrajectoryBitForBit) {
  core::DataPtr drawn = core::MakeData(model_.get());
  core::DataPtr forwarded = core::MakeData(model_.get());
  mj_copyData(drawn.get(), model_.get(), data_.get());
  mj_copyData(forwarded.get(), model_.get(), data_.get());
  StateSnapshot snapshot(*model_);
  OffscreenRenderer renderer(*model_, RenderPreset::kReport);
  for (int frame = 0; frame < 12; ++frame) {
    Step(data_.get(), 25);
    Step(drawn.get(), 25);
    Step(forwarded.get(), 25);
    renderer.RenderRgb(snapshot.Capture(*drawn), NamedCamera{"observer"}, {160, 120});
    mj_forward(model_.get(), forwarded.get());
  }
  EXPECT_EQ(StateOf(*drawn), StateOf(*data_));
  EXPECT_NE(StateOf(*forwarded), StateOf(*data_));
}

TEST_F(StateSnapshotTest, PicturesFromASnapshotAreThoseOfTheCurrentState) {
  Step(data_.get(), 150);
  core::DataPtr current = core::MakeData(model_.get());
  mj_copyData(current.get(), model_.get(), data_.get());
  mj_forward(model_.get(), current.get());
  OffscreenRenderer renderer(*model_);
  StateSnapshot snapshot(*model_);
  const RgbdFrame from_snapshot =
      renderer.Render(snapshot.Capture(*data_), NamedCamera{"observer"}, {160, 120});
  const RgbdFrame from_current = renderer.Render(*current, NamedCamera{"observer"}, {160, 120});
  EXPECT_EQ(from_snapshot.rgb.pixels, from_current.rgb.pixels);
  EXPECT_EQ(from_snapshot.depth.metres, from_current.depth.metres);
}

// The snapshot copies only mj_forward's inputs, not the arena: what it
// computes from them is what mj_copyData + mj_forward gives, bit for bit.
TEST_F(StateSnapshotTest, TheCopyComputesWhatAWholeCopyWould) {
  Step(data_.get(), 150);
  ASSERT_GT(data_->ncon, 0);
  core::DataPtr whole = core::MakeData(model_.get());
  mj_copyData(whole.get(), model_.get(), data_.get());
  mj_forward(model_.get(), whole.get());
  StateSnapshot snapshot(*model_);
  const mjData& copy = snapshot.Capture(*data_);
  const mjModel* m = model_.get();
  auto same = [](const mjtNum* a, const mjtNum* b, int n) {
    return std::memcmp(a, b, sizeof(mjtNum) * n) == 0;
  };
  EXPECT_TRUE(same(copy.qpos, whole->qpos, m->nq));
  EXPECT_TRUE(same(copy.xpos, whole->xpos, 3 * m->nbody));
  EXPECT_TRUE(same(copy.xquat, whole->xquat, 4 * m->nbody));
  EXPECT_TRUE(same(copy.xmat, whole->xmat, 9 * m->nbody));
  EXPECT_TRUE(same(copy.geom_xpos, whole->geom_xpos, 3 * m->ngeom));
  EXPECT_TRUE(same(copy.geom_xmat, whole->geom_xmat, 9 * m->ngeom));
  EXPECT_TRUE(same(copy.cam_xpos, whole->cam_xpos, 3 * m->ncam));
  EXPECT_TRUE(same(copy.cam_xmat, whole->cam_xmat, 9 * m->ncam));
  EXPECT_TRUE(same(copy.light_xpos, whole->light_xpos, 3 * m->nlight));
  ASSERT_EQ(copy.ncon, whole->ncon);
  ASSERT_EQ(copy.nefc, whole->nefc);
  EXPECT_TRUE(same(copy.qacc, whole->qacc, m->nv));
  EXPECT_TRUE(same(copy.efc_force, whole->efc_force, copy.nefc));
  EXPECT_EQ(copy.time, whole->time);
}

// With a scene-sized njmax the constraint arrays are most of an mjData;
// capturing leaves the copy's unused rows out of memory (mj_copyData wrote
// them all).
TEST_F(StateSnapshotTest, CaptureLeavesTheUnusedConstraintRowsOutOfMemory) {
  std::string xml = kPileXml;
  xml.replace(xml.find("<worldbody>"), 11, "<size njmax=\"1500\"/><worldbody>");
  core::ModelPtr model = core::LoadModelFromXml(xml);
  core::DataPtr live = core::MakeData(model.get());
  for (int i = 0; i < 150; ++i) mj_step(model.get(), live.get());
  StateSnapshot snapshot(*model);
  const mjData& copy = snapshot.Capture(*live);
  ASSERT_GT(copy.nefc, 0);
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const std::size_t bytes = sizeof(mjtNum) * 1500 * 1500;  // 18 MB
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(copy.efc_AR) + page - 1) / page * page;
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(copy.efc_AR) + bytes) / page * page;
  std::vector<unsigned char> resident((end - begin) / page);
  ASSERT_EQ(::mincore(reinterpret_cast<void*>(begin), end - begin, resident.data()), 0);
  std::size_t resident_pages = 0;
  for (unsigned char flags : resident) resident_pages += flags & 1;
  // The solver writes nefc x nefc numbers (nefc is a few dozen here).
  const std::size_t written = sizeof(mjtNum) * copy.nefc * copy.nefc / page + 2;
  EXPECT_LE(resident_pages, written) << "of " << resident.size();
}

TEST_F(StateSnapshotTest, DataOfAnotherModelIsARenderError) {
  core::ModelPtr other =
      core::LoadModelFromXml(R"(<mujoco><worldbody><geom size="1"/></worldbody></mujoco>)");
  core::DataPtr other_data = core::MakeData(other.get());
  StateSnapshot snapshot(*model_);
  try {
    snapshot.Capture(*other_data);
    FAIL() << "expected a RenderError";
  } catch (const RenderError& error) {
    EXPECT_STREQ(error.what(),
                 fmt::format("cannot take a snapshot of the simulation to draw it: the data belongs to "
                             "another model (its arena is {} bytes, this model's {})",
                             other_data->nbuffer, data_->nbuffer)
                     .c_str());
  }
}

}  // namespace
}  // namespace roboflow::render
