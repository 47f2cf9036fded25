#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "roboflow/core/diagnostics.h"
#include "roboflow/core/pr2.h"

// The typed model of a *.scenario.yaml file (docs/scenarios.md §1).
// Every field has its default filled in after loading, so a scenario written
// back out (ToYaml / ToJson) records exactly what ran. Each item keeps the
// SourceLocation of its mapping in the file so later stages (world
// composition, runs) can report located errors too.
//
// Frames: positions are metres in the world (map) frame W, z up; angles are
// radians; yaw is about +z.
namespace roboflow::scenario {

using core::SourceLocation;

// Red, green, blue in 0..1.
using Rgb = std::array<double, 3>;

// ---------------------------------------------------------------- robot

enum class ArmPreset { kTucked, kUntucked };

// Joint positions in the PR2 order (core/pr2.h).
using core::pr2::ArmJoints;

struct ExplicitArms {
  ArmJoints left{};
  ArmJoints right{};
};

using ArmsSetting = std::variant<ArmPreset, ExplicitArms>;

struct Robot {
  std::array<double, 3> base{0.0, 0.0, 0.0};  // x, y, yaw of base_footprint in W
  double torso = 0.0;                         // torso lift, m, 0..0.33
  ArmsSetting arms = ArmPreset::kTucked;
  double head_pan = 0.0;   // rad, ±3.007
  double head_tilt = 0.0;  // rad, -0.471..1.396, positive looks down
  SourceLocation location;
};

// The joint positions an ArmsSetting stands for (presets from the PR2
// tuck_arms action), left then right.
std::array<ArmJoints, 2> ArmJointPositions(const ArmsSetting& arms);

// ------------------------------------------------------------ furniture

enum class FurnitureType { kTable, kCabinet, kTrashCan, kObstacle, kWall };

struct TableSpec {};
struct CabinetSpec {
  int drawers = 0;  // drawer_1 (top) .. drawer_N, stacked in the front face
  // How far each drawer is open at the start (m, 0 = closed), drawer_1
  // first: `drawers: {drawer_1: 0.15, drawer_2: 0}`. Empty for `drawers: N`
  // (all closed).
  std::vector<double> openings;
};
struct TrashCanSpec {};
struct ObstacleSpec {};
// A wall is written as a segment; the common pose/size fields of Furniture
// are derived from it (centre of the segment, its direction, length x
// thickness x height) so every furniture item is also an oriented box.
struct WallSpec {
  std::array<double, 2> from{};
  std::array<double, 2> to{};
  double thickness = 0.1;
};

using FurnitureSpec = std::variant<TableSpec, CabinetSpec, TrashCanSpec, ObstacleSpec, WallSpec>;

// Static furniture: an oriented box standing on the floor.
struct Furniture {
  std::string name;
  FurnitureSpec spec;
  std::array<double, 2> pos{};   // centre of the footprint in W
  double yaw = 0.0;              // rad
  std::array<double, 3> size{};  // length (x), width (y), height (z) in its own frame
  Rgb color{};                   // default per type, see docs/scenarios.md
  SourceLocation location;

  FurnitureType type() const { return static_cast<FurnitureType>(spec.index()); }
};

// Names of the parts of a furniture item that markers can attach to and
// drawer goals can name, e.g. {"drawer_1", "drawer_2"} for a two-drawer
// cabinet; empty for other types.
std::vector<std::string> PartsOf(const Furniture& furniture);

// -------------------------------------------------------------- objects

enum class ObjectType { kBlock, kBox, kCup, kBottle, kMesh, kMarker };

struct BlockSpec {
  std::array<double, 3> size{};  // x, y, z extent
};
struct BoxSpec {
  std::array<double, 3> size{};  // outer size of an open-top container
};
struct CupSpec {  // hollow paper cup that nests
  double radius = 0.0;
  double height = 0.0;
};
struct BottleSpec {
  double radius = 0.0;
  double height = 0.0;
};
struct MeshSpec {
  std::filesystem::path file;  // resolved against the scenario file's folder; exists at load time
  double scale = 1.0;
};
struct MarkerSpec {  // a square fiducial marker
  int id = 0;
  double size = 0.0;  // edge length, m
};

using ObjectSpec = std::variant<BlockSpec, BoxSpec, CupSpec, BottleSpec, MeshSpec, MarkerSpec>;

// Resting on a furniture item's top, offset (dx, dy) from its centre in the
// furniture's frame.
struct OnSurface {
  std::string surface;  // a furniture name
  std::array<double, 2> at{0.0, 0.0};
  SourceLocation location;  // of the surface name
};
// The object's bottom centre at an absolute position in W (extension).
struct AtPosition {
  std::array<double, 3> pos{};
};
// A marker fixed to a furniture part, e.g. "cabinet.drawer_1".
struct Attached {
  std::string furniture;
  std::string part;
  SourceLocation location;  // of the attach string
};

using Placement = std::variant<OnSurface, AtPosition, Attached>;

struct Object {
  std::string name;
  ObjectSpec spec;
  Placement placement;
  double yaw = 0.0;  // rad, about +z (relative to the surface's frame for OnSurface)
  Rgb color{0.5, 0.5, 0.5};
  // How it answers forces (docs/scenarios.md "Heavy and fixed objects"):
  // a fixed object stays where it was put whatever pushes it (events can
  // still move it); `mass` (kg, the whole object, its parts keeping their
  // shares) or `density` (kg/m^3, solid objects only: block, mesh) replaces
  // the type's default. At most one of the three.
  bool fixed = false;
  std::optional<double> mass;
  std::optional<double> density;
  SourceLocation location;

  ObjectType type() const { return static_cast<ObjectType>(spec.index()); }
};

// ------------------------------------------------ locations, randomize

// A named navigation goal for the base.
struct Location {
  std::string name;
  std::array<double, 3> pose{};  // x, y, yaw
  SourceLocation location;
};

// Per-seed perturbation of one object's placement: uniform in ±at (dx, dy)
// and ±yaw. For OnSurface the offset is in the surface's frame, for
// AtPosition in W.
struct Randomization {
  std::string object;
  std::array<double, 2> at{0.0, 0.0};
  double yaw = 0.0;
  SourceLocation location;
};

// --------------------------------------------------------------- events

struct AtTime {
  double seconds = 0.0;  // simulated time
};
// Fires when `node` (as written; "graph/node" or a node of the main graph)
// has been entered `count` times.
struct AfterNode {
  std::string node;
  int count = 1;
};
using Trigger = std::variant<AtTime, AfterNode>;

using PlacedItem = std::variant<Object, Furniture>;
// Brings a reserved item into the world. MuJoCo cannot add bodies to a
// compiled model, so the item exists from load time, off-stage.
struct PlaceAction {
  PlacedItem item;
};
// Teleports an existing object.
struct MoveAction {
  std::string object;
  Placement placement;  // OnSurface or AtPosition
  double yaw = 0.0;
  SourceLocation object_location;
};
// Sets how far a drawer is open, as a person pulling or pushing it would;
// what lies in the drawer moves with it.
struct SetDrawerAction {
  std::string furniture;  // a cabinet
  std::string part;       // "drawer_N"
  double opening = 0.0;   // m, 0 = closed, at most the slide's travel
  SourceLocation drawer_location;
};
using EventAction = std::variant<PlaceAction, MoveAction, SetDrawerAction>;

struct Event {
  Trigger trigger;
  EventAction action;
  SourceLocation location;
};

// ----------------------------------------------------------------- goal

struct InsideCheck {  // object's centre inside the container
  std::string object;
  std::string container;
};
struct StackedCheck {  // top nested in / resting on bottom
  std::string top;
  std::string bottom;
};
struct RestingOnCheck {  // object resting on a furniture item or object
  std::string object;
  std::string support;
};
enum class DrawerState { kOpen, kClosed };
struct DrawerCheck {  // open or closed, threshold 2 cm
  std::string furniture;
  std::string part;
  DrawerState state = DrawerState::kClosed;
};
struct NotPresentCheck {  // no longer on that surface (and not on the floor unless allowed)
  std::string object;
  std::string surface;
  bool allow_floor = false;
};
struct StackCheck {  // these objects form one upright stack, in any order
  std::vector<std::string> objects;
};
enum class ObjectStateKind { kHeld, kUpright, kOnFloor, kNotMoved };
struct ObjectStateCheck {  // held: / upright: / on_floor: / not_moved: OBJECT
  ObjectStateKind kind = ObjectStateKind::kUpright;
  std::string object;
};
// "held", "upright", "on_floor", "not_moved": the goal check's key.
std::string_view ObjectStateKindName(ObjectStateKind kind);
// The robot's base ends within `within` m and `yaw_within` rad of a location.
struct RobotAtCheck {
  std::string location;
  double within = 0.1;        // m
  double yaw_within = 0.1;    // rad
  bool within_given = false;  // written back only when the file gave them
  bool yaw_within_given = false;
};

using GoalSpec = std::variant<InsideCheck, StackedCheck, RestingOnCheck, DrawerCheck, NotPresentCheck,
                              StackCheck, ObjectStateCheck, RobotAtCheck>;

struct GoalCheck {
  GoalSpec spec;
  SourceLocation location;
};

// ------------------------------------------------- expect, limits, cameras

enum class ProgramResult { kSuccess, kFailure };
enum class GoalResult { kPass, kFail };

struct Expectation {
  std::optional<ProgramResult> program;
  std::optional<GoalResult> goal;
  SourceLocation location;
};

struct Limits {
  double sim_time = 600.0;  // simulated seconds
  int transitions = 1000;   // program node transitions
};

// An observer camera for report images; the head camera always exists.
struct Camera {
  std::string name;
  std::array<double, 3> pos{};
  std::array<double, 3> lookat{};
  SourceLocation location;
};

// ------------------------------------------------------------- scenario

struct Scenario {
  std::filesystem::path file;  // the file it was read from (as given)
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  Robot robot;
  std::vector<Furniture> furniture;
  std::vector<Object> objects;
  std::vector<Location> locations;
  std::vector<Randomization> randomize;
  std::vector<Event> events;
  std::vector<GoalCheck> goal;
  std::optional<Expectation> expect;
  Limits limits;
  std::vector<Camera> cameras;
};

// Lookups by name; nullptr when absent.
const Furniture* FindFurniture(const Scenario& scenario, std::string_view name);
const Object* FindObject(const Scenario& scenario, std::string_view name);
const Location* FindLocation(const Scenario& scenario, std::string_view name);

// Items that `place` events bring in later, in event order: the world must
// hold them off-stage from the start.
std::vector<PlacedItem> ReservedItems(const Scenario& scenario);

// Type names as written in files: "table", "block", ...
std::string_view FurnitureTypeName(FurnitureType type);
std::string_view ObjectTypeName(ObjectType type);
// The RGB of a named colour of scenarios.md, nullopt for other names.
std::optional<Rgb> ColorByName(std::string_view name);

// ----------------------------------------------------------- loading

struct ScenarioLoadResult {
  std::optional<Scenario> scenario;  // set when there are no errors (warnings may remain)
  core::DiagnosticSink diagnostics;
};

// Reads and validates a scenario file (rule ids: `scenario`, `version`).
ScenarioLoadResult LoadScenario(const std::filesystem::path& file);
// The same for text in memory; `file` names it in diagnostics and is the base
// for relative mesh paths.
ScenarioLoadResult ParseScenario(std::string_view text, const std::filesystem::path& file);

// The scenario with every randomized object's placement perturbed: each
// object draws from its own std::mt19937_64 seeded from a hash of
// (scenario.seed + job_seed, object name), so the same seed gives the same
// layout bit for bit and adding an unrelated entry leaves others' draws
// unchanged. See docs/scenarios.md for the exact order of draws.
Scenario ApplyRandomization(const Scenario& scenario, std::uint64_t job_seed);

// The full scenario with every default filled in. ToYaml's text parses back
// (ParseScenario) to an equal scenario.
nlohmann::json ToJson(const Scenario& scenario);
std::string ToYaml(const Scenario& scenario);

}  // namespace roboflow::scenario
