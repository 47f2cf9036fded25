// navigate on the simulated PR2: drive, then untuck (docs/procedures.md).

#include "roboflow/procedures/navigate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

#include <fmt/format.h>

#include "roboflow/procedures/outputs.h"
#include "roboflow/procedures/trace_json.h"

namespace roboflow::procedures {
namespace {

using interpreter::RunStatus;
using nlohmann::json;

// Slack on top of what an arm move needs before its controller reports;
// reaching it is a bug, reported as an error.
constexpr double kCommandSlack = 5.0;  // s
// Each stage of untucking after a drive, like the navigator's tucking
// (stretched by the arm controller when a joint cannot go that fast).
constexpr double kUntuckDuration = 2.0;  // s
// The space the arms keep out of while untucking: above every furniture top
// in reach, up to this height. The robot knows where the furniture stands
// (its map), not what stands on it, so it keeps its arms out of where
// objects could be: a 22 cm bottle 15 cm from the table's edge was swept
// off by the left arm swinging from tucked to its clear pose.
constexpr double kKeepOutHeight = 0.3;  // m above the top
// The boxes stop this far inside the top's edges: the arms' clear
// (untucked) pose holds the fingertips 3 cm over a table's near edge when
// the robot stands at it, and a box that held the goal itself could not be
// planned into.
constexpr double kKeepOutInset = 0.08;  // m
constexpr double kKeepOutReach = 1.5;   // m from the base: furniture further away is out of the arms' reach

// The keep-out boxes over the furniture tops near the base, nearest first
// (the planner models as many as it has spare geoms for).
std::vector<control::BoxObstacle> KeepOutOverFurniture(const world::ComposedWorld& world,
                                                       const control::Pose& X_WB) {
  std::vector<std::pair<double, control::BoxObstacle>> boxes;
  for (const world::SurfaceEntry& surface : world.index.surfaces) {
    const world::SurfaceGeometry& g = surface.geometry;
    if (surface.reserved || g.enclosed || world.index.FindDrawer(g.name) != nullptr) continue;
    if (g.half[0] <= kKeepOutInset || g.half[1] <= kKeepOutInset) continue;
    const double c = std::cos(g.frame.yaw), s = std::sin(g.frame.yaw);
    const Eigen::Vector3d center(g.frame.x + c * g.center[0] - s * g.center[1],
                                 g.frame.y + s * g.center[0] + c * g.center[1], g.top_z + kKeepOutHeight / 2);
    const double distance = (center.head<2>() - X_WB.p.head<2>()).norm() - std::hypot(g.half[0], g.half[1]);
    if (distance > kKeepOutReach) continue;
    control::BoxObstacle box;
    box.name = fmt::format("the space over {}", g.name);
    box.X_WO.p = center;
    box.X_WO.q = Eigen::Quaterniond(Eigen::AngleAxisd(g.frame.yaw, Eigen::Vector3d::UnitZ()));
    box.half_extents =
        Eigen::Vector3d(g.half[0] - kKeepOutInset, g.half[1] - kKeepOutInset, kKeepOutHeight / 2);
    boxes.emplace_back(distance, std::move(box));
  }
  std::stable_sort(boxes.begin(), boxes.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<control::BoxObstacle> result;
  for (auto& [distance, box] : boxes) result.push_back(std::move(box));
  return result;
}

// Tucking and untucking touch nothing (control::ContactRule): set on both
// arms for a navigation, back to handling things after it, however it ends.
class TouchNothingWhile {
 public:
  explicit TouchNothingWhile(SimRobot& robot) : robot_(robot) { Set(control::ContactRule::kTouchNothing); }
  ~TouchNothingWhile() { Set(control::ContactRule::kHandMayHandle); }
  TouchNothingWhile(const TouchNothingWhile&) = delete;
  TouchNothingWhile& operator=(const TouchNothingWhile&) = delete;

 private:
  void Set(control::ContactRule rule) {
    for (actions::Arm arm : {actions::Arm::kRight, actions::Arm::kLeft}) {
      if (control::ArmController* controller = robot_.FindArm(arm)) controller->set_contact_rule(rule);
    }
  }
  SimRobot& robot_;
};

}  // namespace

Navigation::Navigation(SimRobot& robot, std::vector<Eigen::Vector2d> cover)
    : robot_(robot), cover_(std::move(cover)) {}

Navigation::~Navigation() {
  // The stepper does not own its controllers; detach before this one goes.
  if (navigator_) robot_.RemoveController(navigator_.get());
}

std::string Navigation::Navigate(double x, double y, double yaw, json& d) {
  mj_forward(robot_.model(), robot_.data());
  if (!base_) base_ = nav::ResolveBase(robot_.model(), robot_.data());
  CoverGoal(Eigen::Vector2d(x, y));
  std::array<std::optional<control::ArmJoints>, 2> before;  // the arms as they were before tucking
  for (actions::Arm arm : {actions::Arm::kRight, actions::Arm::kLeft}) {
    if (const control::ArmController* controller = robot_.FindArm(arm))
      before[arm == actions::Arm::kRight ? 0 : 1] = control::ReadArmJoints(robot_.data(), controller->arm());
  }
  const TouchNothingWhile touch_nothing(robot_);
  const nav::NavReport& report = Drive(x, y, yaw, d);
  d["navigation"] = nav::ToJson(report);
  d["path_length"] = Round(report.planned_length, 4);
  // The arms are tucked only for driving: once the base stands, they go
  // back to where they were, so that the next manipulation starts from the
  // pose the robot had (a tucked arm swung up to a table hits its edge).
  json untuck = json::array();
  std::optional<std::string> obstructed;
  if (report.arms_tucked) obstructed = Untuck(before, untuck);
  d["untuck"] = untuck;
  if (report.outcome == nav::NavOutcome::kSuccess && !obstructed) return std::string(output::kSuccess);
  if (report.outcome == nav::NavOutcome::kSuccess) {
    d["failed_check"] = failed_check::kUntuck;
    d["reason"] = *obstructed;
    return std::string(output::kFailure);
  }
  d["failed_check"] = std::string(nav::ToString(report.outcome));
  d["reason"] = report.message;
  return std::string(output::kFailure);
}

void Navigation::CoverGoal(const Eigen::Vector2d& goal) {
  // The map covers the furniture, the robot and every place the program
  // may drive to: the scenario's locations and this goal (a pose goal out
  // in the open rebuilds it), each padded by the map's margin, so that a
  // goal away from all furniture is not off the map.
  if (map_ && map_->grid.spec().Contains(map_->grid.spec().CellOf(goal))) return;
  nav::StaticMapOptions map_options;
  map_options.cover = cover_;
  map_goals_.push_back(goal);
  map_options.cover.insert(map_options.cover.end(), map_goals_.begin(), map_goals_.end());
  map_ = nav::BuildStaticMap(robot_.model(), robot_.data(), base_->robot_body, map_options);
}

const nav::NavReport& Navigation::Drive(double x, double y, double yaw, json& d) {
  if (navigator_) robot_.RemoveController(navigator_.get());
  std::vector<control::ArmController*> arms;
  for (actions::Arm arm : {actions::Arm::kRight, actions::Arm::kLeft}) {
    if (control::ArmController* controller = robot_.FindArm(arm)) arms.push_back(controller);
  }
  navigator_ = std::make_unique<nav::Navigator>(robot_.model(), *map_, *base_, nav::Pose2d{x, y, yaw},
                                                nav::NavigatorOptions{}, arms);
  // It stays registered after it is done and holds the base there until
  // the next navigation replaces it.
  robot_.AddController(navigator_.get());
  d["goal"] = {Round(x), Round(y), Round(yaw)};
  // The navigator ends itself (its own time limit): no timeout here.
  robot_.Advance([&] { return navigator_->done(); }, std::numeric_limits<double>::infinity());
  return navigator_->report();
}

std::optional<std::string> Navigation::Untuck(const std::array<std::optional<control::ArmJoints>, 2>& before,
                                              json& stages) {
  // The reverse of the navigator's tuck plan (pr2_tuck_arms, fact table S8,
  // as src/nav/navigator.cc stages it): the tucked arms cross in front of
  // the body, so the right arm comes out through its approach and clear
  // poses and is lifted, the left arm goes to its clear pose, and only then
  // both go back to where they were. Straight joint paths between tucked
  // and untucked poses jam the arms into each other.
  control::ArmController* right = robot_.FindArm(actions::Arm::kRight);
  control::ArmController* left = robot_.FindArm(actions::Arm::kLeft);
  if (right == nullptr || left == nullptr || !before[0] || !before[1]) return std::nullopt;
  const std::vector<nav::TuckStage> plan =
      nav::ReverseTuck(nav::PlanTuck(true, true, *before[0], *before[1]), *before[0], *before[1]);
  const std::vector<control::BoxObstacle> keep_out = KeepOutOverFurniture(robot_.world(), robot_.BasePose());
  for (const nav::TuckStage& stage : plan) {
    const bool is_right = stage.arm == control::Arm::kRight;
    control::ArmController& arm = is_right ? *right : *left;
    // A stage whose straight joint path swings an arm over a furniture top
    // goes around (control::ArmPlanner); one that ends there (the arm's own
    // pose before the drive, over the table) or starts in collision goes
    // straight, as the arm's contact sensing judges it.
    control::ArmPlanner& planner = robot_.Planner(is_right ? actions::Arm::kRight : actions::Arm::kLeft);
    planner.SetObstacles(keep_out);
    const control::ArmJoints start = control::ReadArmJoints(robot_.data(), arm.arm());
    const control::ArmPlan path = planner.Plan(robot_.data(), start, stage.goal);
    const double planned =
        path.status == control::PlanStatus::kPlanned
            ? arm.MoveAlong(robot_.data(), std::span<const control::ArmJoints>(path.waypoints).subspan(1),
                            kUntuckDuration)
            : arm.MoveTo(robot_.data(), stage.goal, kUntuckDuration);
    if (!robot_.Advance([&] { return !arm.moving(); }, planned + 1.0 + kCommandSlack)) {
      throw RunEndedError({RunStatus::kError, "an arm's controller did not finish untucking"});
    }
    const control::MotionReport& moved = *arm.report();
    json entry = MotionJson(moved);
    entry["arm"] = is_right ? "right" : "left";
    entry["pose"] = stage.pose;
    entry["path"] = std::string(control::PlanStatusName(path.status));
    if (path.status == control::PlanStatus::kPlanned) entry["waypoints"] = path.waypoints.size();
    if (path.collision && path.status != control::PlanStatus::kStraight)
      entry["path_collision"] = control::DescribeCollision(*path.collision);
    stages.push_back(entry);
    if (moved.outcome == control::MotionOutcome::kObstructed) {
      return fmt::format("the {} arm was obstructed untucking ({})", is_right ? "right" : "left",
                         control::DescribeObstruction(moved));
    }
  }
  return std::nullopt;
}

}  // namespace roboflow::procedures
