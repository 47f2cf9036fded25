#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "roboflow/actions/action.h"
#include "roboflow/control/pose.h"
#include "roboflow/core/diagnostics.h"

// `roboflow demo DEMO [-o DIR]` (docs/scenarios.md "2. Demonstration",
// docs/procedures.md "The demonstration recorder"): runs a teacher's
// scripted guidance in the demonstration's scenario on the simulated PR2 and
// records what it showed: one action file per `demonstrate` step and the
// default program (docs/semantics.md).
//
// The teacher knows where the scenario's things are (ground truth is allowed
// for the teacher, not for the robot): each pose is reached by moving the arm
// to the teacher's pose relative to the anchor it names (an object, a marker,
// a furniture item or drawer, or the base). What is stored is what the robot
// perceived and measured: the pose, read back from the arm's joints,
// relative to a landmark the robot perceived at the start of the
// demonstration: for a marker or furniture anchor that marker (furniture is
// seen through the markers fixed to it), for an object anchor the nearest
// perceived landmark (by x-y distance from the tool frame, within
// kLandmarkRadius), else the base; the landmark's perceived dims; the joints
// as the IK seed. A pose whose named anchor is not perceived is refused.
namespace roboflow::run {

inline constexpr double kLandmarkRadius = 0.3;  // m
// How far the pose the arm reached (forward kinematics of its joints) may be
// from the teacher's pose before the recorder refuses the pose: what the
// replay's reached check allows (docs/procedures.md), so that a recorded
// pose is one the teacher showed. A pose with allow_offset is kept anyway.
inline constexpr double kTeacherPositionTolerance = 0.01;     // m
inline constexpr double kTeacherOrientationTolerance = 0.05;  // rad

struct DemoRequest {
  std::filesystem::path demo;
  // Where the program (<demo name>.flow.yaml) and actions/ are written;
  // default: the demonstration file's folder.
  std::optional<std::filesystem::path> out;
  // `--images`: trace.jsonl and the pictures `roboflow run --images` writes
  // (run/media.h), one transition per demonstration step, into the out
  // folder (images/).
  bool images = false;
};

struct DemoReport {
  int exit_code = 0;  // 0 recorded; 3 bad demonstration; 4 internal error
  core::DiagnosticSink diagnostics;
  std::vector<actions::Action> actions;        // as written
  std::filesystem::path program_file;          // written program
  std::optional<std::filesystem::path> trace;  // with images: trace.jsonl
  std::vector<std::filesystem::path> written;  // every program and action file written
  // Per recorded pose, in order: "ACTION pose N stored against ...: why"
  // (what `roboflow demo` prints; also the action file's comments).
  std::vector<std::string> storage;
  nlohmann::json log = nlohmann::json::array();  // what each step did (perception, IK, moves)
  double sim_time = 0.0;
};

// Why a pose the arm reached (X_BT by forward kinematics) is not the one the
// teacher asked for (more than kTeacherPositionTolerance /
// kTeacherOrientationTolerance off), both in the base frame; nullopt when it is.
std::optional<std::string> TeacherPoseOffset(const control::Pose& X_BT_asked,
                                             const control::Pose& X_BT_reached, std::string_view relative_to);

// Never throws; problems are diagnostics (rule `demo`, located at the step or
// pose that could not be carried out).
DemoReport RecordDemo(const DemoRequest& request);

}  // namespace roboflow::run
