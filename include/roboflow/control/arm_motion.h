#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

#include "roboflow/control/controller.h"
#include "roboflow/control/pose.h"
#include "roboflow/control/robot.h"
#include "roboflow/core/mujoco.h"

namespace roboflow::control {

// actions.md §3: a move between tool poses lasts max(d / 0.2, 0.5) s with
// d = max(|Δp|, 0.2 (1 - |q0·q1|)).
double MoveDuration(const Pose& from, const Pose& to);

// A joint-space interpolation from `start` to `goal` over `duration`
// seconds, with zero velocity at both ends (cubic ease), starting at
// `start_time` (simulated seconds, d->time).
struct JointTrajectory {
  ArmJoints start{};
  ArmJoints goal{};
  double start_time = 0.0;
  double duration = 0.5;

  double end_time() const { return start_time + duration; }
  ArmJoints At(double time) const;
};

struct MotionOptions {
  // A move is reached when, no later than `settle_window` after its end
  // (actions.md §3 "Postcondition"):
  // - the tool frame, by forward kinematics from the arm's joint encoders and
  //   the base pose from odometry, is within `position_tolerance` /
  //   `orientation_tolerance` of the move's target (in world: a base that was
  //   shoved counts against the move);
  // - every joint is within `joint_tolerance` of its goal (the arm has
  //   settled in the configuration it was sent to);
  // - no arm link touches anything it is not meant to (see `contact_force`).
  double position_tolerance = 0.01;     // m
  double orientation_tolerance = 0.05;  // rad
  double joint_tolerance = 0.03;        // rad
  double settle_window = 1.0;
  // Contact sensing of the arm's own links (a PR2 feels it through its joint
  // efforts): a contact of an arm link with something other than the robot
  // or the object the arm's gripper is handling, pressing with at least
  // `contact_force` N, is an obstruction when the move is judged, or as soon
  // as it has lasted `contact_time` s during the move (pressing on only
  // shoves the robot and what it touches).
  double contact_force = 1.0;  // N
  double contact_time = 0.2;   // s
  // Early obstruction: a joint whose tracking error (commanded vs measured)
  // exceeds `stall_error` while it hardly moves (|qdot| < `stall_velocity`)
  // for `stall_time` is blocked; waiting for the end of the move would only
  // press harder against whatever blocks it.
  double stall_error = 0.12;
  double stall_velocity = 0.05;
  double stall_time = 0.25;
  // A joint's top speed is what its servo's force limit can hold against the
  // joint's damping (forcerange / damping); a move is planned to ask at most
  // this fraction of it, so the arm can follow its trajectory.
  double speed_fraction = 0.8;
};

enum class MotionOutcome { kReached, kObstructed };

// Why a move was obstructed.
enum class ObstructionCause {
  kNone,          // reached
  kStalled,       // a joint stopped far behind its command
  kContact,       // an arm link touched something it is not meant to
  kMissedTarget,  // the settle window ended with the tool or a joint off its target
};
std::string_view ObstructionCauseName(ObstructionCause cause);  // "stalled", "contact", "missed_target"

// One contact of an arm link, as the arm's contact sensing reports it: the
// arm's body, the other geom's body (its geom when the body has no name),
// and the normal force (mj_contactForce), summed over the pair's contacts.
struct ArmContact {
  std::string link;
  std::string other;
  double force = 0.0;    // N
  bool movable = false;  // `other` is not welded to the world (an object, not furniture)
};

struct MotionReport {
  MotionOutcome outcome = MotionOutcome::kReached;
  double requested_duration = 0.0;  // s, as asked by MoveTo (actions.md §3 timing)
  double planned_duration = 0.0;    // s, the trajectory's length (longer when the joints could not go faster)
  double time_taken = 0.0;          // s from the start until reached / obstructed
  // The joint with the largest error when the move ended (or was stopped).
  int worst_joint = 0;  // 0..6, from the shoulder
  std::string worst_joint_name;
  double worst_error = 0.0;  // rad, measured vs goal (reached) or commanded (obstructed)
  ArmJoints goal{};
  ArmJoints final_joints{};
  ObstructionCause cause = ObstructionCause::kNone;
  // The tool frame from the encoders (FK) against the move's target, world
  // frame, when the move ended.
  double tool_position_error = 0.0;     // m
  double tool_orientation_error = 0.0;  // rad
  // The arm-link contacts that obstructed it (the ones present when it
  // ended; empty for a reached move).
  std::vector<ArmContact> contacts;
};

// "the right arm was obstructed: r_forearm_link touches table_1 (35.2 N)",
// "... (r_elbow_flex_joint stalled, 0.150 rad behind)", "... (the tool
// stopped 0.061 m / 0.012 rad from its target, r_elbow_flex_joint off by
// 0.029 rad)": the why of an obstructed move for an outcome's reason.
std::string DescribeObstruction(const MotionReport& report);

// Drives one arm's position servos along joint trajectories and judges each
// move from the robot's own sensing: the arm's joint encoders (through
// forward kinematics on a scratch mjData of its own, with the base pose from
// odometry), and the contact sensing of the arm's links. Reached or
// obstructed as MotionOptions says; an obstructed arm holds where it is and
// stops pushing. Register it with the Stepper; it runs every step.
// What an arm's links may touch during a move. While manipulating, the
// hand handles things (grasps, holds, pushes): whatever it touches that is
// not welded to the world may touch any arm link. While tucking or
// untucking nothing is being handled: a contact of the arm, hand included,
// with an object (anything not welded to the world), however brief,
// obstructs the move at once (a swept bottle must not go unnoticed);
// furniture is judged as always (MotionOptions::contact_time).
enum class ContactRule { kHandMayHandle, kTouchNothing };

class ArmController : public Controller {
 public:
  ArmController(const mjModel* model, ArmLayout arm, MotionOptions options = {});

  // For the moves started from now on; kHandMayHandle until set.
  void set_contact_rule(ContactRule rule) { contact_rule_ = rule; }
  ContactRule contact_rule() const { return contact_rule_; }

  // Starts a move from the arm's current joints to `goal`, now (data->time),
  // lasting `duration` s, or longer when a joint would have to move faster
  // than its servo can drive it (see MotionOptions::speed_fraction): a tool
  // move of a few centimetres can need a large joint move. Continuous joints
  // take the short way round. Replaces any current move. Returns the planned
  // duration. Throws std::invalid_argument for a goal or duration that is not
  // a finite number (a caller's bug: it would blow up the simulation).
  //
  // `X_WTool_target`: the tool pose the move is for, in world (the base pose
  // the robot believes, times the target in the base frame); without it, the
  // forward kinematics of `goal` with the base and torso where they are now.
  double MoveTo(const mjData* data, const ArmJoints& goal, double duration,
                const std::optional<Pose>& X_WTool_target = std::nullopt);
  // A move through `waypoints` (the last is the goal; the arm's current
  // joints are the start), one straight joint-space segment after the other,
  // each eased from rest to rest so the arm stays on the segment the planner
  // checked (ArmPlanner). Each segment lasts `duration` times its largest
  // joint change over the straight path's (start to last waypoint): a detour
  // goes at the pace the straight move would have had, and each segment is
  // lengthened to what the arm can follow. One waypoint is MoveTo. Judged like MoveTo, once, at the
  // end (the stall and contact checks run throughout). Throws
  // std::invalid_argument for no waypoints or a non-finite value.
  double MoveAlong(const mjData* data, std::span<const ArmJoints> waypoints, double duration,
                   const std::optional<Pose>& X_WTool_target = std::nullopt);
  // The shortest duration the arm can follow from `start` to `goal`.
  double FeasibleDuration(const ArmJoints& start, const ArmJoints& goal) const;
  // Holds the arm at its current joints (no move in progress).
  void Hold(const mjData* data);

  bool moving() const { return phase_ == Phase::kMoving || phase_ == Phase::kSettling; }
  // The report of the last finished move; nullopt while one is in progress or
  // before the first.
  const std::optional<MotionReport>& report() const { return report_; }
  const ArmLayout& arm() const { return arm_; }
  // The servo targets currently commanded.
  const ArmJoints& command() const { return command_; }
  // X_WTool by forward kinematics from `joints`, with the base (odometry)
  // and torso joints as in `data`; nothing else of `data` is read.
  Pose ToolPose(const mjData* data, const ArmJoints& joints) const;
  // The arm-link contacts in `data` that the arm is not meant to make, at
  // least MotionOptions::contact_force each (see there).
  std::vector<ArmContact> ForeignContacts(const mjModel* model, const mjData* data) const;

  void Update(const mjModel* model, mjData* data) override;
  // Senses the arm links' contacts with their forces (see Controller).
  void AfterStep(const mjModel* model, const mjData* data) override;

 private:
  enum class Phase { kIdle, kMoving, kSettling };
  void Finish(const mjData* data, ObstructionCause cause, int worst, double error,
              std::vector<ArmContact> contacts = {});
  void Command(mjData* data) const;
  double PlannedDuration() const;  // the segments' durations, summed

  const mjModel* model_;
  ArmLayout arm_;
  MotionOptions options_;
  ContactRule contact_rule_ = ContactRule::kHandMayHandle;
  // Forward kinematics: the joints (qpos addresses) on the tool body's chain
  // to the world, copied from the live state into a scratch mjData.
  std::vector<int> chain_qpos_;
  core::DataPtr scratch_;
  // Per geom: 1 for the arm's links (shoulder pan link down), 2 for the
  // hand (the tool body's subtree: palm and fingers), 0 otherwise.
  std::vector<unsigned char> arm_geom_;
  std::vector<bool> robot_geom_;  // the robot's whole body tree
  Pose X_WTool_target_;
  double foreign_contact_since_ = -1.0;
  std::vector<ArmContact> sensed_contacts_;  // after the last step, while moving
  Phase phase_ = Phase::kIdle;
  JointTrajectory trajectory_;  // the segment being driven
  // The move's segments, back to back; trajectory_ is segments_[segment_].
  std::vector<JointTrajectory> segments_;
  size_t segment_ = 0;
  double requested_duration_ = 0.0;
  std::array<double, kArmDofs> top_speed_{};  // rad/s, infinity when unbounded
  ArmJoints command_{};
  bool has_command_ = false;
  std::array<double, kArmDofs> stall_since_{};
  std::optional<MotionReport> report_;
};

}  // namespace roboflow::control
