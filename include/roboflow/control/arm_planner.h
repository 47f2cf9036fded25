#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

#include "roboflow/control/pose.h"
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
// - the robot's own rigid body (trunk, head, base), from its joint encoders
//   and odometry; not the other arm, whose servos give way.
// - movable objects only as the robot perceived them: boxes given with
//   SetObstacles (the procedures pass perception's boxes of the last frame).
//   The simulation's own shapes and poses of free bodies are never used:
//   they are ground truth the robot does not have.
// What perception missed (an object hidden behind another, a box that
// under-estimates an object seen from one side) is not avoided; the arm's
// contact sensing (ArmController) still stops such a move as obstructed.
struct PlannerOptions {
  // An arm link (shoulder to wrist) must stay this far from furniture: the
  // servos lag their command by up to a few millimetres and the links sag
  // under load, so a path planned to graze the table edge presses on it.
  double link_clearance = 0.015;  // m
  // The hand (palm, fingers) works close to surfaces by design (a grasp a
  // centimetre above the table top, fingertips a few millimetres above it):
  // it must not press into furniture, and a graze of at most 2 mm is not a
  // collision (negative: allowed penetration). A joint-space lift from a
  // grasp dips the fingertips by about a millimetre before they rise; the
  // arm's contact sensing feels such a brush as less than its 1 N / 0.2 s.
  double hand_clearance = -0.002;  // m, >= -0.005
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

// A perceived object as an obstacle: a box in world.
struct BoxObstacle {
  std::string name;                                        // for reports: "object 2"
  Pose X_WO;                                               // the box centre and axes
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // m, along the box's axes
  // What the action handles (grasps, releases into, pushes): the hand may
  // touch it, the arm's links may not.
  bool hand_may_touch = false;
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
  // Obstacles left out because the arm already touched them (or broke its
  // clearance to them) at the start: the object the hand holds or is
  // handling, or one it rests against; a drawer the hand is pushing or
  // pulling (it moves with the hand, so where it stands now says nothing of
  // where it will be). Nothing can be planned from inside
  // an obstacle, and the arm's contact sensing judges such contacts.
  std::vector<std::string> ignored_obstacles;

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

  // The perceived objects to avoid from now on (replacing the previous
  // ones). At most max_obstacles() are modelled (the copy's spare geoms of
  // movable bodies stand in for them); returns how many were.
  size_t SetObstacles(std::span<const BoxObstacle> obstacles);
  size_t max_obstacles() const { return proxy_geoms_.size(); }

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
  std::vector<int> copied_qpos_;     // hinge and slide joints: what the robot knows
  std::vector<unsigned char> kind_;  // per geom: 0 none, 1 arm link, 2 hand, 3 furniture, 4 robot body
  int checked_ = 0;
  // Perceived boxes: each drawn in a geom of a movable body of the copy
  // (never collided by MuJoCo there: their affinity is 0), its pose written
  // after the kinematics and collided with the arm's geoms directly.
  struct Proxy {
    int geom = -1;
    std::string name;
    bool hand_may_touch = false;
    std::array<mjtNum, 3> xpos{};
    std::array<mjtNum, 9> xmat{};
    bool active = true;  // false: left out for this plan (touched at the start)
  };
  std::vector<int> proxy_geoms_;  // candidates
  std::vector<Proxy> proxies_;    // assigned, in SetObstacles' order
  std::vector<int> arm_geoms_;    // this arm's collidable geoms (links and hand)
  bool proxies_only_ = false;     // CollisionAtLoaded: only the active proxies
  // Bodies of jointed furniture parts (drawers) the hand touches at the
  // start of the current plan: left out of it for the whole arm.
  std::vector<int> ignored_part_bodies_;
};

}  // namespace roboflow::control
