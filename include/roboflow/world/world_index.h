#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roboflow/core/mujoco.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/builders.h"

// A composed world and the index of every named thing in it (furniture,
// surfaces, objects, drawers, markers, locations, cameras) with its MuJoCo
// ids: what the modules that run, perceive and check the world look up.
// ComposeWorld (compose.h) builds it; docs/world.md lists the entries.
namespace roboflow::world {

// Where reserved objects wait for their `place` event: a row on the floor
// (a plane, infinite for collisions) far outside any scene, one spot every
// kParkingSpacing metres along +x, so they neither touch each other nor show
// up in cameras or the laser. Reserved furniture are mocap bodies parked on
// a second row at y = kParkingY + kParkingSpacing * 4.
inline constexpr double kParkingX = 100.0;
inline constexpr double kParkingY = 100.0;
inline constexpr double kParkingSpacing = 2.0;

struct ObjectEntry {
  std::string name;
  scenario::ObjectType type = scenario::ObjectType::kBlock;
  ObjectGeometry geometry;
  int body_id = -1;
  int joint_id = -1;            // the free joint, named like the object (-1 when fixed)
  int qpos_adr = -1;            // 7 numbers: position of the bounding-box centre, quaternion (w x y z)
  int dof_adr = -1;             // 6 velocities
  bool fixed = false;           // a mocap body instead: its pose is mocap_pos/quat, the solver never moves it
  int mocap_id = -1;            // fixed objects only
  bool reserved = false;        // waits off-stage for a `place` event
  std::array<double, 3> p_W{};  // initial bounding-box centre (the parking spot if reserved)
  double yaw = 0.0;             // initial yaw about +z
  std::string support;          // the surface or container it starts on ("" if none)
  scenario::Rgb color{};        // as drawn
};

struct FurnitureEntry {
  std::string name;
  scenario::FurnitureType type = scenario::FurnitureType::kTable;
  int body_id = -1;
  PlanarPose pose;  // where it stands (for reserved items: where the event puts it)
  std::array<double, 3> size{};
  bool reserved = false;
  int mocap_id = -1;  // reserved furniture only
  scenario::Rgb color{};
};

struct SurfaceEntry {
  SurfaceGeometry geometry;
  std::string furniture;  // the furniture item it belongs to
  int body_id = -1;
  bool reserved = false;  // belongs to reserved furniture (not there yet)
};

struct DrawerEntry {
  std::string name;  // "<cabinet>.drawer_<k>"
  std::string furniture;
  std::string part;  // "drawer_<k>"
  int body_id = -1;
  int joint_id = -1;
  int qpos_adr = -1;  // opening in metres, 0 = closed
  int dof_adr = -1;
  int handle_site_id = -1;
  double travel = 0.0;
  int marker_id = -1;  // ArUco id on its front, -1 when none
};

struct MarkerEntry {
  std::string name;         // the marker object's name, or "<drawer>.marker" for a default drawer marker
  int id = 0;               // ArUco DICT_4X4_50 id
  double size = 0.0;        // black square's side, m
  std::string attached_to;  // "<furniture>.<part>" (a drawer front); "" for a free marker card
  int geom_id = -1;
  int body_id = -1;
};

struct LocationEntry {
  std::string name;
  PlanarPose pose;
};

struct CameraEntry {
  std::string name;
  int camera_id = -1;
  std::array<double, 3> pos{};
  std::array<double, 3> lookat{};
};

// The scenario's initial robot state, in the joints of pr2.xml.
struct RobotInitialState {
  std::array<double, 3> base{};  // base_x, base_y, base_yaw
  double torso = 0.0;
  double head_pan = 0.0;
  double head_tilt = 0.0;
  scenario::ArmJoints left{};
  scenario::ArmJoints right{};
  double gripper_gap = 0.0;  // m, both grippers (open for untucked arms, closed when tucked)
};

// Every named thing of the composed world, with its MuJoCo ids.
struct WorldIndex {
  std::vector<FurnitureEntry> furniture;
  std::vector<SurfaceEntry> surfaces;
  std::vector<ObjectEntry> objects;  // stage objects first, then reserved ones
  std::vector<DrawerEntry> drawers;
  std::vector<MarkerEntry> markers;
  std::vector<LocationEntry> locations;
  std::vector<CameraEntry> cameras;  // observer cameras (the head camera is the robot's)

  const FurnitureEntry* FindFurniture(std::string_view name) const;
  // A furniture name or "<furniture>.<part>".
  const SurfaceEntry* FindSurface(std::string_view name) const;
  const ObjectEntry* FindObject(std::string_view name) const;
  const DrawerEntry* FindDrawer(std::string_view name) const;
  const MarkerEntry* FindMarker(std::string_view name) const;
  const LocationEntry* FindLocation(std::string_view name) const;
  const CameraEntry* FindCamera(std::string_view name) const;
};

// Entries of a compiled world. The composer names every body, joint, site,
// geom and camera after the scenario item it stands for, so each entry's
// MuJoCo ids are looked up by those names (-1 where there is none).
FurnitureEntry IndexFurniture(const mjModel* m, const scenario::Furniture& furniture, bool reserved);
SurfaceEntry IndexSurface(const mjModel* m, const SurfaceGeometry& surface, const std::string& furniture,
                          bool reserved);
DrawerEntry IndexDrawer(const mjModel* m, const DrawerGeometry& drawer, const std::string& furniture,
                        int marker_id);
// Without the initial pose, support and reserved flag, which only the
// composer knows.
ObjectEntry IndexObject(const mjModel* m, const scenario::Object& object, const ObjectGeometry& geometry);
// `marker` with its geom and body ids.
MarkerEntry IndexMarker(const mjModel* m, MarkerEntry marker);
CameraEntry IndexCamera(const mjModel* m, const scenario::Camera& camera);

// A scenario's world compiled into one MuJoCo model, with what it is made
// of and where everything in it is.
struct ComposedWorld {
  std::string name;                      // the scenario's name
  std::string mjcf;                      // the main model file, "world.xml"
  std::vector<core::VirtualFile> files;  // everything it needs: pr2.xml, textures, meshes
  core::ModelPtr model;                  // compiled (qpos0 is the model's zero pose, not the scenario's)
  WorldIndex index;
  std::optional<RobotInitialState> robot;  // absent without the robot
  std::vector<double> initial_qpos;        // nq values: the scenario's initial state
  std::vector<double> initial_ctrl;        // nu values holding the robot's initial pose
  int robot_body_count = 0;                // bodies 1..robot_body_count belong to the robot
};

}  // namespace roboflow::world
