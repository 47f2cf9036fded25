#pragma once

#include <optional>
#include <string>

#include <mujoco/mujoco.h>

#include "roboflow/control/controller.h"
#include "roboflow/control/pose.h"
#include "roboflow/control/robot.h"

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
  // Joint tracking tolerance (rad) the arm must be back within, no later than
  // `settle_window` after the move's end (actions.md §3 "Postcondition").
  double joint_tolerance = 0.03;
  double settle_window = 1.0;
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
};

// Drives one arm's position servos along joint trajectories and judges each
// move from the arm's own joint encoders: reached when every joint is within
// tolerance of the goal, obstructed otherwise (then it holds where it is,
// and stops pushing). Register it with the Stepper; it runs every step.
class ArmController : public Controller {
 public:
  ArmController(const mjModel* model, ArmLayout arm, MotionOptions options = {});

  // Starts a move from the arm's current joints to `goal`, now (data->time),
  // lasting `duration` s, or longer when a joint would have to move faster
  // than its servo can drive it (see MotionOptions::speed_fraction): a tool
  // move of a few centimetres can need a large joint move. Continuous joints
  // take the short way round. Replaces any current move. Returns the planned
  // duration. Throws std::invalid_argument for a goal or duration that is not
  // a finite number (a caller's bug: it would blow up the simulation).
  double MoveTo(const mjData* data, const ArmJoints& goal, double duration);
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

  void Update(const mjModel* model, mjData* data) override;

 private:
  enum class Phase { kIdle, kMoving, kSettling };
  void Finish(const mjData* data, MotionOutcome outcome, int worst, double error);
  void Command(mjData* data) const;

  ArmLayout arm_;
  MotionOptions options_;
  Phase phase_ = Phase::kIdle;
  JointTrajectory trajectory_;
  double requested_duration_ = 0.0;
  std::array<double, kArmDofs> top_speed_{};  // rad/s, infinity when unbounded
  ArmJoints command_{};
  bool has_command_ = false;
  std::array<double, kArmDofs> stall_since_{};
  std::optional<MotionReport> report_;
};

}  // namespace roboflow::control
