#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "roboflow/core/diagnostics.h"
#include "roboflow/core/pr2.h"

// The typed model of a *.demo.yaml file (docs/scenarios.md §2): a
// teacher's scripted guidance in a demo scenario, standing in for kinesthetic
// teaching. Diagnostics use rule `demo` (and `version`).
namespace roboflow::scenario {

struct DemoLookAt {
  double pan = 0.0;   // rad
  double tilt = 0.0;  // rad, positive looks down
};

// Exactly one of the two is set.
struct DemoNavigate {
  std::optional<std::string> to;              // a location of the demo scenario
  std::optional<std::array<double, 3>> pose;  // x, y, yaw in W
};

struct DemoCall {
  std::string program;                 // as written, relative to the demo file
  std::filesystem::path program_path;  // resolved; exists at load time
};

using core::pr2::Arm;
using GripperState = core::pr2::Gripper;

// What a teacher's pose is relative to (docs/scenarios.md §2): a scenario
// object, a fiducial marker (`{marker: ID}`, or a marker object's name), a
// furniture item or drawer (`cabinet`, `cabinet.drawer_1`), or the robot's
// base (`base`).
enum class DemoAnchor { kObject, kMarker, kFurniture, kBase };

// One gripper pose the teacher moved the arm to, relative to its anchor's
// frame (actions.md §2).
struct DemoPose {
  DemoAnchor anchor = DemoAnchor::kObject;
  // The anchor as the teacher named it: the object, furniture or drawer
  // name, "base", or for `{marker: ID}` "marker ID".
  std::string relative_to;
  std::optional<int> marker_id;  // kMarker: the fiducial's id
  std::array<double, 3> position{};
  std::array<double, 3> rpy{};
  GripperState gripper = GripperState::kOpen;
  // The recorder refuses a pose the arm reached more than 1 cm / 0.05 rad
  // from the teacher's, and a close that grasped nothing, unless the pose
  // says allow_offset (docs/scenarios.md §2).
  bool allow_offset = false;
  // `grasp: none`: the teacher closes an empty hand on purpose (a push): the
  // close must then grasp nothing. nullopt: a close must grasp an object.
  bool empty_close = false;
  core::SourceLocation location;
};

struct DemoDemonstrate {
  std::string action;  // name of the action file to record
  Arm arm = Arm::kRight;
  std::vector<DemoPose> poses;
};

using DemoStepSpec = std::variant<DemoLookAt, DemoNavigate, DemoCall, DemoDemonstrate>;

struct DemoStep {
  DemoStepSpec spec;
  // Name for the step's node in the recorded default program (extension:
  // optional key `node`); empty lets the recorder choose.
  std::string node;
  core::SourceLocation location;
};

struct Demo {
  std::filesystem::path file;
  std::string name;
  std::string scenario;                 // as written
  std::filesystem::path scenario_path;  // resolved against the demo's folder
  std::vector<DemoStep> steps;
};

struct DemoLoadResult {
  std::optional<Demo> demo;  // set when there are no errors
  core::DiagnosticSink diagnostics;
};

// Reads and validates a demo file. The scenario it names is loaded too: its
// own diagnostics are passed on, and relative_to / navigate.to names are
// checked against its objects and locations.
DemoLoadResult LoadDemo(const std::filesystem::path& file);
DemoLoadResult ParseDemo(std::string_view text, const std::filesystem::path& file);

}  // namespace roboflow::scenario
