#pragma once

#include <optional>
#include <random>
#include <span>
#include <vector>

#include <mujoco/mujoco.h>

#include "roboflow/control/pose.h"
#include "roboflow/control/robot.h"
#include "roboflow/core/mujoco.h"

namespace roboflow::control {

struct IkOptions {
  // Success thresholds (actions.md §3 "Reachable").
  double position_tolerance = 0.01;     // m
  double orientation_tolerance = 0.05;  // rad
  // An attempt stops early once it is this close: residuals well inside the
  // success thresholds so that tracking error still leaves the pose in them.
  double converged_position = 1e-4;     // m
  double converged_orientation = 1e-3;  // rad
  int max_iterations = 60;              // per attempt
  // Attempts: the seed first, then random in-range configurations drawn from
  // the caller's generator.
  int max_attempts = 12;
  // Levenberg-Marquardt damping of the least-squares step (in m^2).
  double damping = 1e-4;
  // Largest joint-space step per iteration (rad), so that one linearisation
  // is not trusted across a large move.
  double max_step = 0.5;
  // Metres of position error worth one radian of orientation error in the
  // combined error the solver minimises.
  double orientation_weight = 0.2;
  // Solutions keep this far inside the joint limits (rad or m) so that a
  // position servo holding them does not press against a limit.
  double limit_margin = 1e-3;
};

struct IkResult {
  bool success = false;            // within tolerances and within joint limits
  ArmJoints joints{};              // the best solution found (also when !success)
  double position_error = 0.0;     // m, |p_target - p_tool|
  double orientation_error = 0.0;  // rad
  bool within_limits = false;
  int iterations = 0;  // summed over attempts
  int attempts = 0;
};

// Damped least squares on mj_jacSite for the arm's tool site, on a scratch
// mjData of its own: the live simulation is never touched. Joint limits are
// enforced every iteration (joints pinned at a limit leave the step, so the
// remaining joints take it up); continuous joints are free and the solution
// is the one nearest the seed. Deterministic: the same inputs and generator
// state give the same result bit for bit.
class IkSolver {
 public:
  IkSolver(const mjModel* model, ArmLayout arm, IkOptions options = {});

  // Target X_WTool in world. `reference` provides every joint other than the
  // arm's (base pose, torso lift, the other arm). Seed: `seed` when given,
  // else the arm's joints in `reference`. A target or seed with a non-finite
  // value (or a zero quaternion) is unreachable: infinite residuals, the
  // arm's current joints, success false.
  IkResult SolveWorld(const mjData* reference, const Pose& X_WTool, const std::optional<ArmJoints>& seed,
                      std::mt19937_64& rng);
  // Target X_BaseTool in the robot base frame (RobotLayout::base_body).
  IkResult SolveInBase(const mjData* reference, const Pose& X_BaseTool, const std::optional<ArmJoints>& seed,
                       std::mt19937_64& rng);

  // Forward kinematics on the scratch data: X_WTool for `joints` with the
  // other joints of `reference`.
  Pose ForwardKinematics(const mjData* reference, const ArmJoints& joints);
  // X_WBase of `reference`.
  Pose BasePose(const mjData* reference);

  const ArmLayout& arm() const { return arm_; }
  const IkOptions& options() const { return options_; }

 private:
  struct Attempt;
  void LoadReference(const mjData* reference);
  void SetArm(const ArmJoints& q);
  Attempt Descend(const Pose& X_WTool, ArmJoints q);
  ArmJoints RandomConfiguration(std::mt19937_64& rng) const;

  const mjModel* model_;
  ArmLayout arm_;
  IkOptions options_;
  int base_body_ = 0;
  core::DataPtr scratch_;
  std::vector<mjtNum> jacp_;
  std::vector<mjtNum> jacr_;
};

// One step of an action to check: a tool pose in the base frame and the
// demonstrated joints, if any, to seed IK with.
struct ReachTarget {
  Pose X_BaseTool;
  std::optional<ArmJoints> seed;
};

struct ReachabilityReport {
  bool all_reachable = false;
  int first_unreachable = -1;   // index into the targets, -1 when all are reachable
  std::vector<IkResult> steps;  // one per target, for the trace
};

// Solves every target before any motion (actions.md §3 step 2). A target
// without a demonstrated seed is seeded with the previous target's solution
// (the first with the arm's current joints), so consecutive steps stay in one
// IK branch and the motion between them stays short.
ReachabilityReport CheckReachability(IkSolver& solver, const mjData* reference,
                                     std::span<const ReachTarget> targets, std::mt19937_64& rng);

}  // namespace roboflow::control
