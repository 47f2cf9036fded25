#pragma once

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "roboflow/core/mujoco.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/mesh.h"
#include "roboflow/world/mjcf.h"

// MJCF builders for every object and furniture type of docs/scenarios.md §1, and
// the geometric facts about them that composition needs (sizes, surfaces,
// drawers). docs/world.md describes how each type is built and why.
//
// Frames: every object body's frame is the centre of its axis-aligned
// bounding box, axes along the object's own length/width/height; every
// furniture body's frame is the centre of its footprint on the floor, x
// forward (the cabinet's drawers open along +x).
namespace roboflow::world {

// A pose in the plane: x, y in W and yaw about +z.
struct PlanarPose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

// Rotates the offset (dx, dy) by yaw and adds it to the pose's position.
std::array<double, 2> Transform(const PlanarPose& X_WF, const std::array<double, 2>& p_F);
// The quaternion (w, x, y, z) of a rotation by yaw about +z.
std::array<double, 4> YawQuat(double yaw);

// Physical constants of the built world (documented in docs/world.md).
inline constexpr double kObjectFriction = 0.8;            // sliding, objects
inline constexpr double kFurnitureFriction = 0.6;         // sliding, furniture and floor
inline constexpr double kBlockDensity = 600.0;            // kg/m^3, wood
inline constexpr double kBoxWallDensity = 400.0;          // kg/m^3, cardboard/plastic walls
inline constexpr double kCupMass = 0.02;                  // kg
inline constexpr double kBottleShellMass = 0.04;          // kg, plus its contents
inline constexpr double kMeshDensity = 500.0;             // kg/m^3, over the mesh volume
inline constexpr double kCupBottomRatio = 0.72;           // bottom radius / top radius
inline constexpr int kCupSegments = 16;                   // wall boxes around a cup
inline constexpr double kDrawerDamping = 40.0;            // N s/m
inline constexpr double kDrawerFrictionLoss = 2.0;        // N
inline constexpr double kDefaultDrawerMarkerSize = 0.05;  // m, black square
inline constexpr double kWallPiece = 1.0;                 // m, longest box of a wall
inline constexpr double kMarkerCardThickness = 0.004;     // m, a free marker's card

// ------------------------------------------------------------- objects

// What composition needs to know about an object's shape.
struct ObjectGeometry {
  std::array<double, 3> size{};  // bounding box, x y z, in the object frame
  // Open-top containers (box): the inner floor's height above the bounding
  // box's bottom, and the interior's x/y extent.
  bool container = false;
  double inner_floor = 0.0;
  std::array<double, 2> interior{};
};

// Geometry of a free object (a marker not attached to furniture is a card).
// `mesh` is required for kMesh.
ObjectGeometry DescribeObject(const scenario::Object& object, const TriangleMesh* mesh);

// Where builders put what is not a body: <asset> children and in-memory files.
struct BuildAssets {
  Element asset{"asset"};
  std::vector<core::VirtualFile> files;
  // Body pairs whose contacts must be excluded (parent welded to the world).
  std::vector<std::pair<std::string, std::string>> excludes;
};

// The free body of an object, bounding-box centre at p_W, turned by yaw
// about +z. Meshes are written to assets as binary STL ("mesh_<name>.stl"),
// marker textures as PNG ("marker_<id>.png").
Element BuildObjectBody(const scenario::Object& object, const TriangleMesh* mesh,
                        const std::array<double, 3>& p_W, double yaw, BuildAssets& assets);

// ----------------------------------------------------------- furniture

// A horizontal surface that objects can rest on.
struct SurfaceGeometry {
  std::string name;                // furniture name, or "<furniture>.<part>" for drawers
  std::string body;                // MuJoCo body the surface belongs to
  PlanarPose frame;                // the furniture's frame in W (the drawer's when closed)
  std::array<double, 2> center{};  // centre of the usable area in `frame`
  std::array<double, 2> half{};    // half extents of the usable area
  double top_z = 0.0;              // height of the surface in W
  bool enclosed = false;           // inside walls (trash can, drawer): fit strictly
};

struct DrawerGeometry {
  std::string name;         // "<cabinet>.drawer_<k>": body and slide joint
  std::string handle_site;  // "<cabinet>.drawer_<k>.handle"
  double travel = 0.0;      // slide range [0, travel], m
};

struct FurnitureGeometry {
  std::vector<SurfaceGeometry> surfaces;
  std::vector<DrawerGeometry> drawers;
};

FurnitureGeometry DescribeFurniture(const scenario::Furniture& furniture);
// Height of each drawer front of a cabinet (0 without drawers).
double DrawerFrontHeight(const scenario::Furniture& cabinet);

// A fiducial to draw on a furniture part.
struct MarkerPlacement {
  std::string name;  // geom name
  int id = 0;
  double size = 0.0;  // black square, m
};

struct FurnitureBuildOptions {
  // Markers by part, "drawer_<k>" (markers attach to drawer fronts).
  std::map<std::string, MarkerPlacement> markers;
  // A furniture item that a `place` event brings in later is a mocap body
  // (moved by setting mocap_pos/quat), parked at `pose` until then.
  bool mocap = false;
  std::array<double, 3> p_W{};  // used when mocap: body position
};

// The static body of a furniture item (welded to the world, or mocap).
Element BuildFurnitureBody(const scenario::Furniture& furniture, const FurnitureBuildOptions& options,
                           BuildAssets& assets);

// The material name of a marker texture, adding texture, material and PNG
// file to the assets once per id.
std::string MarkerMaterial(int id, BuildAssets& assets);

// An RGBA attribute value for an RGB colour.
std::string Rgba(const scenario::Rgb& color, double alpha = 1.0);

}  // namespace roboflow::world
