#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

#include "roboflow/core/diagnostics.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/builders.h"

// Composition of a scenario's world (scenarios.md §1) into one MuJoCo model:
// the robot (models/pr2/pr2.xml, included through the VFS), floor, lights,
// furniture, objects, markers and observer cameras, plus an index of every
// named thing for the modules that run, perceive and check the world.
// docs/world.md explains the layout, the reserved (off-stage) objects and the
// physical constants.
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
  int joint_id = -1;            // the free joint, named like the object
  int qpos_adr = -1;            // 7 numbers: position of the bounding-box centre, quaternion (w x y z)
  int dof_adr = -1;             // 6 velocities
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

struct ComposeOptions {
  // The robot model; empty means core::ModelPath("pr2/pr2.xml").
  std::filesystem::path robot_model;
  // false: a world without the robot (physics tests of the furniture and
  // objects); the global settings of the robot model (<compiler>, <option>,
  // <size>, <visual>) are still copied so the physics is the same.
  bool include_robot = true;
};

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

struct ComposeResult {
  std::optional<ComposedWorld> world;  // set when there are no errors
  core::DiagnosticSink diagnostics;    // rule `world`, located at the scenario item
};

// Builds the world of `scenario` (with randomization already applied, see
// scenario::ApplyRandomization). Bad input (unknown surface, object too large
// for its surface or overlapping another, a marker that does not fit, a mesh
// that does not load) is a located diagnostic; nothing throws.
ComposeResult ComposeWorld(const scenario::Scenario& scenario, const ComposeOptions& options = {});

// mj_resetData plus the composed initial state: qpos = initial_qpos, ctrl =
// initial_ctrl, reserved furniture at their parking spots; then mj_forward.
// Call it on every fresh mjData of the composed model (mj_resetData alone
// gives the robot's zero pose at the origin).
void ResetToInitialState(const ComposedWorld& world, mjData* data);

// ------------------------------------------------------- run-time changes

enum class ChangeStatus {
  kOk,
  kUnknownItem,     // no such object/furniture in the world
  kUnknownSurface,  // no such surface, or it is not in the world yet
  kDoesNotFit,      // does not fit on the surface at that offset
  kOccupied,        // another object is in the way
  kNotMovable,      // a stage furniture item (welded to the world)
};

struct ChangeResult {
  ChangeStatus status = ChangeStatus::kOk;
  std::string message;  // empty when ok
  bool ok() const { return status == ChangeStatus::kOk; }
};

// Teleports an object (stage or reserved) to rest on a surface at `at` in the
// surface's frame, or with its bottom centre at an absolute position; yaw as
// in the scenario. Its velocity is zeroed. Call mj_forward afterwards. This
// is the world changing (an event), never the robot acting.
ChangeResult MoveObject(const ComposedWorld& world, mjData* data, std::string_view object,
                        const scenario::Placement& placement, double yaw);
// Carries out a scenario event's action: a `place` brings its reserved item
// on stage (objects onto their surface, furniture to its pose); a `move`
// teleports an object.
ChangeResult ApplyEventAction(const ComposedWorld& world, mjData* data, const scenario::EventAction& action);

// ------------------------------------------------------ ground truth

// Position of an object's bounding-box centre and its orientation
// (w x y z) in `data`; for tests, goal checks and reports only.
struct ObjectPose {
  std::array<double, 3> p_W{};
  std::array<double, 4> q_W{1, 0, 0, 0};
};
std::optional<ObjectPose> GetObjectPose(const ComposedWorld& world, const mjData* data,
                                        std::string_view object);
// True when the object sits at the parking lot (reserved and not yet placed).
bool IsOffStage(const ComposedWorld& world, const mjData* data, std::string_view object);

// Writes the composed model so that it loads standalone: `path` (the MJCF,
// with a keyframe "initial" holding the initial state) and every file it
// needs beside it. Throws std::runtime_error when a file
// cannot be written.
void WriteStandalone(const ComposedWorld& world, const std::filesystem::path& path);

}  // namespace roboflow::world
