#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "roboflow/control/arm_motion.h"
#include "roboflow/control/controller.h"
#include "roboflow/control/robot.h"
#include "roboflow/nav/collision.h"
#include "roboflow/nav/cspace.h"
#include "roboflow/nav/follower.h"
#include "roboflow/nav/laser.h"
#include "roboflow/nav/local_layer.h"
#include "roboflow/nav/planner.h"
#include "roboflow/nav/robot_base.h"
#include "roboflow/nav/static_map.h"

namespace roboflow::nav {

// How a navigation ended (language.md: navigate.success, or navigate.failure
// for no path, path blocked, not reached in time).
enum class NavOutcome {
  kRunning,
  kSuccess,  // within tolerance of the goal and at rest
  kNoPath,   // no path at the start (goal unreachable on what the robot knew then)
  kBlocked,  // the path got blocked on the way (laser) and no other path remained,
             // or an arm could not tuck (obstructed)
  kTimeout,  // not reached within the time limit
};
// "running", "success", "no_path", "blocked", "timeout".
std::string_view ToString(NavOutcome outcome);

// Everything the trace records about one navigation.
struct NavReport {
  NavOutcome outcome = NavOutcome::kRunning;
  std::string message;  // why it failed; empty on success
  Pose2d start;
  Pose2d goal;
  Pose2d final_pose;
  double start_time = 0.0;  // simulated seconds (d->time)
  double end_time = 0.0;
  double time_limit = 0.0;
  double planned_length = 0.0;  // m, the first plan
  double last_plan_length = 0.0;
  double driven_length = 0.0;  // m, odometry
  int plans = 0;
  int replans = 0;
  std::int64_t expansions = 0;  // A* states, all plans
  int scans = 0;
  int laser_cells = 0;                // local obstacle cells marked at the end
  double final_position_error = 0.0;  // m
  double final_yaw_error = 0.0;       // rad, wrapped
  bool arms_tucked = false;
  // How far the base backed off to make room for the arms (0 when the first
  // tuck went through) and why.
  double backed_off = 0.0;
  std::string back_off_reason;

  double duration() const { return end_time - start_time; }
};

nlohmann::json ToJson(const NavReport& report);

// The PR2 tucked arm pose (fact table S8, pr2_tuck_arms), shoulder out.
control::ArmJoints TuckedArmJoints(control::Arm arm);

// One arm move of a tuck.
struct TuckStage {
  control::Arm arm = control::Arm::kRight;
  control::ArmJoints goal{};
  const char* pose = "tucked";  // the goal's name, for messages: up, clear, approach, tucked
};
// The arm moves that tuck both arms without the arms meeting, after the
// pr2_tuck_arms action (S8): unless the left arm is tucked already, the right
// arm lifts out of the way and the left arm clears (its untucked pose) and
// tucks; then the right arm clears, passes an intermediate pose (S8's own
// approach pose collides in this model, see navigator.cc) and tucks. Arms
// already tucked (within `tolerance` rad on every joint) are left alone; a
// model with one arm tucks it directly.
std::vector<TuckStage> PlanTuck(bool has_right, bool has_left, const control::ArmJoints& right,
                                const control::ArmJoints& left, double tolerance = 0.03);

// The moves that undo `done` (a prefix of a PlanTuck plan, or all of it),
// last first: each arm back to where it was before that move (the previous
// goal of the same arm, else its joints at the start). Used to back out of
// an obstructed tuck and to untuck after driving.
std::vector<TuckStage> ReverseTuck(const std::vector<TuckStage>& done, const control::ArmJoints& right_start,
                                   const control::ArmJoints& left_start);

struct NavigatorOptions {
  Footprint footprint;  // PR2 base: 0.668 m square about base_footprint
  CSpaceOptions cspace;
  PlannerOptions planner;
  FollowerOptions follower;
  LaserOptions laser;
  LocalLayerOptions local;
  // Without the laser the robot drives blind on the static map.
  bool use_laser = true;
  // Seconds of simulated time from the navigator's first step; default: the
  // time spent tucking + the first plan's trajectory time x 2 + 10 s.
  std::optional<double> time_limit;
  // Tuck both arms (S8 pose, PlanTuck's moves) before driving, through
  // control::ArmController moves that detect obstruction from the arm
  // encoders; skipped when every arm joint is already within 0.03 rad of the
  // tucked pose.
  bool tuck_arms = true;
  double tuck_duration = 1.0;  // s per move, stretched by the arm controller if too fast
  // When an arm is obstructed while tucking (standing close to a table, the
  // arms sweep into it), the navigator undoes the tuck moves made so far in
  // reverse order, drives the base straight back by this much (only if the
  // static map and what the laser saw leave that room) and tucks again,
  // once. 0 turns the recovery off: the first obstruction ends the
  // navigation as blocked.
  double back_off_distance = 0.3;  // m
};

// One navigate procedure as a control::Controller: register it with the
// stepping loop and step until done(). It scans the base laser at its rate,
// tucks the arms, plans on the static map plus what the laser has seen,
// drives the plan with a PathFollower, replans when a laser obstacle blocks
// the remaining path, and ends with a NavReport. After it is done it keeps
// braking / holding the base for as long as it is still registered.
//
// Arm tucking: by default the navigator makes its own ArmControllers for the
// arms the model has and updates them itself. A caller that already runs
// ArmControllers for the arms (registered in the same stepper) passes them
// instead, so that only one controller ever commands an arm.
class Navigator : public control::Controller {
 public:
  // Throws NavConfigError (bad options, no laser site).
  Navigator(const mjModel* model, const StaticMap& map, const BaseLayout& base, const Pose2d& goal,
            NavigatorOptions options = {}, std::vector<control::ArmController*> arms = {});
  ~Navigator() override;

  void Update(const mjModel* model, mjData* data) override;

  bool done() const { return report_.outcome != NavOutcome::kRunning; }
  const NavReport& report() const { return report_; }
  // The plan being driven (empty before the first plan).
  const Path& path() const { return path_; }
  const LocalObstacleLayer& local_layer() const { return local_; }
  const std::optional<LaserScan>& last_scan() const { return last_scan_; }
  const PathFollower& follower() const { return follower_; }

 private:
  enum class Phase { kStart, kTucking, kUndoingTuck, kBackingOff, kPlanning, kDriving, kDone };
  void Begin(mjData* data);
  control::ArmController* ArmFor(control::Arm arm) const;
  void Sense(const mjModel* model, const mjData* data);
  bool PlanFrom(const Pose2d& start, PlanResult* result);
  bool RemainingPathBlocked(const Pose2d& X_MB) const;
  void Finish(const mjData* data, NavOutcome outcome, std::string message);
  // After an obstructed tuck stage: undo, back off, tuck again; false when
  // the recovery is off or was used already (the caller then finishes).
  bool StartTuckRecovery(mjData* data, const std::string& obstruction);
  void StartTuck(mjData* data);

  const StaticMap* map_;
  BaseLayout base_;
  Pose2d goal_;
  NavigatorOptions options_;
  std::vector<control::ArmController*> arms_;
  std::vector<std::unique_ptr<control::ArmController>> owned_arms_;
  std::vector<TuckStage> tuck_plan_;
  size_t tuck_stage_ = 0;
  std::vector<TuckStage> undo_plan_;  // the tuck moves made so far, reversed
  size_t undo_stage_ = 0;
  std::array<control::ArmJoints, 2> joints_at_start_{};  // right, left
  bool recovery_used_ = false;

  ConfigurationSpace cspace_;
  Planner planner_;
  LocalObstacleLayer local_;
  CollisionChecker checker_;
  Laser laser_;
  PathFollower follower_;
  OccupancyGrid combined_;

  Phase phase_ = Phase::kStart;
  bool local_changed_ = false;
  Path path_;
  MarginPolicy margins_;
  bool escapes_start_ = false;  // the path's first segment leaves a too-close start (PlanResult)
  Eigen::Vector2d last_position_ = Eigen::Vector2d::Zero();
  std::optional<LaserScan> last_scan_;
  NavReport report_;
};

}  // namespace roboflow::nav
