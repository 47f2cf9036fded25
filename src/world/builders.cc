#include "roboflow/world/builders.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "roboflow/world/marker.h"

namespace roboflow::world {
namespace {

using scenario::Furniture;
using scenario::Object;
using Vec3 = std::array<double, 3>;

// How a geom takes part in the world. Every moving body gives each geom an
// explicit mass so that decoration never adds MuJoCo's default density.
enum class Role {
  kSolid,   // collides and is drawn
  kVisual,  // drawn only (markers, decoration)
  kHidden,  // collides, not drawn (feet that steady round objects)
  kMass,    // neither: carries mass (a bottle's contents)
};

Element& AddGeom(Element& body, const char* type, Role role, double friction) {
  Element& geom = body.Add("geom");
  geom.Set("type", type);
  switch (role) {
    case Role::kSolid:
    case Role::kHidden:
      // Bit 0 is the world-and-objects bit that pr2.xml's robot geoms
      // collide with.
      geom.Set("contype", 1).Set("conaffinity", 1).Set("condim", 3);
      geom.Set("friction", {friction, 0.005, 0.0001});
      geom.Set("group", role == Role::kSolid ? 0 : 3);
      if (role == Role::kHidden) geom.Set("rgba", "0 0 0 0");
      break;
    case Role::kVisual:
      geom.Set("contype", 0).Set("conaffinity", 0).Set("group", 1);
      break;
    case Role::kMass:
      geom.Set("contype", 0).Set("conaffinity", 0).Set("group", 3).Set("rgba", "0 0 0 0");
      break;
  }
  return geom;
}

Element& AddBox(Element& body, Role role, double friction, const Vec3& half, const Vec3& pos) {
  Element& geom = AddGeom(body, "box", role, friction);
  geom.Set("size", half).Set("pos", pos);
  return geom;
}

double BoxVolume(const Vec3& half) { return 8.0 * half[0] * half[1] * half[2]; }

std::string Quat(double yaw) {
  const auto q = YawQuat(yaw);
  return FormatNumbers({q[0], q[1], q[2], q[3]});
}

// ------------------------------------------------------------ objects

double ContainerWall(const Vec3& size) {
  return std::min(0.006, 0.15 * std::min({size[0], size[1], size[2]}));
}

void BuildBlock(Element& body, const Vec3& size, const std::string& rgba, const std::string& name) {
  const Vec3 half{size[0] / 2, size[1] / 2, size[2] / 2};
  AddBox(body, Role::kSolid, kObjectFriction, half, {0, 0, 0})
      .Set("name", name)
      .Set("rgba", rgba)
      .Set("mass", kBlockDensity * BoxVolume(half));
}

// An open-top container: floor plus four walls, each its own box, so the
// inside stays hollow (a single convex geom would collide as a solid).
// `lift` raises every part (0: centred on the body frame).
void BuildOpenBox(Element& body, const Vec3& size, double wall, Role role, double friction, double density,
                  const std::string& rgba, const std::string& name, double lift = 0.0) {
  const double hx = size[0] / 2, hy = size[1] / 2, hz = size[2] / 2 - lift;
  const double wall_half_z = (size[2] - wall) / 2;
  const double wall_z = -hz + wall + wall_half_z;
  struct Part {
    const char* suffix;
    Vec3 half;
    Vec3 pos;
  };
  const Part parts[] = {
      {"floor", {hx, hy, wall / 2}, {0, 0, -hz + wall / 2}},
      {"wall_px", {wall / 2, hy, wall_half_z}, {hx - wall / 2, 0, wall_z}},
      {"wall_nx", {wall / 2, hy, wall_half_z}, {-hx + wall / 2, 0, wall_z}},
      {"wall_py", {hx - wall, wall / 2, wall_half_z}, {0, hy - wall / 2, wall_z}},
      {"wall_ny", {hx - wall, wall / 2, wall_half_z}, {0, -hy + wall / 2, wall_z}},
  };
  for (const Part& part : parts) {
    Element& geom = AddBox(body, role, friction, part.half, part.pos);
    geom.Set("name", name + "." + part.suffix).Set("rgba", rgba);
    if (density > 0) geom.Set("mass", density * BoxVolume(part.half));
  }
}

// A paper cup's rolled rim: how far it stands out from the wall's top, and
// its height (docs/world.md).
constexpr double kCupLipOverhang = 0.0035;  // m
constexpr double kCupLipHeight = 0.005;     // m

struct CupDimensions {
  double rim = 0.0;     // outer radius of the rolled lip: the cup's `radius`
  double top = 0.0;     // outer radius of the wall at the rim, under the lip
  double bottom = 0.0;  // outer radius at the bottom
  double height = 0.0;
  double wall = 0.0;
  double lip_height = 0.0;
};

CupDimensions CupOf(const scenario::CupSpec& cup) {
  const double lip_out = std::min(kCupLipOverhang, 0.1 * cup.radius);
  const double top = cup.radius - lip_out;
  return {cup.radius,
          top,
          top * kCupBottomRatio,
          cup.height,
          std::min(0.0025, 0.1 * cup.radius),
          std::min(kCupLipHeight, 0.1 * cup.height)};
}

// A tapered paper cup: kCupSegments thin boxes, each lying in a tangent plane
// of the outer cone, plus a bottom. Because the cone is hollow and tapered, a
// second cup slides into it until its outer wall meets the lower cup's inner
// wall. The cup stands on a square plate inscribed in its bottom (box on box:
// four contacts); the walls start 1 mm higher, so a resting cup makes 4
// contacts instead of two per wall segment, and the round visible bottom is a
// drawn-only disc (cylinder-on-box is a single rocking contact in 2.2).
// The rim is a rolled lip, as on a real paper cup: a ring of kCupSegments
// boxes standing kCupLipOverhang (at most 10 % of the radius) out from the
// wall's top, kCupLipHeight tall, its outer face at `radius`. Seen from
// above it makes the rim a ~5 mm band, which mostly holds the front wall and
// the inside together as one surface in a noisy depth frame (the bare 2.5 mm
// wall edge is about one head-camera pixel and broke up: perception saw the
// front wall as an object of its own in nearly every frame, and the grasp
// planner took it for an obstacle), and a top grasp below it has a ledge to
// carry the cup by. Its inner face stays outside the wall's inner face, so
// a nested cup still slides in until wall meets wall.
void BuildCup(Element& body, const scenario::CupSpec& spec, const std::string& rgba,
              const std::string& name) {
  const CupDimensions cup = CupOf(spec);
  const double lift = 0.001;  // walls above the plate's underside
  const double wall_height = cup.height - lift;
  const double bottom_at_lift = cup.bottom + (cup.top - cup.bottom) * lift / cup.height;
  const double slope = std::atan2(cup.top - bottom_at_lift, wall_height);  // wall tilt from vertical
  const double slant = std::hypot(wall_height, cup.top - bottom_at_lift);
  const int n = kCupSegments;
  // Width of each segment: the polygon closes at the rim; lower down the
  // segments overlap each other inside the wall.
  const double half_width = cup.top * std::tan(std::numbers::pi / n);
  const double mid_radius = (cup.top + bottom_at_lift) / 2;
  const double mid_z = -cup.height / 2 + lift + wall_height / 2;
  const double wall_mass = 0.65 * kCupMass / n;
  for (int i = 0; i < n; ++i) {
    const double theta = 2 * std::numbers::pi * i / n;
    const double c = std::cos(theta), s = std::sin(theta);
    // Outward normal of the cone and tangent direction at this segment.
    const Vec3 normal{std::cos(slope) * c, std::cos(slope) * s, -std::sin(slope)};
    const Vec3 tangent{-s, c, 0};
    const double radial = mid_radius - cup.wall / 2 * std::cos(slope);
    const double z = mid_z + cup.wall / 2 * std::sin(slope);
    Element& geom = AddGeom(body, "box", Role::kSolid, kObjectFriction);
    geom.Set("name", fmt::format("{}.wall_{}", name, i))
        .Set("size", Vec3{cup.wall / 2, half_width, slant / 2})
        .Set("pos", Vec3{radial * c, radial * s, z})
        .Set("xyaxes", {normal[0], normal[1], normal[2], tangent[0], tangent[1], tangent[2]})
        .Set("rgba", rgba)
        .Set("mass", wall_mass);
  }
  // The lip: from the wall's mid-thickness at the rim out to the rim radius.
  const double lip_inner = cup.top - cup.wall / 2;
  const double lip_half_width = cup.rim * std::tan(std::numbers::pi / n);
  for (int i = 0; i < n; ++i) {
    const double theta = 2 * std::numbers::pi * i / n;
    const double c = std::cos(theta), s = std::sin(theta);
    const double radial = (lip_inner + cup.rim) / 2;
    AddGeom(body, "box", Role::kSolid, kObjectFriction)
        .Set("name", fmt::format("{}.lip_{}", name, i))
        .Set("size", Vec3{(cup.rim - lip_inner) / 2, lip_half_width, cup.lip_height / 2})
        .Set("pos", Vec3{radial * c, radial * s, cup.height / 2 - cup.lip_height / 2})
        .Set("xyaxes", {c, s, 0, -s, c, 0})
        .Set("rgba", rgba)
        .Set("mass", 0.10 * kCupMass / n);
  }
  const double inner = cup.bottom - cup.wall;
  const double plate = inner / std::sqrt(2.0);
  AddBox(body, Role::kHidden, kObjectFriction, {plate, plate, cup.wall / 2},
         {0, 0, -cup.height / 2 + cup.wall / 2})
      .Set("name", name + ".bottom")
      .Set("mass", 0.25 * kCupMass);
  AddGeom(body, "cylinder", Role::kVisual, 0)
      .Set("name", name + ".bottom_disc")
      .Set("size", {inner, cup.wall / 2})
      .Set("pos", {0, 0, -cup.height / 2 + cup.wall / 2})
      .Set("rgba", rgba)
      .Set("mass", 0.0);
}

// A bottle: body, shoulder and neck cylinders, half full of water. Its
// contents are a mass-only geom in the lower 40 %, which puts the centre of
// mass low as in a real half-full bottle. Hidden feet carry it on a table:
// in MuJoCo 2.2 cylinder-on-box contact is a single point from the general
// convex collider, which rocks; two square plates turned 45 degrees to each
// other stand on an octagon (8 box-box contacts) nearly as wide as the base.
void BuildBottle(Element& body, const scenario::BottleSpec& spec, const std::string& rgba,
                 const std::string& name) {
  const double r = spec.radius, h = spec.height;
  const double bottom = -h / 2;
  const double foot = 0.68 * r;
  for (int i = 0; i < 2; ++i) {
    const double angle = i * std::numbers::pi / 4;
    AddBox(body, Role::kHidden, kObjectFriction, {foot, foot, 0.002}, {0, 0, bottom + 0.002})
        .Set("name", fmt::format("{}.foot_{}", name, i))
        .Set("quat", Quat(angle))
        .Set("mass", 0.05 * kBottleShellMass);
  }
  struct Part {
    const char* suffix;
    double radius;
    double from;  // fraction of the height
    double to;
    double mass_share;
  };
  const double neck_radius = std::min(r, std::max(0.38 * r, 0.01));
  const Part parts[] = {{"body", r, 0.0, 0.70, 0.6},
                        {"shoulder", std::max(0.7 * r, neck_radius), 0.70, 0.80, 0.15},
                        {"neck", neck_radius, 0.80, 1.0, 0.15}};
  for (const Part& part : parts) {
    // The body cylinder starts 1 mm up so only the foot touches the support.
    const double from = part.from == 0.0 ? 0.001 : part.from * h;
    const double to = part.to * h;
    AddGeom(body, "cylinder", Role::kSolid, kObjectFriction)
        .Set("name", name + "." + part.suffix)
        .Set("size", {part.radius, (to - from) / 2})
        .Set("pos", {0, 0, bottom + (from + to) / 2})
        .Set("rgba", rgba)
        .Set("mass", part.mass_share * kBottleShellMass);
  }
  const double liquid_radius = 0.9 * r, liquid_height = 0.4 * h;
  const double liquid_mass = 1000.0 * std::numbers::pi * liquid_radius * liquid_radius * liquid_height;
  AddGeom(body, "cylinder", Role::kMass, 0)
      .Set("name", name + ".contents")
      .Set("size", {liquid_radius, liquid_height / 2})
      .Set("pos", {0, 0, bottom + 0.002 + liquid_height / 2})
      .Set("mass", liquid_mass);
}

// Up to four points of the mesh's flat bottom (vertices within 1 mm of its
// lowest point), extreme along the four diagonals; none when the bottom is
// not flat (fewer than three distinct points).
std::vector<std::array<double, 2>> BottomSupport(const TriangleMesh& mesh) {
  double low = std::numeric_limits<double>::infinity();
  for (const auto& v : mesh.vertices) low = std::min(low, static_cast<double>(v[2]));
  std::vector<std::array<double, 2>> points;
  for (const auto& [sx, sy] : {std::pair{1.0, 1.0}, {1.0, -1.0}, {-1.0, 1.0}, {-1.0, -1.0}}) {
    double best = -std::numeric_limits<double>::infinity();
    std::array<double, 2> chosen{};
    for (const auto& v : mesh.vertices) {
      if (v[2] > low + 0.001) continue;
      const double score = sx * v[0] + sy * v[1];
      if (score > best) {
        best = score;
        chosen = {v[0], v[1]};
      }
    }
    const bool distinct = std::none_of(points.begin(), points.end(), [&](const auto& p) {
      return std::hypot(p[0] - chosen[0], p[1] - chosen[1]) < 0.005;
    });
    if (distinct) points.push_back(chosen);
  }
  if (points.size() < 3) points.clear();
  return points;
}

void BuildMesh(Element& body, const TriangleMesh& mesh, const std::string& rgba, const std::string& name,
               BuildAssets& assets) {
  const std::string file = "mesh_" + name + ".stl";
  assets.asset.Add("mesh").Set("name", name + ".mesh").Set("file", file);
  assets.files.push_back({file, mesh.ToBinaryStl()});
  // MuJoCo collides a mesh as its convex hull; density gives mass and
  // inertia from the mesh's own volume.
  AddGeom(body, "mesh", Role::kSolid, kObjectFriction)
      .Set("name", name)
      .Set("mesh", name + ".mesh")
      .Set("rgba", rgba)
      .Set("density", kMeshDensity);
  // A convex hull on a box is one contact point in 2.2 (the general convex
  // collider), on which a resting mesh sinks and spins; small hidden spheres
  // under the corners of a flat bottom stand it on several exact contacts.
  const double radius = 0.0015;
  int index = 0;
  for (const auto& point : BottomSupport(mesh)) {
    AddGeom(body, "sphere", Role::kHidden, kObjectFriction)
        .Set("name", fmt::format("{}.foot_{}", name, index++))
        .Set("size", radius)
        .Set("pos", {point[0], point[1], -mesh.size[2] / 2 + radius})
        .Set("mass", 0.0);
  }
}

// A free marker (placed on a surface, not attached): a thin white card with
// the fiducial on top; the drawn marker geom carries the object's name.
void BuildMarkerCard(Element& body, const scenario::MarkerSpec& marker, const std::string& name,
                     BuildAssets& assets) {
  const double half = MarkerTextureSide(marker.size) / 2;
  AddBox(body, Role::kSolid, kObjectFriction, {half, half, kMarkerCardThickness / 2}, {0, 0, 0})
      .Set("name", name + ".card")
      .Set("rgba", "1 1 1 1")
      .Set("mass", 0.01);
  AddGeom(body, "box", Role::kVisual, 0)
      .Set("name", name)
      .Set("size", {half, half, 0.0005})
      .Set("pos", {0.0, 0.0, kMarkerCardThickness / 2})
      .Set("material", MarkerMaterial(marker.id, assets))
      .Set("mass", 0.0);
}

// ---------------------------------------------------------- furniture

struct CabinetLayout {
  double panel = 0.018;  // carcass board thickness
  double plinth = 0.0;   // height of the closed base under the interior
  double front_height = 0.0;
  double drawer_wall = 0.01;
  double depth = 0.0;  // drawer box depth behind the front panel
  double width = 0.0;  // drawer box outer width
  double travel = 0.0;
};

CabinetLayout LayoutCabinet(const Furniture& cabinet, int drawers) {
  CabinetLayout layout;
  const auto& size = cabinet.size;
  layout.plinth = std::min(0.06, 0.1 * size[2]);
  const double interior = size[2] - layout.plinth - layout.panel;
  layout.front_height = drawers > 0 ? std::min(0.22, interior / drawers) : 0.0;
  layout.depth = size[0] - 2 * layout.panel - 0.01;
  layout.width = size[1] - 2 * layout.panel - 0.008;
  layout.travel = std::max(0.0, std::min(0.6 * size[0], layout.depth - 0.05));
  return layout;
}

int DrawerCount(const Furniture& furniture) {
  if (const auto* cabinet = std::get_if<scenario::CabinetSpec>(&furniture.spec)) return cabinet->drawers;
  return 0;
}

// Height of drawer k's front centre above the floor (k from 1, top first).
double DrawerCenterZ(const Furniture& cabinet, const CabinetLayout& layout, int k) {
  const double top = cabinet.size[2] - layout.panel - (k - 1) * layout.front_height;
  return top - layout.front_height / 2;
}

// The thin box that carries a marker texture. `xyaxes` orients the geom so
// its +z is the face normal and the texture reads upright (MuJoCo maps a 2D
// texture onto a box's +z face with image right = +x, image up = +y).
void AddMarkerGeom(Element& body, const MarkerPlacement& marker, const Vec3& p_center,
                   const std::array<double, 6>& xyaxes, BuildAssets& assets) {
  const double half_side = MarkerTextureSide(marker.size) / 2;
  const double half_thickness = 0.0005;
  AddGeom(body, "box", Role::kVisual, 0)
      .Set("name", marker.name)
      .Set("size", {half_side, half_side, half_thickness})
      .Set("pos", p_center)
      .Set("xyaxes", xyaxes)
      .Set("material", MarkerMaterial(marker.id, assets))
      .Set("mass", 0.0);
}

void BuildTable(Element& body, const Furniture& table, const std::string& rgba) {
  const auto& [length, width, height] = table.size;
  const double top = std::min(0.03, 0.25 * height);
  const double leg = std::min(0.05, 0.15 * std::min(length, width));
  AddBox(body, Role::kSolid, kFurnitureFriction, {length / 2, width / 2, top / 2}, {0, 0, height - top / 2})
      .Set("name", table.name + ".top")
      .Set("rgba", rgba);
  int index = 0;
  for (double sx : {1.0, -1.0}) {
    for (double sy : {1.0, -1.0}) {
      AddBox(body, Role::kSolid, kFurnitureFriction, {leg / 2, leg / 2, (height - top) / 2},
             {sx * (length / 2 - leg), sy * (width / 2 - leg), (height - top) / 2})
          .Set("name", fmt::format("{}.leg_{}", table.name, ++index))
          .Set("rgba", rgba);
    }
  }
}

void BuildDrawer(Element& carcass, const Furniture& cabinet, const CabinetLayout& layout, int k,
                 const std::string& rgba, const FurnitureBuildOptions& options, BuildAssets& assets) {
  const std::string name = fmt::format("{}.drawer_{}", cabinet.name, k);
  const double t = layout.panel, hf = layout.front_height, td = layout.drawer_wall;
  Element& drawer = carcass.Add("body");
  drawer.Set("name", name).Set("pos", Vec3{cabinet.size[0] / 2, 0, DrawerCenterZ(cabinet, layout, k)});
  drawer.Add("joint")
      .Set("name", name)
      .Set("type", "slide")
      .Set("axis", "1 0 0")
      .Set("limited", "true")
      .Set("range", {0.0, layout.travel})
      .Set("damping", kDrawerDamping)
      .Set("frictionloss", kDrawerFrictionLoss)
      .Set("armature", 0.05);
  // The carcass is welded to the world, where MuJoCo's parent-child contact
  // filter does not apply: exclude drawer-carcass contacts explicitly.
  assets.excludes.emplace_back(cabinet.name, name);

  const double front_half_w = cabinet.size[1] / 2 - t - 0.002;
  AddBox(drawer, Role::kSolid, kFurnitureFriction, {t / 2, front_half_w, hf / 2 - 0.002}, {-t / 2, 0, 0})
      .Set("name", name + ".front")
      .Set("rgba", rgba)
      .Set("mass", 0.6);
  // The drawer box behind the front.
  const double dd = layout.depth, wd = layout.width, hb = hf - 0.04;
  const double zb = -hf / 2 + 0.01;
  const double box_x = -t - dd / 2;
  struct Part {
    const char* suffix;
    Vec3 half;
    Vec3 pos;
  };
  const Part parts[] = {
      {"floor", {dd / 2, wd / 2, td / 2}, {box_x, 0, zb + td / 2}},
      {"side_py", {dd / 2, td / 2, hb / 2}, {box_x, wd / 2 - td / 2, zb + hb / 2}},
      {"side_ny", {dd / 2, td / 2, hb / 2}, {box_x, -wd / 2 + td / 2, zb + hb / 2}},
      {"back", {td / 2, wd / 2 - td, hb / 2}, {-t - dd + td / 2, 0, zb + hb / 2}},
  };
  for (const Part& part : parts) {
    AddBox(drawer, Role::kSolid, kFurnitureFriction, part.half, part.pos)
        .Set("name", name + "." + part.suffix)
        .Set("rgba", rgba)
        .Set("mass", 0.225);
  }
  // Handle: a horizontal bar on two posts, 3.5 cm proud of the front, that a
  // parallel gripper closing vertically can hold; a capsule, because
  // capsule-box contacts are exact in MuJoCo 2.2 (box-box has a known bug).
  const double bar_half = std::min(0.06, 0.3 * front_half_w * 2);
  const double standoff = 0.035, bar_radius = 0.008;
  const double zh = -0.2 * hf;
  AddGeom(drawer, "capsule", Role::kSolid, kFurnitureFriction)
      .Set("name", name + ".handle")
      .Set("fromto", {standoff, -bar_half, zh, standoff, bar_half, zh})
      .Set("size", bar_radius)
      .Set("rgba", "0.25 0.25 0.27 1")
      .Set("mass", 0.06);
  for (double side : {1.0, -1.0}) {
    AddBox(drawer, Role::kSolid, kFurnitureFriction, {standoff / 2, 0.005, 0.005},
           {standoff / 2, side * (bar_half - 0.005), zh})
        .Set("rgba", "0.25 0.25 0.27 1")
        .Set("mass", 0.02);
  }
  drawer.Add("site")
      .Set("name", name + ".handle")
      .Set("pos", Vec3{standoff, 0, zh})
      .Set("size", 0.01)
      .Set("group", 4);
  // The fiducial above the handle, on the front face, reading upright for a
  // viewer in front of the cabinet (image right = +y, image up = +z).
  if (auto it = options.markers.find(fmt::format("drawer_{}", k)); it != options.markers.end()) {
    AddMarkerGeom(drawer, it->second, {0.0005, 0, 0.22 * hf}, {0.0, 1.0, 0.0, 0.0, 0.0, 1.0}, assets);
  }
}

void BuildCabinet(Element& body, const Furniture& cabinet, const std::string& rgba,
                  const FurnitureBuildOptions& options, BuildAssets& assets) {
  const int drawers = DrawerCount(cabinet);
  const CabinetLayout layout = LayoutCabinet(cabinet, drawers);
  const auto& [depth, width, height] = cabinet.size;
  const double t = layout.panel, p = layout.plinth;
  const double inner_half_w = width / 2 - t;
  const double back_half_z = (height - p - t) / 2;
  struct Part {
    const char* suffix;
    Vec3 half;
    Vec3 pos;
  };
  std::vector<Part> parts = {
      {"side_py", {depth / 2, t / 2, height / 2}, {0, width / 2 - t / 2, height / 2}},
      {"side_ny", {depth / 2, t / 2, height / 2}, {0, -width / 2 + t / 2, height / 2}},
      {"top", {depth / 2, inner_half_w, t / 2}, {0, 0, height - t / 2}},
      {"plinth", {depth / 2, inner_half_w, p / 2}, {0, 0, p / 2}},
      {"back", {t / 2, inner_half_w, back_half_z}, {-depth / 2 + t / 2, 0, p + back_half_z}},
  };
  // The front below the drawers (all of it for a cabinet without drawers).
  const double drawers_bottom = height - t - drawers * layout.front_height;
  if (drawers_bottom - p > 0.001) {
    const double half_z = (drawers_bottom - p) / 2;
    parts.push_back({"front", {t / 2, inner_half_w, half_z}, {depth / 2 - t / 2, 0, p + half_z}});
  }
  for (const Part& part : parts) {
    AddBox(body, Role::kSolid, kFurnitureFriction, part.half, part.pos)
        .Set("name", cabinet.name + "." + part.suffix)
        .Set("rgba", rgba);
  }
  for (int k = 1; k <= drawers; ++k) BuildDrawer(body, cabinet, layout, k, rgba, options, assets);
}

// An open-top bin standing on the floor (the body frame is on the floor).
void BuildTrashCan(Element& body, const Furniture& can, const std::string& rgba) {
  BuildOpenBox(body, can.size, 0.01, Role::kSolid, kFurnitureFriction, 0.0, rgba, can.name, can.size[2] / 2);
}

// An attribute this file wrote with FormatNumber (shortest exact text; not
// through the locale, as std::stod would).
double ParseNumber(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    throw std::logic_error("not a number attribute: '" + text + "'");
  }
  return value;
}

// Scales every part's mass so that the object weighs `mass` kg in all: the
// parts keep their shares, so the centre of mass and the way it stands stay
// the type's. A mesh's mass comes from its volume and a density: the mesh
// geom takes the whole mass (its feet weigh nothing).
void SetMass(Element& body, const Object& object, double mass) {
  double total = 0.0;
  Element* density_geom = nullptr;
  for (Element& child : body.children()) {
    if (child.tag() != "geom") continue;
    if (const std::string* value = child.Get("mass")) {
      total += ParseNumber(*value);
    } else if (child.Get("density") != nullptr) {
      density_geom = &child;
    }
  }
  if (density_geom != nullptr) {
    if (total > 0.0) throw std::logic_error("SetMass: '" + object.name + "' mixes masses and densities");
    density_geom->Set("mass", mass);  // MuJoCo's `mass` overrides `density`
    return;
  }
  if (!(total > 0.0)) throw std::logic_error("SetMass: '" + object.name + "' has no massive part");
  const double scale = mass / total;
  for (Element& child : body.children()) {
    if (child.tag() != "geom") continue;
    if (const std::string* value = child.Get("mass")) child.Set("mass", ParseNumber(*value) * scale);
  }
}

// A solid object of another material: a block's one geom, a mesh's volume.
void SetDensity(Element& body, const Object& object, double density) {
  if (const auto* block = std::get_if<scenario::BlockSpec>(&object.spec)) {
    for (Element& child : body.children()) {
      if (child.tag() == "geom" && child.Get("mass") != nullptr) {
        child.Set("mass", density * block->size[0] * block->size[1] * block->size[2]);
      }
    }
    return;
  }
  if (!std::holds_alternative<scenario::MeshSpec>(object.spec)) {
    throw std::logic_error("SetDensity: '" + object.name + "' is not a solid object");
  }
  for (Element& child : body.children()) {
    if (child.tag() == "geom" && child.Get("density") != nullptr) child.Set("density", density);
  }
}

}  // namespace

std::array<double, 2> Transform(const PlanarPose& X_WF, const std::array<double, 2>& p_F) {
  const double c = std::cos(X_WF.yaw), s = std::sin(X_WF.yaw);
  return {X_WF.x + c * p_F[0] - s * p_F[1], X_WF.y + s * p_F[0] + c * p_F[1]};
}

std::array<double, 4> YawQuat(double yaw) { return {std::cos(yaw / 2), 0.0, 0.0, std::sin(yaw / 2)}; }

std::string Rgba(const scenario::Rgb& color, double alpha) {
  return FormatNumbers({color[0], color[1], color[2], alpha});
}

ObjectGeometry DescribeObject(const Object& object, const TriangleMesh* mesh) {
  ObjectGeometry geometry;
  std::visit(
      [&](const auto& spec) {
        using T = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<T, scenario::BlockSpec>) {
          geometry.size = spec.size;
        } else if constexpr (std::is_same_v<T, scenario::BoxSpec>) {
          geometry.size = spec.size;
          const double wall = ContainerWall(spec.size);
          geometry.container = true;
          geometry.inner_floor = wall;
          geometry.interior = {spec.size[0] - 2 * wall, spec.size[1] - 2 * wall};
        } else if constexpr (std::is_same_v<T, scenario::CupSpec>) {
          geometry.size = {2 * spec.radius, 2 * spec.radius, spec.height};
        } else if constexpr (std::is_same_v<T, scenario::BottleSpec>) {
          geometry.size = {2 * spec.radius, 2 * spec.radius, spec.height};
        } else if constexpr (std::is_same_v<T, scenario::MeshSpec>) {
          if (mesh == nullptr) throw std::invalid_argument("DescribeObject: a mesh object needs its mesh");
          geometry.size = mesh->size;
        } else {
          const double side = MarkerTextureSide(spec.size);
          geometry.size = {side, side, kMarkerCardThickness};
        }
      },
      object.spec);
  return geometry;
}

Element BuildObjectBody(const Object& object, const TriangleMesh* mesh, const std::array<double, 3>& p_W,
                        double yaw, BuildAssets& assets) {
  Element body("body");
  body.Set("name", object.name).Set("pos", p_W).Set("quat", Quat(yaw));
  // A fixed object is a mocap body: the solver never moves it (contacts and
  // gravity act on it as on the world), an event still can (mocap_pos/quat).
  if (object.fixed) {
    body.Set("mocap", "true");
  } else {
    body.Add("freejoint").Set("name", object.name);
  }
  const std::string rgba = Rgba(object.color);
  std::visit(
      [&](const auto& spec) {
        using T = std::decay_t<decltype(spec)>;
        if constexpr (std::is_same_v<T, scenario::BlockSpec>) {
          BuildBlock(body, spec.size, rgba, object.name);
        } else if constexpr (std::is_same_v<T, scenario::BoxSpec>) {
          BuildOpenBox(body, spec.size, ContainerWall(spec.size), Role::kSolid, kObjectFriction,
                       kBoxWallDensity, rgba, object.name);
        } else if constexpr (std::is_same_v<T, scenario::CupSpec>) {
          BuildCup(body, spec, rgba, object.name);
        } else if constexpr (std::is_same_v<T, scenario::BottleSpec>) {
          BuildBottle(body, spec, rgba, object.name);
        } else if constexpr (std::is_same_v<T, scenario::MeshSpec>) {
          if (mesh == nullptr) throw std::invalid_argument("BuildObjectBody: a mesh object needs its mesh");
          BuildMesh(body, *mesh, rgba, object.name, assets);
        } else {
          BuildMarkerCard(body, spec, object.name, assets);
        }
      },
      object.spec);
  if (object.density) SetDensity(body, object, *object.density);
  if (object.mass) SetMass(body, object, *object.mass);
  return body;
}

FurnitureGeometry DescribeFurniture(const Furniture& furniture) {
  FurnitureGeometry geometry;
  const PlanarPose frame{furniture.pos[0], furniture.pos[1], furniture.yaw};
  const auto& size = furniture.size;
  switch (furniture.type()) {
    case scenario::FurnitureType::kTable:
    case scenario::FurnitureType::kObstacle:
      geometry.surfaces.push_back(
          {furniture.name, furniture.name, frame, {0, 0}, {size[0] / 2, size[1] / 2}, size[2], false});
      break;
    case scenario::FurnitureType::kCabinet: {
      geometry.surfaces.push_back(
          {furniture.name, furniture.name, frame, {0, 0}, {size[0] / 2, size[1] / 2}, size[2], false});
      const int drawers = DrawerCount(furniture);
      const CabinetLayout layout = LayoutCabinet(furniture, drawers);
      for (int k = 1; k <= drawers; ++k) {
        const std::string name = fmt::format("{}.drawer_{}", furniture.name, k);
        const double floor_top =
            DrawerCenterZ(furniture, layout, k) - layout.front_height / 2 + 0.01 + layout.drawer_wall;
        const double center_x = size[0] / 2 - layout.panel - layout.depth / 2;
        geometry.surfaces.push_back(
            {name,
             name,
             frame,
             {center_x, 0},
             {layout.depth / 2 - layout.drawer_wall, layout.width / 2 - layout.drawer_wall},
             floor_top,
             true});
        geometry.drawers.push_back({name, name + ".handle", layout.travel});
      }
      break;
    }
    case scenario::FurnitureType::kTrashCan:
      geometry.surfaces.push_back({furniture.name,
                                   furniture.name,
                                   frame,
                                   {0, 0},
                                   {size[0] / 2 - 0.01, size[1] / 2 - 0.01},
                                   0.01,
                                   true});
      break;
    case scenario::FurnitureType::kWall:
      break;
  }
  return geometry;
}

double DrawerFrontHeight(const Furniture& cabinet) {
  return LayoutCabinet(cabinet, DrawerCount(cabinet)).front_height;
}

std::string MarkerMaterial(int id, BuildAssets& assets) {
  const std::string name = fmt::format("marker_{}", id);
  for (const Element& child : assets.asset.children()) {
    if (const std::string* existing = child.Get("name"); existing && *existing == name) return name;
  }
  const std::string file = name + ".png";
  assets.files.push_back({file, EncodePng(MarkerImage(id))});
  assets.asset.Add("texture").Set("name", name).Set("type", "2d").Set("file", file);
  // Matte: a specular highlight would wash out cells and break decoding.
  assets.asset.Add("material")
      .Set("name", name)
      .Set("texture", name)
      .Set("specular", 0.0)
      .Set("shininess", 0.0)
      .Set("reflectance", 0.0);
  return name;
}

Element BuildFurnitureBody(const Furniture& furniture, const FurnitureBuildOptions& options,
                           BuildAssets& assets) {
  Element body("body");
  body.Set("name", furniture.name);
  if (options.mocap) {
    body.Set("mocap", "true").Set("pos", options.p_W);
  } else {
    body.Set("pos", Vec3{furniture.pos[0], furniture.pos[1], 0});
  }
  body.Set("quat", Quat(furniture.yaw));
  const std::string rgba = Rgba(furniture.color);
  const auto& size = furniture.size;
  switch (furniture.type()) {
    case scenario::FurnitureType::kTable:
      BuildTable(body, furniture, rgba);
      break;
    case scenario::FurnitureType::kCabinet:
      BuildCabinet(body, furniture, rgba, options, assets);
      break;
    case scenario::FurnitureType::kTrashCan:
      BuildTrashCan(body, furniture, rgba);
      break;
    case scenario::FurnitureType::kObstacle:
      AddBox(body, Role::kSolid, kFurnitureFriction, {size[0] / 2, size[1] / 2, size[2] / 2},
             {0, 0, size[2] / 2})
          .Set("name", furniture.name)
          .Set("rgba", rgba);
      break;
    case scenario::FurnitureType::kWall: {
      // Lengthened by the thickness so that two walls meeting at a corner
      // close it (static geoms never collide with each other). Cut into
      // pieces of at most kWallPiece: MuJoCo's midphase tests bounding
      // spheres, and one 8 m box would have a 4 m sphere that takes in the
      // whole robot, so every step would run box tests against every robot
      // geom near any wall.
      const double length = size[0] + size[1];
      const int pieces = std::max(1, static_cast<int>(std::ceil(length / kWallPiece)));
      const double piece = length / pieces;
      for (int i = 0; i < pieces; ++i) {
        Element& geom = AddBox(body, Role::kSolid, kFurnitureFriction, {piece / 2, size[1] / 2, size[2] / 2},
                               {-length / 2 + piece * (i + 0.5), 0, size[2] / 2});
        geom.Set("name", pieces == 1 ? furniture.name : fmt::format("{}.{}", furniture.name, i + 1))
            .Set("rgba", rgba);
      }
      break;
    }
  }
  return body;
}

}  // namespace roboflow::world
