#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace roboflow::world {

// How large a mesh may be. A scanned object of millions of faces would take
// the importer minutes and gigabytes, MuJoCo's convex hull and inertia as
// long again, for a body that collides as its hull anyway: it is refused at
// once, with the numbers, so that it can be decimated first. A binary STL
// at the triangle limit is 10 MB; the file limit leaves room for text
// formats and several meshes per file.
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{16} << 20;
inline constexpr std::size_t kMaxMeshTriangles = 200000;

// A mesh file that assimp cannot read, one that has no usable triangles, or
// one past the limits above.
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
