#include "roboflow/world/mesh.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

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

// A binary STL of `count` distinct, non-degenerate triangles.
std::string BinaryStlOf(std::size_t count) {
  std::string out(80, '\0');
  const auto n = static_cast<std::uint32_t>(count);
  out.append(reinterpret_cast<const char*>(&n), 4);
  std::string triangle(50, '\0');
  for (std::size_t i = 0; i < count; ++i) {
    const float x = static_cast<float>(i) * 1e-5f;
    const float corners[9] = {x, 0.0f, 0.0f, x, 0.001f, 0.0f, x, 0.0f, 0.001f};
    std::memcpy(triangle.data() + 12, corners, sizeof(corners));
    out += triangle;
  }
  return out;
}

// A scanned mesh of 2 million faces (100 MB as binary STL) is refused by
// its size before the importer sees it, a 2 GB file before it is read; one
// small enough to read but over the triangle limit after import.
TEST(MeshTest, HugeMeshesAreRefusedWithTheirNumbers) {
  try {
    ImportMesh(BinaryStlOf(2000000), "scan.stl", 1.0);
    FAIL() << "expected MeshError";
  } catch (const MeshError& error) {
    EXPECT_STREQ(error.what(), "mesh scan.stl is 95.4 MB; at most 16 MB are read (decimate it first)");
  }
  const std::filesystem::path sparse =
      std::filesystem::temp_directory_path() / "roboflow_mesh_test_sparse.stl";
  std::ofstream(sparse).put('x');
  std::filesystem::resize_file(sparse, std::uintmax_t{2} << 30);  // sparse: no disk used, nothing read
  try {
    ImportMeshFile(sparse, 1.0);
    FAIL() << "expected MeshError";
  } catch (const MeshError& error) {
    EXPECT_EQ(std::string(error.what()),
              "mesh " + sparse.string() + " is 2048.0 MB; at most 16 MB are read (decimate it first)");
  }
  std::filesystem::remove(sparse);
  try {
    ImportMesh(BinaryStlOf(kMaxMeshTriangles + 1), "dense.stl", 1.0);
    FAIL() << "expected MeshError";
  } catch (const MeshError& error) {
    EXPECT_STREQ(
        error.what(),
        "mesh dense.stl has 200001 triangles; at most 200000 (decimate it first: MuJoCo collides its "
        "convex hull anyway)");
  }
}

}  // namespace
}  // namespace roboflow::world
