#pragma once

#include <string_view>

// The names the procedures answer with: their outputs (the edges a program
// can take; lang::OutputsOf lists them per node kind, docs/language.md) and
// the `failed_check` of a manipulate's or navigate's details
// (docs/procedures.md). A navigation the navigator ends also names its
// outcome (nav::ToString: no_path, blocked, timeout).
namespace roboflow::procedures {

namespace output {
inline constexpr std::string_view kDone = "done";  // look_at
inline constexpr std::string_view kSuccess = "success";
inline constexpr std::string_view kFailure = "failure";
inline constexpr std::string_view kNotFound = "not_found";       // manipulate
inline constexpr std::string_view kUnreachable = "unreachable";  // manipulate
}  // namespace output

namespace failed_check {
// manipulate: a landmark of the action was not matched.
inline constexpr std::string_view kLandmarksPresent = "landmarks_present";
// manipulate: IK found no solution for a step (before any motion).
inline constexpr std::string_view kReachable = "reachable";
// manipulate: no collision-free goal configuration or joint path for a
// step (SimRobot::PlanArmMove); the output is `unreachable`.
inline constexpr std::string_view kCollisionFree = "collision_free";
// manipulate: the arm did not reach a step's pose.
inline constexpr std::string_view kObstructed = "obstructed";
// manipulate: a close from open ended on nothing.
inline constexpr std::string_view kGrasp = "grasp";
// manipulate: the held object slipped.
inline constexpr std::string_view kSlip = "slip";
// manipulate with verify: after the steps, the moved object is not where
// the demonstration left it relative to its target landmark.
inline constexpr std::string_view kEffect = "effect";
// navigate: an arm was obstructed going back to its pose after the drive.
inline constexpr std::string_view kUntuck = "untuck";
}  // namespace failed_check

}  // namespace roboflow::procedures
