#include "roboflow/world/mesh.h"

#include <cstring>

#include <gtest/gtest.h>

#include "mesh_files.h"
#include "roboflow/core/mujoco.h"

namespace roboflow::world {
namespace {

using testing::MakeBox;

TEST(MeshTest, ImportsAsciiPlyRecentredAndScaled) {
  const auto ply = testing::ToPly(MakeBox({0.08, 0.05, 0.12}, {1.0, 2.0, 3.0}));
  const TriangleMesh mesh = ImportMesh(ply, "box.ply", 0.5);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_NEAR(mesh.size[0], 0.04, 1e-6);
  EXPECT_NEAR(mesh.size[1], 0.025, 1e-6);
  EXPECT_NEAR(mesh.size[2], 0.06, 1e-6);
  for (const auto& vertex : mesh.vertices) {
    EXPECT_NEAR(std::abs(vertex[2]), 0.03, 1e-6);  // centred on the bounding box
  }
}

TEST(MeshTest, ColladaZUpStaysZUp) {
  const auto dae = testing::ToDae(MakeBox({0.08, 0.05, 0.12}, {0.0, 0.0, 0.0}));
  const TriangleMesh mesh = ImportMesh(dae, "box.dae", 1.0);
  EXPECT_NEAR(mesh.size[0], 0.08, 1e-6);
  EXPECT_NEAR(mesh.size[1], 0.05, 1e-6);
  EXPECT_NEAR(mesh.size[2], 0.12, 1e-6);
}

TEST(MeshTest, BinaryStlLoadsIntoMujoco) {
  const TriangleMesh mesh = ImportMesh(testing::ToPly(MakeBox({0.1, 0.1, 0.1}, {0, 0, 0})), "box.ply", 1.0);
  const std::string stl = mesh.ToBinaryStl();
  ASSERT_EQ(stl.size(), 84u + 50u * 12u);
  std::uint32_t count = 0;
  std::memcpy(&count, stl.data() + 80, 4);
  EXPECT_EQ(count, 12u);
  const core::ModelPtr model = core::LoadModelFromXml(
      "<mujoco><asset><mesh name=\"m\" file=\"m.stl\"/></asset><worldbody><body><freejoint/>"
      "<geom type=\"mesh\" mesh=\"m\" density=\"1000\"/></body></worldbody></mujoco>",
      {{"m.stl", stl}});
  // 10 cm cube of water.
  EXPECT_NEAR(model->body_mass[1], 1.0, 1e-3);
}

TEST(MeshTest, ReportsUnreadableAndFlatMeshes) {
  try {
    ImportMesh("this is not a mesh", "junk.ply", 1.0);
    FAIL() << "expected MeshError";
  } catch (const MeshError& error) {
    EXPECT_NE(std::string(error.what()).find("cannot read mesh junk.ply"), std::string::npos) << error.what();
  }
  try {
    ImportMesh(testing::ToPly(MakeBox({0.1, 0.1, 0.0}, {0, 0, 0})), "flat.ply", 1.0);
    FAIL() << "expected MeshError";
  } catch (const MeshError& error) {
    EXPECT_NE(std::string(error.what()).find("is flat"), std::string::npos) << error.what();
  }
  EXPECT_THROW(ImportMeshFile("/nonexistent/mesh.obj", 1.0), MeshError);
  EXPECT_THROW(ImportMesh("x", "x.ply", -1.0), MeshError);
}

}  // namespace
}  // namespace roboflow::world
