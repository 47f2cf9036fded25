#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <mujoco/mujoco.h>

#include "roboflow/scenario/scenario.h"
#include "roboflow/world/world_index.h"

// What happens to a composed world after composition: its initial state,
// the scenario's events changing it (teleporting objects with the placement
// rule of placement.h, bringing reserved furniture in), ground-truth poses for
// tests, goal checks and reports, and writing it out as standalone files.
namespace roboflow::world {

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
  kOccupied,        // another object or the robot is in the way
  kNotMovable,      // a stage furniture item (welded to the world)
};

struct ChangeResult {
  ChangeStatus status = ChangeStatus::kOk;
  std::string message;  // empty when ok
  bool ok() const { return status == ChangeStatus::kOk; }
};

// Teleports an object (stage or reserved) to rest on a surface at `at` in the
// surface's frame, or with its bottom centre at an absolute position; yaw as
// in the scenario. Where it rests is the composer's rule (placement.h),
// against the other objects as they are now: into an open box standing
// there it goes onto the box's floor. Its velocity is zeroed. Call
// mj_forward afterwards. This is the world changing (an event), never the
// robot acting.
ChangeResult MoveObject(const ComposedWorld& world, mjData* data, std::string_view object,
                        const scenario::Placement& placement, double yaw);
// Sets a drawer's opening (m, 0 = closed, within its slide), as a person
// would; the objects lying in it (the `inside` rule) move with it. Refused,
// and nothing changed, when the drawer or what it carries would end inside
// the robot, or the drawer inside another object. Its velocity is zeroed.
ChangeResult SetDrawerOpening(const ComposedWorld& world, mjData* data, std::string_view drawer,
                              double opening);
// Carries out a scenario event's action: a `place` brings its reserved item
// on stage (objects onto their surface, furniture to its pose); a `move`
// teleports an object; a `set_drawer` sets a drawer's opening.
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
// The same for an entry of the index: its free joint's qpos, or a fixed
// object's mocap pose.
ObjectPose CurrentPose(const mjData* data, const ObjectEntry& object);
// Puts the object at `p_W` (its bounding-box centre) turned by `q_W` at
// rest: qpos and zero velocity, or a fixed object's mocap pose.
void SetPose(mjData* data, const ObjectEntry& object, const std::array<double, 3>& p_W,
             const std::array<double, 4>& q_W);
// True when the object sits at the parking lot (reserved and not yet placed).
bool IsOffStage(const ComposedWorld& world, const mjData* data, std::string_view object);

// Writes the composed model so that it loads standalone: `path` (the MJCF,
// with a keyframe "initial" holding the initial state) and every file it
// needs beside it. Throws std::runtime_error when a file
// cannot be written.
void WriteStandalone(const ComposedWorld& world, const std::filesystem::path& path);

}  // namespace roboflow::world
