#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roboflow/core/diagnostics.h"
#include "roboflow/core/pr2.h"

// The typed model of a *.action.yaml file (docs/actions.md): a
// sparse sequence of tool-frame poses, each relative to a landmark (a
// perceived object, matched by its bounding-box dims, or a fiducial marker,
// matched by id) or to the robot base, with a gripper state per pose.
// Diagnostics use rule `action` (YAML syntax errors too), located at the
// offending node: FILE:LINE:COL: error[action]: ...
//
// Frames: a step's pose is X_LT, the tool frame T (PR2 gripper_tool_frame)
// in the landmark frame L of actions.md §2, or in the base frame B when the
// step's frame is "base".
namespace roboflow::actions {

// actions.md §1: the default landmark-match threshold, m.
inline constexpr double kDefaultSimilarity = 0.075;
// The frame name that means the robot base instead of a landmark.
inline constexpr std::string_view kBaseFrame = "base";
// ArUco DICT_4X4_50 (world/marker.h): marker ids are 0..49.
inline constexpr int kMaxMarkerId = 49;
// A quaternion is accepted when its norm is within this of 1 (four-digit
// values such as 0.7071 are normal in hand-written files) and normalised.
inline constexpr double kQuaternionNormTolerance = 0.01;
// The effect postcondition's position tolerance (docs/actions.md `verify`),
// m: how far the moved object's perceived box centre may be from where the
// demonstration left it, relative to the target landmark. Perception puts a
// resting block's centre within ~1 cm of the truth (docs/procedures.md
// "Effect" has the measurement), so 3 cm leaves room for the replay's own
// scatter (a released block lands a little differently) while a block that
// fell beside a 22 cm box is many tolerances off.
inline constexpr double kEffectTolerance = 0.03;
// The same for a moved marker (a drawer's front after a push): a marker's
// pose is found to a few millimetres, so 1 cm is room for the replay and
// still catches a drawer left a few centimetres open.
inline constexpr double kMarkerEffectTolerance = 0.01;

// The PR2's arms and gripper states (core/pr2.h), as in the files.
using core::pr2::Arm;
using core::pr2::ArmName;
using core::pr2::Gripper;
using core::pr2::GripperName;
// What the demonstration's close at a step did: the fingers stopped on an
// object, or closed on nothing (a closed hand for a push).
enum class Grasp { kObject, kNone };
std::string_view GraspName(Grasp grasp);  // "object" / "none"

struct Landmark {
  std::string name;
  // Exactly one of the two is set.
  std::optional<std::array<double, 3>> dims;  // sorted [min(x, y), max(x, y), z], m
  std::optional<int> marker;                  // fiducial id
  core::SourceLocation location;

  bool is_marker() const { return marker.has_value(); }
};

struct Step {
  std::string frame;                              // a landmark name or kBaseFrame
  std::array<double, 3> position{};               // p_LT, m
  std::array<double, 4> orientation{1, 0, 0, 0};  // q_LT, w x y z, unit
  Gripper gripper = Gripper::kOpen;               // state after reaching the pose
  std::optional<std::array<double, 7>> joints;    // demonstrated arm joints, IK seed
  // Closed steps only: what the demonstrated close grasped (docs/actions.md
  // `grasp`); nullopt in files written before the key: judged as a grasp.
  std::optional<Grasp> grasp;
  Arm arm = Arm::kRight;   // the action's arm unless the step names one
  bool arm_given = false;  // the step named its arm
  core::SourceLocation location;
};

// The demonstration's end relation (docs/actions.md `effect`): where the
// demonstration left the object it moved, relative to the landmark it moved
// it to, as `roboflow demo` perceived it after the last step. For a pick and
// place the object is the grasped one and the target where it was released;
// for a push the object is what moved with the hand (a landmark, or a
// marker no step is relative to, such as a drawer's front) and the target a
// landmark that stayed, or the object itself where it stood when the action
// began (`relative_to` = `object`).
struct Effect {
  std::string object;                // a landmark: the moved object ("" when object_marker)
  std::optional<int> object_marker;  // `object: {marker: ID}`: a marker that is no landmark
  std::string relative_to;           // a landmark: the target (= object: its pose at the start)
  std::array<double, 3> position{};  // p_LO: the object's centre (box or marker) in the target's frame L, m
  core::SourceLocation location;

  bool relative_to_start() const { return !object_marker && object == relative_to; }
  // How messages name the object: the landmark, or "marker ID".
  std::string ObjectLabel() const;
};

struct Action {
  std::filesystem::path file;
  std::string name;
  Arm arm = Arm::kRight;
  double similarity = kDefaultSimilarity;  // m
  // After the last step, check the effect (docs/actions.md `verify`); needs
  // `effect`. Default false: files without the key run as before.
  bool verify = false;
  std::optional<Effect> effect;
  std::vector<Landmark> landmarks;
  std::vector<Step> steps;

  const Landmark* FindLandmark(std::string_view name) const;
};

struct ActionLoadResult {
  std::optional<Action> action;  // set when there are no errors (warnings may remain)
  core::DiagnosticSink diagnostics;
};

// Reads and validates an action file: strict YAML, known keys only, the
// version, a name that matches the file name (<name>.action.yaml), landmarks
// with either positive dims or a marker id, steps whose frame names a
// landmark or "base", 3-vector positions, unit quaternions (normalised),
// gripper states, 7 joints. Warnings: dims not written sorted (they are
// sorted), a landmark no step uses.
ActionLoadResult LoadAction(const std::filesystem::path& file);
// The same for text in memory; `file` names it in diagnostics.
ActionLoadResult ParseAction(std::string_view text, const std::filesystem::path& file);

// ParseAction's diagnostics into `sink`: every error and warning. What
// `roboflow validate FILE.action.yaml` reports.
void ValidateActionFile(const std::filesystem::path& file, std::string_view text, core::DiagnosticSink& sink);
// ParseAction's errors into `sink`, with the signature of
// lang::ActionChecker, so that the program validator checks every action a
// manipulate node names (pass it as lang::LoadOptions::check_action). The
// action's warnings are left to validating the action itself: a program
// stays warning-free when the actions it uses are valid.
void CheckActionFile(const std::filesystem::path& file, std::string_view text, core::DiagnosticSink& sink);

// The action as a *.action.yaml file: keys in the order of actions.md §1,
// steps in flow style, numbers in their shortest exact form, so that
// ParseAction of the text gives back an equal action.
// `step_comments`, when given, has one entry per step: written as a comment
// line over the step (what the demonstration recorder says of it), "" for
// none. Comments are not read back.
std::string WriteActionYaml(const Action& action, const std::vector<std::string>& step_comments = {});

}  // namespace roboflow::actions
