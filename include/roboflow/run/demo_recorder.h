#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "roboflow/actions/action.h"
#include "roboflow/core/diagnostics.h"

// `roboflow demo DEMO [-o DIR]` (docs/scenarios.md "2. Demonstration",
// docs/procedures.md "The demonstration recorder"): runs a teacher's
// scripted guidance in the demonstration's scenario on the simulated PR2 and
// records what it showed: one action file per `demonstrate` step and the
// default program (docs/semantics.md).
//
// The teacher knows where the scenario's objects are (ground truth is allowed
// for the teacher, not for the robot): each pose is reached by moving the arm
// to the teacher's pose relative to the named object. What is stored is what
// the robot perceived and measured: the pose, read back from the arm's
// joints, relative to the nearest landmark the robot perceived at the start
// of the demonstration (by x-y distance from the tool frame, within
// kLandmarkRadius), else the base; the landmark's perceived dims; the joints
// as the IK seed.
namespace roboflow::run {

inline constexpr double kLandmarkRadius = 0.3;  // m

struct DemoRequest {
  std::filesystem::path demo;
  // Where the program (<demo name>.flow.yaml) and actions/ are written;
  // default: the demonstration file's folder.
  std::optional<std::filesystem::path> out;
};

struct DemoReport {
  int exit_code = 0;  // 0 recorded; 3 bad demonstration; 4 internal error
  core::DiagnosticSink diagnostics;
  std::vector<actions::Action> actions;          // as written
  std::filesystem::path program_file;            // written program
  std::vector<std::filesystem::path> written;    // every file written
  nlohmann::json log = nlohmann::json::array();  // what each step did (perception, IK, moves)
  double sim_time = 0.0;
};

// Never throws; problems are diagnostics (rule `demo`, located at the step or
// pose that could not be carried out).
DemoReport RecordDemo(const DemoRequest& request);

}  // namespace roboflow::run
