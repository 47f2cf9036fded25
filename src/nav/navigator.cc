#include "roboflow/nav/navigator.h"

#include <cmath>

#include <fmt/format.h>

namespace roboflow::nav {
namespace {

// The default time limit leaves room for tracking, braking and settling on top
// of the planned trajectory, and for one or two detours after replanning.
constexpr double kTimeLimitFactor = 2.0;
constexpr double kTimeLimitSlack = 10.0;
// Joint tolerance (rad) within which an arm counts as tucked already: the arm
// controller's own reach tolerance.
constexpr double kTuckedTolerance = 0.03;

nlohmann::json PoseJson(const Pose2d& pose) { return nlohmann::json::array({pose.x, pose.y, pose.yaw}); }

std::vector<control::ArmLayout> ModelArms(const mjModel* model) {
  control::RobotLayout robot;
  try {
    robot = control::ResolveRobot(model);
  } catch (const control::RobotModelError& error) {
    throw NavConfigError(fmt::format("cannot tuck the arms: {}", error.what()));
  }
  std::vector<control::ArmLayout> arms;
  if (robot.right_arm) arms.push_back(*robot.right_arm);
  if (robot.left_arm) arms.push_back(*robot.left_arm);
  return arms;
}

}  // namespace

std::string_view ToString(NavOutcome outcome) {
  switch (outcome) {
    case NavOutcome::kRunning:
      return "running";
    case NavOutcome::kSuccess:
      return "success";
    case NavOutcome::kNoPath:
      return "no_path";
    case NavOutcome::kBlocked:
      return "blocked";
    case NavOutcome::kTimeout:
      return "timeout";
  }
  return "running";
}

nlohmann::json ToJson(const NavReport& report) {
  return {{"outcome", ToString(report.outcome)},
          {"message", report.message},
          {"start", PoseJson(report.start)},
          {"goal", PoseJson(report.goal)},
          {"final_pose", PoseJson(report.final_pose)},
          {"start_time", report.start_time},
          {"end_time", report.end_time},
          {"time_limit", report.time_limit},
          {"planned_length", report.planned_length},
          {"last_plan_length", report.last_plan_length},
          {"driven_length", report.driven_length},
          {"plans", report.plans},
          {"replans", report.replans},
          {"expansions", report.expansions},
          {"scans", report.scans},
          {"laser_cells", report.laser_cells},
          {"final_position_error", report.final_position_error},
          {"final_yaw_error", report.final_yaw_error},
          {"arms_tucked", report.arms_tucked},
          {"backed_off", report.backed_off},
          {"back_off_reason", report.back_off_reason}};
}

control::ArmJoints TuckedArmJoints(control::Arm arm) {
  if (arm == control::Arm::kRight) {
    return {-0.023593, 1.1072800, -1.5566882, -2.124408, -1.4175, -1.8417, 0.21436};
  }
  return {0.06024, 1.248526, 1.789070, -1.683386, -1.7343417, -0.0962141, -0.0864407};
}

std::vector<TuckStage> PlanTuck(bool has_right, bool has_left, const control::ArmJoints& right,
                                const control::ArmJoints& left, double tolerance) {
  using control::Arm;
  auto near = [tolerance](const control::ArmJoints& a, const control::ArmJoints& b) {
    for (int j = 0; j < control::kArmDofs; ++j) {
      if (std::abs(WrapAngle(a[j] - b[j])) > tolerance) return false;
    }
    return true;
  };
  // Intermediate poses of pr2_tuck_arms (S8): the right arm lifted, and both
  // arms' clear (untucked) poses.
  const control::ArmJoints right_up = {-0.4, 0.0, 0.0, -2.05, 0.0, -0.1, 0.0};
  const control::ArmJoints right_clear = {-0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0};
  const control::ArmJoints left_clear = {0.4, 1.0, 0.0, -2.05, 0.0, -0.1, 0.0};
  // S8 takes the right arm through an "approach" pose (0.039, 1.1072, 0,
  // -2.067, -1.231, -1.998, 0.369) into the tucked pose, but in the
  // primitive-geom model its upper arm capsule already presses 8.5 mm into
  // the tucked left wrist there and the arm jams on the way. This pose
  // (upper arm rolled and wrist flexed first, from the clear pose) was found
  // by searching the 3^7 mixes of the clear, approach and tucked joint
  // values for straight joint paths clear -> pose -> tucked without contact.
  const control::ArmJoints right_approach = {-0.4, 1.0, -1.5566882, -2.05, 0.0, -1.998, 0.0};
  const bool right_tucked = !has_right || near(right, TuckedArmJoints(Arm::kRight));
  const bool left_tucked = !has_left || near(left, TuckedArmJoints(Arm::kLeft));
  std::vector<TuckStage> stages;
  if (has_right != has_left) {
    if (has_right && !right_tucked) stages.push_back({Arm::kRight, TuckedArmJoints(Arm::kRight), "tucked"});
    if (has_left && !left_tucked) stages.push_back({Arm::kLeft, TuckedArmJoints(Arm::kLeft), "tucked"});
    return stages;
  }
  if (!has_right) return stages;
  if (!left_tucked) {
    stages.push_back({Arm::kRight, right_up, "up"});
    stages.push_back({Arm::kLeft, left_clear, "clear"});
    stages.push_back({Arm::kLeft, TuckedArmJoints(Arm::kLeft), "tucked"});
    stages.push_back({Arm::kRight, right_clear, "clear"});
  }
  if (!left_tucked || !right_tucked) {
    if (left_tucked) stages.push_back({Arm::kRight, right_clear, "clear"});
    stages.push_back({Arm::kRight, right_approach, "approach"});
    stages.push_back({Arm::kRight, TuckedArmJoints(Arm::kRight), "tucked"});
  }
  return stages;
}

std::vector<TuckStage> ReverseTuck(const std::vector<TuckStage>& done, const control::ArmJoints& right_start,
                                   const control::ArmJoints& left_start) {
  std::vector<TuckStage> reversed;
  for (size_t i = done.size(); i-- > 0;) {
    const control::Arm arm = done[i].arm;
    TuckStage back{arm, arm == control::Arm::kRight ? right_start : left_start, "start"};
    for (size_t j = 0; j < i; ++j) {
      if (done[j].arm == arm) back = {arm, done[j].goal, done[j].pose};
    }
    reversed.push_back(back);
  }
  return reversed;
}

Navigator::Navigator(const mjModel* model, const StaticMap& map, const BaseLayout& base, const Pose2d& goal,
                     NavigatorOptions options, std::vector<control::ArmController*> arms)
    : map_(&map),
      base_(base),
      goal_(goal),
      options_(std::move(options)),
      arms_(std::move(arms)),
      cspace_(map.grid.spec(), options_.footprint, options_.cspace),
      planner_(options_.planner),
      local_(map, options_.local),
      checker_(map, options_.footprint, &local_.grid()),
      laser_(model, base.robot_body, options_.laser),
      follower_(base, options_.follower),
      combined_(map.grid.spec()) {
  if (options_.tuck_arms && arms_.empty()) {
    for (const control::ArmLayout& arm : ModelArms(model)) {
      owned_arms_.push_back(std::make_unique<control::ArmController>(model, arm));
      arms_.push_back(owned_arms_.back().get());
    }
  }
  report_.goal = goal;
}

Navigator::~Navigator() = default;

void Navigator::Begin(mjData* data) {
  report_.start = base_.Pose(data);
  report_.start_time = data->time;
  report_.time_limit = options_.time_limit.value_or(0.0);
  last_position_ = report_.start.position();
  StartTuck(data);
}

void Navigator::StartTuck(mjData* data) {
  tuck_plan_.clear();
  if (options_.tuck_arms) {
    const control::ArmController* right = ArmFor(control::Arm::kRight);
    const control::ArmController* left = ArmFor(control::Arm::kLeft);
    if (right) joints_at_start_[0] = control::ReadArmJoints(data, right->arm());
    if (left) joints_at_start_[1] = control::ReadArmJoints(data, left->arm());
    tuck_plan_ = PlanTuck(right != nullptr, left != nullptr, joints_at_start_[0], joints_at_start_[1],
                          kTuckedTolerance);
  }
  // Arms already tucked (the usual case between two navigations) need no move.
  report_.arms_tucked = options_.tuck_arms && tuck_plan_.empty();
  if (!tuck_plan_.empty()) {
    tuck_stage_ = 0;
    ArmFor(tuck_plan_[0].arm)->MoveTo(data, tuck_plan_[0].goal, options_.tuck_duration);
    phase_ = Phase::kTucking;
  } else {
    phase_ = Phase::kPlanning;
  }
}

bool Navigator::StartTuckRecovery(mjData* data, const std::string& obstruction) {
  if (recovery_used_ || options_.back_off_distance <= 0.0) return false;
  recovery_used_ = true;
  // Room behind: the straight move back keeps the footprint off the map and
  // off what the laser has seen, checked at 5 cm steps.
  const Pose2d X_MB = base_.Pose(data);
  const Eigen::Vector2d back(-std::cos(X_MB.yaw), -std::sin(X_MB.yaw));
  const int checks = std::max(1, static_cast<int>(std::ceil(options_.back_off_distance / 0.05)));
  for (int k = 1; k <= checks; ++k) {
    const double along = options_.back_off_distance * k / checks;
    const Pose2d pose{X_MB.x + along * back.x(), X_MB.y + along * back.y(), X_MB.yaw};
    if (!checker_.PoseFree(pose, 0.0)) return false;
  }
  report_.back_off_reason = obstruction;
  // Undo: every move made so far (the obstructed one included, which holds
  // where it stuck), last first, each arm back to where it was before it.
  undo_plan_ = ReverseTuck({tuck_plan_.begin(), tuck_plan_.begin() + static_cast<long>(tuck_stage_) + 1},
                           joints_at_start_[0], joints_at_start_[1]);
  undo_stage_ = 0;
  ArmFor(undo_plan_[0].arm)->MoveTo(data, undo_plan_[0].goal, options_.tuck_duration);
  phase_ = Phase::kUndoingTuck;
  return true;
}

control::ArmController* Navigator::ArmFor(control::Arm arm) const {
  for (control::ArmController* controller : arms_) {
    if (controller->arm().arm == arm) return controller;
  }
  return nullptr;
}

void Navigator::Sense(const mjModel* model, const mjData* data) {
  last_scan_ = laser_.Scan(model, data);
  if (local_.Integrate(*last_scan_) > 0) local_changed_ = true;
  checker_.LocalChanged();
  report_.scans = laser_.scans();
}

bool Navigator::PlanFrom(const Pose2d& start, PlanResult* result) {
  const auto& fixed = map_->grid.cells();
  const auto& seen = local_.grid().cells();
  auto& cells = combined_.cells();
  for (size_t i = 0; i < cells.size(); ++i) cells[i] = (fixed[i] != 0 || seen[i] != 0) ? 1 : 0;
  cspace_.Rebuild(combined_);
  checker_.LocalChanged();
  *result = planner_.Plan(cspace_, checker_, start, goal_);
  ++report_.plans;
  report_.expansions += result->expansions;
  if (result->status != PlanStatus::kFound) return false;
  path_ = result->path;
  margins_ = result->margins;
  escapes_start_ = result->escapes_start;
  report_.last_plan_length = path_.Length();
  return true;
}

bool Navigator::RemainingPathBlocked(const Pose2d& X_MB) const {
  const auto& points = path_.waypoints;
  if (points.size() < 2) return false;
  const size_t next = std::min(points.size() - 1, static_cast<size_t>(follower_.segment()) + 1);
  Pose2d from = X_MB;
  from.yaw = UnwrapNear(X_MB.yaw, points[next].yaw);
  // The way out of a start closer to something than the margins allow was
  // checked to never come closer; the margins would call it blocked.
  const bool escaping = escapes_start_ && next == 1;
  if (!escaping && !checker_.SegmentFreeOfLocal(from, points[next], margins_)) return true;
  for (size_t k = next; k + 1 < points.size(); ++k) {
    if (!checker_.SegmentFreeOfLocal(points[k], points[k + 1], margins_)) return true;
  }
  return false;
}

void Navigator::Finish(const mjData* data, NavOutcome outcome, std::string message) {
  phase_ = Phase::kDone;
  report_.outcome = outcome;
  report_.message = std::move(message);
  report_.end_time = data->time;
  report_.final_pose = base_.Pose(data);
  report_.final_position_error = (report_.final_pose.position() - goal_.position()).norm();
  report_.final_yaw_error = WrapAngle(goal_.yaw - report_.final_pose.yaw);
  report_.laser_cells = local_.marked();
  report_.scans = laser_.scans();
  if (outcome != NavOutcome::kSuccess) follower_.Stop(data);
}

void Navigator::Update(const mjModel* model, mjData* data) {
  if (phase_ == Phase::kStart) Begin(data);
  for (auto& arm : owned_arms_) arm->Update(model, data);
  if (phase_ == Phase::kDone) {
    follower_.Update(model, data);
    return;
  }
  const Pose2d X_MB = base_.Pose(data);
  report_.driven_length += (X_MB.position() - last_position_).norm();
  last_position_ = X_MB.position();
  if (options_.use_laser && laser_.Due(data->time)) Sense(model, data);

  if (phase_ == Phase::kTucking) {
    const control::ArmController* arm = ArmFor(tuck_plan_[tuck_stage_].arm);
    if (!arm->moving()) {
      const auto& motion = arm->report();
      if (motion && motion->outcome == control::MotionOutcome::kObstructed) {
        const std::string obstruction = fmt::format(
            "the {} arm was obstructed tucking (stage {} of {}, to its {} pose; {} off by {:.3f} rad)",
            control::ArmName(arm->arm().arm), tuck_stage_ + 1, tuck_plan_.size(),
            tuck_plan_[tuck_stage_].pose, motion->worst_joint_name, motion->worst_error);
        if (StartTuckRecovery(data, obstruction)) {
          follower_.Update(model, data);
          return;
        }
        Finish(
            data, NavOutcome::kBlocked,
            fmt::format("the {} arm could not tuck (stage {} of {}, to its {} pose): obstructed ({} off by "
                        "{:.3f} rad)",
                        control::ArmName(arm->arm().arm), tuck_stage_ + 1, tuck_plan_.size(),
                        tuck_plan_[tuck_stage_].pose, motion->worst_joint_name, motion->worst_error));
        follower_.Update(model, data);
        return;
      }
      if (++tuck_stage_ < tuck_plan_.size()) {
        const TuckStage& next = tuck_plan_[tuck_stage_];
        ArmFor(next.arm)->MoveTo(data, next.goal, options_.tuck_duration);
      } else {
        report_.arms_tucked = true;
        phase_ = Phase::kPlanning;
      }
    }
  }

  if (phase_ == Phase::kUndoingTuck) {
    const control::ArmController* arm = ArmFor(undo_plan_[undo_stage_].arm);
    if (!arm->moving()) {
      const auto& motion = arm->report();
      if (motion && motion->outcome == control::MotionOutcome::kObstructed) {
        Finish(data, NavOutcome::kBlocked,
               fmt::format("{}; undoing the tuck, the {} arm was obstructed too ({} off by {:.3f} rad)",
                           report_.back_off_reason, control::ArmName(arm->arm().arm),
                           motion->worst_joint_name, motion->worst_error));
        follower_.Update(model, data);
        return;
      }
      if (++undo_stage_ < undo_plan_.size()) {
        const TuckStage& next = undo_plan_[undo_stage_];
        ArmFor(next.arm)->MoveTo(data, next.goal, options_.tuck_duration);
      } else {
        const Pose2d from = base_.Pose(data);
        const Pose2d to{from.x - options_.back_off_distance * std::cos(from.yaw),
                        from.y - options_.back_off_distance * std::sin(from.yaw), from.yaw};
        follower_.Follow(Path{{from, to}}, data);
        phase_ = Phase::kBackingOff;
      }
    }
  }
  if (phase_ == Phase::kBackingOff && follower_.state() == FollowerState::kArrived) {
    report_.backed_off = (base_.Pose(data).position() - report_.start.position()).norm();
    StartTuck(data);
  }

  if (phase_ == Phase::kPlanning) {
    PlanResult plan;
    if (!PlanFrom(X_MB, &plan)) {
      Finish(data, NavOutcome::kNoPath, plan.reason);
    } else {
      report_.planned_length = path_.Length();
      follower_.Follow(path_, data);
      if (!options_.time_limit) {
        report_.time_limit = (data->time - report_.start_time) +
                             kTimeLimitFactor * follower_.trajectory().duration() + kTimeLimitSlack;
      }
      phase_ = Phase::kDriving;
    }
  }

  if (phase_ == Phase::kDriving && local_changed_) {
    local_changed_ = false;
    if (RemainingPathBlocked(X_MB)) {
      PlanResult plan;
      ++report_.replans;
      if (!PlanFrom(X_MB, &plan)) {
        Finish(data, NavOutcome::kBlocked,
               fmt::format(
                   "the path to {} is blocked by an obstacle the laser saw and no other path remains: {}",
                   Describe(goal_), plan.reason));
      } else {
        follower_.Follow(path_, data);
      }
    }
  }

  follower_.Update(model, data);
  if (phase_ == Phase::kDriving && follower_.state() == FollowerState::kArrived) {
    Finish(data, NavOutcome::kSuccess, "");
    return;
  }
  if (phase_ != Phase::kDone && report_.time_limit > 0.0 &&
      data->time - report_.start_time > report_.time_limit) {
    Finish(data, NavOutcome::kTimeout,
           fmt::format("the goal {} was not reached within {:.1f} s (still {:.3f} m away)", Describe(goal_),
                       report_.time_limit, (base_.Pose(data).position() - goal_.position()).norm()));
  }
}

}  // namespace roboflow::nav
