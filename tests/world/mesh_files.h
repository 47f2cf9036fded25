#pragma once

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

// Test meshes written by the tests themselves: a box of a given size as an
// ASCII PLY and as a Collada (DAE) file, so the importer is exercised on two
// formats MuJoCo 2.2 cannot read directly.
namespace roboflow::world::testing {

struct BoxMesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Corners offset by `origin` so that re-centring is exercised too.
inline BoxMesh MakeBox(const std::array<double, 3>& size, const std::array<double, 3>& origin) {
  BoxMesh box;
  for (int i = 0; i < 8; ++i) {
    box.vertices.push_back({origin[0] + ((i & 1) ? size[0] : 0.0), origin[1] + ((i & 2) ? size[1] : 0.0),
                            origin[2] + ((i & 4) ? size[2] : 0.0)});
  }
  // Two outward-facing triangles per face.
  box.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return box;
}

inline std::string ToPly(const BoxMesh& box) {
  std::string text = fmt::format(
      "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n"
      "element face {}\nproperty list uchar int vertex_indices\nend_header\n",
      box.vertices.size(), box.triangles.size());
  for (const auto& v : box.vertices) text += fmt::format("{} {} {}\n", v[0], v[1], v[2]);
  for (const auto& t : box.triangles) text += fmt::format("3 {} {} {}\n", t[0], t[1], t[2]);
  return text;
}

// A Collada document declaring Z_UP, so a correct import keeps z as z.
inline std::string ToDae(const BoxMesh& box) {
  std::string positions, indices;
  for (const auto& v : box.vertices) positions += fmt::format("{} {} {} ", v[0], v[1], v[2]);
  for (const auto& t : box.triangles) indices += fmt::format("{} {} {} ", t[0], t[1], t[2]);
  return fmt::format(R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="box" name="box">
      <mesh>
        <source id="box-positions">
          <float_array id="box-positions-array" count="{0}">{1}</float_array>
          <technique_common>
            <accessor source="#box-positions-array" count="{2}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="box-vertices"><input semantic="POSITION" source="#box-positions"/></vertices>
        <triangles count="{3}"><input semantic="VERTEX" source="#box-vertices" offset="0"/><p>{4}</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="box-node" name="box"><instance_geometry url="#box"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)",
                     box.vertices.size() * 3, positions, box.vertices.size(), box.triangles.size(), indices);
}

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace roboflow::world::testing
