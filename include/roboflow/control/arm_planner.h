#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

#include "roboflow/control/robot.h"
#include "roboflow/core/mujoco.h"

namespace roboflow::control {

// Collision-aware joint-space motion for one arm (docs/control.md "Planned
// moves").
//
// The world the planner knows is what a robot with a map knows before it
// looks, the same choice the navigation's static map makes (nav/static_map.h):
// - furniture: every collidable geom of a body welded to the world (tables,
//   walls, shelves, the floor) or of an articulated body that is not the
//   robot (a drawer, at the joint positions the reference state holds);
// - the robot's own body other than this arm (trunk, head, the other arm),
//   from its joint encoders and odometry.
// Movable objects (free bodies) are NOT part of it: their geometry is known
// to the simulation only, and perception's boxes are not turned into
// collision shapes yet. A path that sweeps through an object on the table is
// therefore not seen here; the arm's contact sensing (ArmController) still
// stops such a move as obstructed.
struct PlannerOptions {
  // An arm link (shoulder to wrist) must stay this far from furniture: the
  // servos lag their command by up to a few millimetres and the links sag
  // under load, so a path planned to graze the table edge presses on it.
  double link_clearance = 0.015;  // m
  // The hand (palm, fingers) works close to surfaces by design (a grasp a
  // centimetre above the table top): it only must not penetrate furniture.
  double hand_clearance = 0.0;  // m
  // Against the robot's own body: no penetration.
  double self_clearance = 0.0;  // m
  // Configurations along a straight joint-space segment are checked every
  // `resolution` rad of the largest joint change (and both ends).
  double resolution = 0.02;  // rad
  // RRTConnect (OMPL): its iteration budget (one iteration extends one tree
  // and tries to connect the other), the longest edge it adds (L2 in joint
  // space) and the seed of its sampler. A budget in iterations, not seconds,
  // keeps reruns identical on any machine and under any load.
  int max_iterations = 4000;
  double range = 0.5;  // rad
  std::uint32_t seed = 1;
};

// A collision the check found: the arm's body, the other geom's body (or its
// geom's name), and their distance (negative: penetrating).
struct ArmCollision {
  std::string link;
  std::string other;
  double distance = 0.0;  // m
};

enum class PlanStatus {
  kStraight,          // the straight joint path is free: one segment
  kPlanned,           // it collides; RRTConnect found a way around
  kStartInCollision,  // the start itself is too close to something (see Plan)
  kGoalInCollision,   // the goal configuration collides
  kNoPath,            // no path within the iteration budget
};
std::string_view PlanStatusName(PlanStatus status);  // "straight", "planned", ...

struct ArmPlan {
  PlanStatus status = PlanStatus::kStraight;
  // Start, the via configurations and the goal (continuous joints unwrapped
  // the short way round, as ArmController::MoveTo would). Every straight
  // segment between consecutive waypoints passed the check (for kStraight
  // and kPlanned); for the other statuses only {start, goal}.
  std::vector<ArmJoints> waypoints;
  // What made the straight path (or the goal, or the start) collide, at
  // which fraction of the straight path.
  std::optional<ArmCollision> collision;
  double collision_at = 0.0;  // 0 = start, 1 = goal
  int iterations = 0;         // RRTConnect iterations spent (0 unless it ran)
  size_t raw_waypoints = 0;   // the planner's path before shortcutting
  int checked_configurations = 0;

  bool found() const { return status == PlanStatus::kStraight || status == PlanStatus::kPlanned; }
};

// "r_forearm_link is 0.004 m from table_1 at 42% of the straight path".
std::string DescribeCollision(const ArmCollision& collision);

class ArmPlanner {
 public:
  // Keeps a private copy of `model` whose collision filter leaves only the
  // pairs (this arm's geoms, obstacle) as described above, with the
  // clearances as contact margins; `model` itself is never changed.
  ArmPlanner(const mjModel* model, ArmLayout arm, PlannerOptions options = {});
  ~ArmPlanner();
  ArmPlanner(const ArmPlanner&) = delete;
  ArmPlanner& operator=(const ArmPlanner&) = delete;

  // The closest collision of the arm at `joints`, with every other hinge and
  // slide joint (base odometry, torso, the other arm, drawers) as in
  // `reference`; nullopt when the configuration keeps its clearances.
  std::optional<ArmCollision> CollisionAt(const mjData* reference, const ArmJoints& joints);
  // The first collision along the straight segments between consecutive
  // `waypoints`, and where (fraction of the whole path's checks).
  std::optional<ArmCollision> CheckPath(const mjData* reference, std::span<const ArmJoints> waypoints,
                                        double* at = nullptr);

  // A path from `start` to `goal`: the straight segment when it is free,
  // else RRTConnect in the arm's 7-D joint space (joint limits; continuous
  // joints within half a turn beyond the start and goal), shortcut greedily
  // and deterministically. The same problem gives the same path bit for bit,
  // in any process and however often it is solved. A start that is itself
  // in collision (the arm already rests near something) is kStartInCollision
  // with the straight segment: nothing can be planned from there, and the
  // arm's contact sensing judges the move.
  ArmPlan Plan(const mjData* reference, const ArmJoints& start, const ArmJoints& goal);

  // The goal ArmController::MoveTo would drive to: limited joints clamped,
  // continuous joints the short way round from `start`.
  ArmJoints Unwrap(const ArmJoints& start, const ArmJoints& goal) const;

  const ArmLayout& arm() const { return arm_; }
  const PlannerOptions& options() const { return options_; }

 private:
  void LoadReference(const mjData* reference);
  std::optional<ArmCollision> CollisionAtLoaded(const ArmJoints& joints);
  // First collision on the segment a -> b (both ends included when asked).
  std::optional<ArmCollision> CheckSegmentLoaded(const ArmJoints& a, const ArmJoints& b, bool include_start,
                                                 double* at_fraction);

  ArmLayout arm_;
  PlannerOptions options_;
  core::ModelPtr model_;  // the private copy
  core::DataPtr scratch_;
  std::vector<int> copied_qpos_;        // hinge and slide joints: what the robot knows
  std::vector<unsigned char> kind_;     // per geom: 0 none, 1 arm link, 2 hand, 3 furniture, 4 robot body
  int checked_ = 0;
};

}  // namespace roboflow::control
