#include "roboflow/world/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <assimp/Importer.hpp>

#include "roboflow/core/files.h"

namespace roboflow::world {
namespace {

// Formats whose coordinates assimp hands over y-up: glTF by its standard,
// Collada because assimp rotates every file to y-up from its declared
// up_axis. Everything else (STL, PLY, OBJ, ...) is taken as stored, z up, as
// robotics meshes are.
bool IsYUpFormat(std::string extension) {
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".gltf" || extension == ".glb" || extension == ".dae";
}

void AppendFloat(std::string& out, float value) {
  char bytes[4];
  std::memcpy(bytes, &value, 4);
  out.append(bytes, 4);
}

}  // namespace

std::string TriangleMesh::ToBinaryStl() const {
  std::string out(80, '\0');
  const std::string header = "roboflow world mesh";
  std::copy(header.begin(), header.end(), out.begin());
  const auto count = static_cast<std::uint32_t>(triangles.size());
  char count_bytes[4];
  std::memcpy(count_bytes, &count, 4);
  out.append(count_bytes, 4);
  for (const auto& triangle : triangles) {
    const auto& a = vertices[static_cast<size_t>(triangle[0])];
    const auto& b = vertices[static_cast<size_t>(triangle[1])];
    const auto& c = vertices[static_cast<size_t>(triangle[2])];
    const float ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const float vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    float nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const float length = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (length > 0) {
      nx /= length;
      ny /= length;
      nz /= length;
    }
    for (float value : {nx, ny, nz}) AppendFloat(out, value);
    for (const auto* vertex : {&a, &b, &c}) {
      for (float value : *vertex) AppendFloat(out, value);
    }
    out.append(2, '\0');
  }
  return out;
}

TriangleMesh ImportMesh(const std::string& bytes, const std::string& file_name, double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) {
    throw MeshError(fmt::format("mesh scale must be a positive number, got {}", scale));
  }
  if (bytes.size() > kMaxMeshFileBytes) {
    throw MeshError(fmt::format("mesh {} is {:.1f} MB; at most {} MB are read (decimate it first)", file_name,
                                static_cast<double>(bytes.size()) / (1 << 20), kMaxMeshFileBytes >> 20));
  }
  const std::string extension = std::filesystem::path(file_name).extension().string();
  Assimp::Importer importer;
  // Points and lines cannot collide; drop them instead of failing on them.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(),
                                                     aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                         aiProcess_PreTransformVertices |
                                                         aiProcess_SortByPType | aiProcess_FindDegenerates,
                                                     extension.empty() ? "" : extension.c_str() + 1);
  if (scene == nullptr) {
    throw MeshError(fmt::format("cannot read mesh {}: {}", file_name, importer.GetErrorString()));
  }
  std::size_t faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces += scene->mMeshes[m]->mNumFaces;
  if (faces > kMaxMeshTriangles) {
    throw MeshError(
        fmt::format("mesh {} has {} triangles; at most {} (decimate it first: MuJoCo collides its "
                    "convex hull anyway)",
                    file_name, faces, kMaxMeshTriangles));
  }
  const bool y_up = IsYUpFormat(extension);
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* source = scene->mMeshes[m];
    if ((source->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < source->mNumVertices; ++v) {
      const aiVector3D& p = source->mVertices[v];
      // y-up to z-up: a rotation of +90 degrees about x.
      const double x = p.x, y = y_up ? -p.z : p.y, z = y_up ? p.y : p.z;
      mesh.vertices.push_back(
          {static_cast<float>(x * scale), static_cast<float>(y * scale), static_cast<float>(z * scale)});
    }
    for (unsigned f = 0; f < source->mNumFaces; ++f) {
      const aiFace& face = source->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) throw MeshError(fmt::format("mesh {} has no triangles", file_name));

  std::array<double, 3> low{}, high{};
  low.fill(std::numeric_limits<double>::infinity());
  high.fill(-std::numeric_limits<double>::infinity());
  for (const auto& vertex : mesh.vertices) {
    for (size_t i = 0; i < 3; ++i) {
      low[i] = std::min(low[i], static_cast<double>(vertex[i]));
      high[i] = std::max(high[i], static_cast<double>(vertex[i]));
    }
  }
  for (size_t i = 0; i < 3; ++i) mesh.size[i] = high[i] - low[i];
  if (*std::min_element(mesh.size.begin(), mesh.size.end()) < 1e-3) {
    throw MeshError(
        fmt::format("mesh {} is flat ({:.4g} x {:.4g} x {:.4g} m after scaling): a solid needs "
                    "at least 1 mm in every direction",
                    file_name, mesh.size[0], mesh.size[1], mesh.size[2]));
  }
  for (auto& vertex : mesh.vertices) {
    for (size_t i = 0; i < 3; ++i) vertex[i] -= static_cast<float>((low[i] + high[i]) / 2);
  }
  return mesh;
}

TriangleMesh ImportMeshFile(const std::filesystem::path& file, double scale) {
  // Before reading it: a file of gigabytes is not loaded into memory to be
  // refused.
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (!error && size > kMaxMeshFileBytes) {
    throw MeshError(fmt::format("mesh {} is {:.1f} MB; at most {} MB are read (decimate it first)",
                                file.string(), static_cast<double>(size) / (1 << 20),
                                kMaxMeshFileBytes >> 20));
  }
  const std::optional<std::string> contents = core::ReadFile(file);
  if (!contents) throw MeshError(fmt::format("cannot open mesh file {}", file.string()));
  return ImportMesh(*contents, file.string(), scale);
}

}  // namespace roboflow::world
