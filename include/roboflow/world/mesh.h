#pragma once

#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace roboflow::world {

// A mesh file that assimp cannot read, or one that has no usable triangles.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A triangle mesh in metres, re-centred so that the centre of its axis-aligned
// bounding box is the origin (the object's body frame, like every other object
// type of the world).
struct TriangleMesh {
  std::vector<std::array<float, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::array<double, 3> size{};  // bounding-box extents along x, y, z

  // Binary STL, the one MuJoCo 2.2 mesh format that needs no parsing
  // decisions (ASCII STL, PLY and GLB do not load in 2.2).
  std::string ToBinaryStl() const;
};

// Reads any format assimp imports (OBJ, STL, PLY, DAE, GLB/glTF, 3DS, FBX, ...)
// from memory, merges every mesh of the file with its node transforms, converts
// y-up formats (glTF, and Collada files after assimp applied their up_axis) to
// the world's z-up, multiplies by `scale` and re-centres. `file_name` only
// picks the format (by extension) and names the file in errors.
TriangleMesh ImportMesh(const std::string& bytes, const std::string& file_name, double scale);
// The same for a file on disk.
TriangleMesh ImportMeshFile(const std::filesystem::path& file, double scale);

}  // namespace roboflow::world
