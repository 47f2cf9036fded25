// The simulated PR2's skills (docs/procedures.md "The world").

#include "roboflow/procedures/sim_robot.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "roboflow/core/heap.h"
#include "roboflow/core/random.h"
#include "roboflow/procedures/trace_json.h"

namespace roboflow::procedures {
namespace {

using interpreter::RunStatus;

constexpr const char* kHeadCamera = "head_camera";
// Slack on top of what a command's own controller needs before it reports;
// reaching it means the controller never finished, which is a bug, not an
// outcome (it is reported as an error naming the command).
constexpr double kCommandSlack = 5.0;    // s
constexpr double kGripperTimeout = 4.0;  // s; the gripper settles or gives up within 2 s

int ArmIndex(actions::Arm arm) { return arm == actions::Arm::kRight ? 0 : 1; }

// A velocity command of this many m/s (rad/s) per m (rad) of drift: the
// servos' own response is much faster, so the loop is stable and a 1 cm
// drift is taken back within about half a second.
constexpr double kBaseHoldGain = 4.0;  // 1/s

}  // namespace

BaseHold::BaseHold(const mjModel* model, const control::RobotLayout& robot) {
  for (const control::JointInfo& joint : robot.base_joints) {
    if (joint.actuator < 0) continue;
    Axis axis;
    axis.qpos = joint.qpos;
    axis.actuator = joint.actuator;
    axis.angle = joint.name == "base_yaw";
    if (model->actuator_ctrllimited[joint.actuator]) {
      axis.ctrl_min = model->actuator_ctrlrange[2 * joint.actuator];
      axis.ctrl_max = model->actuator_ctrlrange[2 * joint.actuator + 1];
    }
    axes_.push_back(axis);
  }
}

void BaseHold::Hold(const mjData* data) {
  hold_.clear();
  for (const Axis& axis : axes_) hold_.push_back(data->qpos[axis.qpos]);
  active_ = true;
}

void BaseHold::Release(mjData* data) {
  if (!active_) return;
  active_ = false;
  for (const Axis& axis : axes_) data->ctrl[axis.actuator] = 0.0;
}

void BaseHold::Update(const mjModel* /*model*/, mjData* data) {
  if (!active_) return;
  for (size_t i = 0; i < axes_.size(); ++i) {
    const Axis& axis = axes_[i];
    double error = hold_[i] - data->qpos[axis.qpos];
    if (axis.angle) error = std::remainder(error, 2.0 * std::numbers::pi);
    data->ctrl[axis.actuator] = std::clamp(kBaseHoldGain * error, axis.ctrl_min, axis.ctrl_max);
  }
}

SimRobot::SimRobot(const world::ComposedWorld& world, RobotOptions options)
    : world_(world), options_(std::move(options)), rng_(options_.seed) {
  if (options_.sensor == perception::SensorModel::kKinect)
    sensor_noise_.emplace(options_.seed, perception::ScaledNoise({}, options_.sensor_noise_scale));
  const mjModel* m = world_.model.get();
  data_ = core::MakeData(m);
  world::ResetToInitialState(world_, data_.get());
  robot_ = control::ResolveRobot(m);
  if (!robot_.head) throw std::runtime_error("the robot model has no head (head_pan_joint, head_tilt_joint)");
  stepper_ = std::make_unique<control::Stepper>(m, data_.get(), robot_);
  for (actions::Arm arm : {actions::Arm::kRight, actions::Arm::kLeft}) {
    const int i = ArmIndex(arm);
    const auto& layout = arm == actions::Arm::kRight ? robot_.right_arm : robot_.left_arm;
    const auto& gripper = arm == actions::Arm::kRight ? robot_.right_gripper : robot_.left_gripper;
    if (layout) {
      arms_[i] = std::make_unique<control::ArmController>(m, *layout);
      arms_[i]->Hold(data_.get());
      stepper_->AddController(arms_[i].get());
      ik_[i] = std::make_unique<control::IkSolver>(m, *layout);
    }
    if (gripper) {
      grippers_[i] = std::make_unique<control::GripperController>(m, *gripper);
      stepper_->AddController(grippers_[i].get());
      // What the gripper holds at the start decides whether the first
      // close of an action is a grasp: an open hand closing is.
      gripper_state_[i] = grippers_[i]->Gap(data_.get()) > 0.5 * gripper->max_gap ? actions::Gripper::kOpen
                                                                                  : actions::Gripper::kClosed;
    }
  }
  head_ = std::make_unique<control::HeadController>(m, *robot_.head);
  stepper_->AddController(head_.get());
  if (!robot_.base_joints.empty()) {
    base_hold_ = std::make_unique<BaseHold>(m, robot_);
    stepper_->AddController(base_hold_.get());
  }

  // The robot's own geoms, for the self-filter: bodies of the robot's tree.
  const int root = m->body_rootid[robot_.base_body];
  robot_geom_.assign(static_cast<size_t>(m->ngeom), false);
  for (int g = 0; g < m->ngeom; ++g) robot_geom_[g] = m->body_rootid[m->geom_bodyid[g]] == root;
  mj_forward(m, data_.get());
}

SimRobot::~SimRobot() = default;

// ------------------------------------------------------------------ stepping

bool SimRobot::Advance(const std::function<bool()>& done, double timeout) {
  const double start = stepper_->time();
  while (!done()) {
    if (stepper_->time() - start >= timeout) return false;
    if (stepper_->time() >= options_.sim_time_limit) {
      throw RunEndedError(
          {RunStatus::kTimeout, fmt::format("simulated-time budget of {} s spent", options_.sim_time_limit)});
    }
    if (before_step_) before_step_();
    if (stepper_->Step() != control::SimStatus::kOk)
      throw RunEndedError({RunStatus::kSimError, stepper_->failure()});
    if (frame_hook_ && stepper_->time() >= next_frame_) {
      next_frame_ += frame_interval_;
      frame_hook_();
    }
  }
  return true;
}

void SimRobot::SetBeforeStepHook(std::function<void()> hook) { before_step_ = std::move(hook); }

void SimRobot::SetFrameHook(double interval, std::function<void()> hook) {
  frame_hook_ = std::move(hook);
  frame_interval_ = interval > 0.0 ? interval : world_.model->opt.timestep;
  next_frame_ = stepper_->time() + frame_interval_;
}

void SimRobot::AddController(control::Controller* controller) { stepper_->AddController(controller); }
void SimRobot::RemoveController(control::Controller* controller) { stepper_->RemoveController(controller); }
double SimRobot::time() const { return stepper_->time(); }
std::int64_t SimRobot::steps() const { return stepper_->steps(); }

// ---------------------------------------------------------------- perception

render::OffscreenRenderer& SimRobot::perception_renderer() {
  if (!renderer_)
    renderer_ = std::make_unique<render::OffscreenRenderer>(*world_.model, render::RenderPreset::kPerception);
  return *renderer_;
}

PerceptionResult SimRobot::Perceive() {
  const mjModel* m = world_.model.get();
  mj_forward(m, data_.get());
  PerceptionResult result;
  render::OffscreenRenderer& renderer = perception_renderer();
  const render::NamedCamera camera{kHeadCamera};
  result.frame = renderer.Render(*data_, camera, options_.perception_size);
  // Perception, the trace's head image and the occlusion check all get the
  // frame as the sensor reports it.
  if (sensor_noise_) sensor_noise_->Apply(result.frame);
  cv::Mat mask;
  if (options_.self_filter) {
    // The robot's own body from its kinematic model at the current joint
    // angles (as a robot's self-filter does with its URDF meshes): only
    // robot geoms are taken from the render, nothing about the world.
    const render::SegmentationImage segmentation =
        renderer.RenderSegmentation(*data_, camera, options_.perception_size);
    mask = cv::Mat::zeros(segmentation.height, segmentation.width, CV_8UC1);
    for (int v = 0; v < segmentation.height; ++v) {
      auto* row = mask.ptr<std::uint8_t>(v);
      for (int u = 0; u < segmentation.width; ++u) {
        const int geom = segmentation.At(u, v);
        if (geom >= 0 && geom < static_cast<int>(robot_geom_.size()) && robot_geom_[geom]) row[u] = 255;
      }
    }
    // Edge pixels mix robot and background depth: widen the mask a little.
    cv::dilate(mask, mask, cv::Mat::ones(3, 3, CV_8UC1), cv::Point(-1, -1), 2);
  }
  result.X_WB = BasePose();
  result.perception =
      perception::Perceive(result.frame, control::ToIsometry(result.X_WB), options_.perception, mask);
  const perception::Perception& p = result.perception;
  result.details = {{"status", perception::ToString(p.status)},
                    {"objects", ObjectsJson(p.objects)},
                    {"markers", MarkersJson(p.markers)}};
  if (!p.message.empty()) result.details["message"] = p.message;
  if (p.surface) result.details["support_height"] = Round(p.surface->height, 4);
  if (!p.supports.empty()) {
    nlohmann::json heights = nlohmann::json::array();
    for (const perception::SupportSurface& support : p.supports) heights.push_back(Round(support.height, 4));
    result.details["supports"] = heights;
  }
  last_perception_ = result;
  last_labels_.assign(p.objects.size(), "");
  ++perception_count_;
  // What perception of a frame allocated (its point cloud, clusters and
  // images; ~15 MB at 640x480) is free now (core/heap.h).
  core::ReturnFreeHeapPages();
  return result;
}

const std::optional<PerceptionResult>& SimRobot::last_perception() const { return last_perception_; }
const std::vector<std::string>& SimRobot::last_perception_labels() const { return last_labels_; }
int SimRobot::perception_count() const { return perception_count_; }

void SimRobot::LabelPerceivedObject(size_t index, const std::string& landmark) {
  if (index < last_labels_.size()) last_labels_[index] = landmark;
}

// -------------------------------------------------------------------- skills

control::IkSolver& SimRobot::Solver(actions::Arm arm) const {
  const auto& solver = ik_[ArmIndex(arm)];
  if (!solver) throw std::runtime_error(fmt::format("the robot has no {} arm", actions::ArmName(arm)));
  return *solver;
}

control::ArmController& SimRobot::ArmOf(actions::Arm arm) const {
  control::ArmController* controller = FindArm(arm);
  if (controller == nullptr)
    throw std::runtime_error(fmt::format("the robot has no {} arm", actions::ArmName(arm)));
  return *controller;
}

control::ArmController* SimRobot::FindArm(actions::Arm arm) const { return arms_[ArmIndex(arm)].get(); }

control::GripperController& SimRobot::GripperOf(actions::Arm arm) const {
  const auto& controller = grippers_[ArmIndex(arm)];
  if (!controller)
    throw std::runtime_error(fmt::format("the robot has no {} gripper", actions::ArmName(arm)));
  return *controller;
}

control::HeadController& SimRobot::head() const { return *head_; }
std::mt19937_64& SimRobot::rng() { return rng_; }

control::Pose SimRobot::ToolPoseInBase(actions::Arm arm) const {
  control::IkSolver& solver = Solver(arm);
  const control::Pose X_WT =
      solver.ForwardKinematics(data_.get(), control::ReadArmJoints(data_.get(), solver.arm()));
  return solver.BasePose(data_.get()).Inverse() * X_WT;
}

control::ArmJoints SimRobot::ArmJoints(actions::Arm arm) const {
  return control::ReadArmJoints(data_.get(), Solver(arm).arm());
}

control::Pose SimRobot::BasePose() const {
  control::IkSolver* solver = ik_[0] ? ik_[0].get() : ik_[1].get();
  if (solver != nullptr) return solver->BasePose(data_.get());
  return control::BodyPose(data_.get(), robot_.base_body);
}

actions::Gripper SimRobot::gripper_state(actions::Arm arm) const { return gripper_state_[ArmIndex(arm)]; }

control::MotionReport SimRobot::MoveJoints(actions::Arm arm, const control::Pose& X_B_from,
                                           const control::Pose& X_B_to, const control::ArmJoints& goal,
                                           const std::optional<control::Pose>& X_WB,
                                           std::span<const control::ArmJoints> path) {
  control::ArmController& controller = ArmOf(arm);
  const double duration = control::MoveDuration(X_B_from, X_B_to);
  const control::Pose X_WTool_target = (X_WB ? *X_WB : BasePose()) * X_B_to;
  const double planned = path.empty() ? controller.MoveTo(data_.get(), goal, duration, X_WTool_target)
                                      : controller.MoveAlong(data_.get(), path, duration, X_WTool_target);
  // The base holds the pose it has now while the arm moves (it does not
  // chase X_WB: a base already off it shows up in the move's report).
  if (base_hold_) base_hold_->Hold(data_.get());
  const bool finished = Advance([&] { return !controller.moving(); }, planned + 1.0 + kCommandSlack);
  if (base_hold_) base_hold_->Release(data_.get());
  if (!finished) {
    throw RunEndedError(
        {RunStatus::kError, fmt::format("the {} arm's controller did not finish a {:.2f} s move",
                                        actions::ArmName(arm), planned)});
  }
  return *controller.report();
}

control::ArmPlanner& SimRobot::Planner(actions::Arm arm) {
  auto& planner = planners_[ArmIndex(arm)];
  if (!planner) planner = std::make_unique<control::ArmPlanner>(model(), Solver(arm).arm());
  return *planner;
}

namespace {

nlohmann::json CollisionJson(const control::ArmCollision& collision) {
  return {{"link", collision.link}, {"other", collision.other}, {"distance", Round(collision.distance, 4)}};
}

}  // namespace

ArmMovePlan SimRobot::PlanArmMove(actions::Arm arm, const control::Pose& X_BT, const control::ArmJoints& goal,
                                  bool avoid_perceived_objects) {
  control::ArmPlanner& planner = Planner(arm);
  // Movable objects as the robot knows them: the boxes of its last
  // perception, in world by the odometry it perceived with. The landmarks
  // the current action was matched to are what its steps handle (grasp,
  // release into, push): the demonstration brings the hand to them, so the
  // hand may touch them; the links may not.
  std::vector<control::BoxObstacle> obstacles;
  if (last_perception_ && avoid_perceived_objects) {
    const std::vector<perception::PerceivedObject>& objects = last_perception_->perception.objects;
    for (size_t i = 0; i < objects.size(); ++i) {
      const bool landmark = i < last_labels_.size() && !last_labels_[i].empty();
      const perception::PerceivedObject& object = objects[i];
      control::BoxObstacle box;
      box.name = landmark ? fmt::format("perceived object {} ({})", i, last_labels_[i])
                          : fmt::format("perceived object {}", i);
      box.hand_may_touch = landmark;
      box.X_WO = last_perception_->X_WB * control::ToPose(object.X_BL);
      // x along the longer side; a symmetric object's frame is the base's,
      // not its sides': its longer extent both ways.
      const double half_y = object.symmetric ? object.dims[1] / 2 : object.dims[0] / 2;
      box.half_extents = Eigen::Vector3d(object.dims[1] / 2, half_y, object.dims[2] / 2);
      obstacles.push_back(std::move(box));
    }
  }
  const size_t modelled = planner.SetObstacles(obstacles);
  const control::ArmJoints start = ArmJoints(arm);
  ArmMovePlan result;
  result.goal = goal;
  result.plan = planner.Plan(data_.get(), start, goal);
  int alternative = 0;
  std::optional<control::ArmCollision> goal_collision;
  if (result.plan.status == control::PlanStatus::kGoalInCollision) {
    // The elbow on the table at the goal: the arm has other ways to hold
    // the tool there. The PR2's redundancy is the elbow's swivel about the
    // shoulder-wrist line, which the upper-arm roll mostly sets: IK seeded
    // with the goal's upper-arm roll turned by growing amounts either way
    // finds the nearest other solutions first (a far one would swing the arm
    // and what it holds through a large reconfiguration). Fixed seeds; the
    // generator is drawn from only by IK's own restarts when a seed's
    // descent fails.
    goal_collision = result.plan.collision;
    control::IkSolver& solver = Solver(arm);
    const control::JointInfo& roll = solver.arm().joints[2];
    for (int k = 1; k <= kGoalAlternatives; ++k) {
      control::ArmJoints seed = goal;
      const double turn = kSwivelStep * ((k + 1) / 2) * (k % 2 == 1 ? 1.0 : -1.0);
      seed[2] = roll.Clamp(goal[2] + turn);
      const control::IkResult ik = solver.SolveInBase(data_.get(), X_BT, seed, rng_);
      if (!ik.success || planner.CollisionAt(data_.get(), ik.joints)) continue;
      alternative = k;
      result.goal = ik.joints;
      result.plan = planner.Plan(data_.get(), start, ik.joints);
      break;
    }
  }
  const control::ArmPlan& plan = result.plan;
  result.found = plan.found() || plan.status == control::PlanStatus::kStartInCollision;
  if (plan.status != control::PlanStatus::kStraight || alternative > 0 || goal_collision) {
    nlohmann::json& d = result.details;
    d["status"] = std::string(control::PlanStatusName(plan.status));
    if (goal_collision) {
      d["goal_collision"] = CollisionJson(*goal_collision);
      d["goal_alternative"] = alternative;  // 0: none of the other IK solutions was free
    }
    if (plan.collision) {
      d["collision"] = CollisionJson(*plan.collision);
      d["collision_at"] = Round(plan.collision_at, 3);
    }
    if (!plan.ignored_obstacles.empty()) d["ignored_obstacles"] = plan.ignored_obstacles;
    if (modelled < obstacles.size()) d["unmodelled_obstacles"] = obstacles.size() - modelled;
    d["waypoints"] = plan.waypoints.size();
    d["raw_waypoints"] = plan.raw_waypoints;
    d["iterations"] = plan.iterations;
    d["checked_configurations"] = plan.checked_configurations;
  }
  if (plan.found()) {
    result.waypoints.assign(plan.waypoints.begin() + 1, plan.waypoints.end());
  } else if (plan.status == control::PlanStatus::kStartInCollision) {
    // Nothing can be planned from a start that already breaks a clearance
    // (a hand resting on the table after a push): the straight move, judged
    // by the arm's contact sensing as before there was a planner.
    result.waypoints = {result.goal};
  } else {
    const std::string why =
        plan.status == control::PlanStatus::kGoalInCollision
            ? fmt::format("the goal collides: {}, and none of {} other IK solutions is free",
                          control::DescribeCollision(*plan.collision), kGoalAlternatives)
            : fmt::format(
                  "the straight path collides ({}) and RRTConnect found no way "
                  "around in {} iterations",
                  control::DescribeCollision(*plan.collision), plan.iterations);
    result.reason = fmt::format("no collision-free path for the {} arm: {}", actions::ArmName(arm), why);
  }
  return result;
}

std::optional<control::GraspReport> SimRobot::Grip(actions::Arm arm, actions::Gripper state) {
  control::GripperController& gripper = GripperOf(arm);
  if (state == actions::Gripper::kClosed) {
    gripper.Close(data_.get());
  } else {
    gripper.Open(data_.get());
  }
  if (!Advance([&] { return !gripper.busy(); }, kGripperTimeout + kCommandSlack)) {
    throw RunEndedError(
        {RunStatus::kError, fmt::format("the {} gripper did not settle", actions::ArmName(arm))});
  }
  gripper_state_[ArmIndex(arm)] = state;
  if (state == actions::Gripper::kClosed) return gripper.grasp();
  return std::nullopt;
}

SkillResult SimRobot::MoveArm(actions::Arm arm, const control::Pose& X_BT,
                              const std::optional<control::ArmJoints>& seed, bool drive_into_obstacles) {
  SkillResult result;
  const control::Pose X_B_from = ToolPoseInBase(arm);
  const control::IkResult ik = Solver(arm).SolveInBase(data_.get(), X_BT, seed, rng_);
  result.details["target"] = PoseJson(X_BT);
  result.details["ik"] = IkJson(ik);
  if (!ik.success) {
    result.message = fmt::format("no IK solution for the {} arm: {:.4f} m / {:.4f} rad from the pose{}",
                                 actions::ArmName(arm), ik.position_error, ik.orientation_error,
                                 ik.within_limits ? "" : ", outside the joint limits");
    return result;
  }
  // A move the caller (the demonstration recorder: the teacher) sends
  // straight to a pose: furniture and the robot's body only; which
  // perceived object the hand is meant to reach is not known here.
  ArmMovePlan path = PlanArmMove(arm, X_BT, ik.joints, /*avoid_perceived_objects=*/false);
  if (!path.details.empty()) result.details["path"] = path.details;
  if (!path.found && drive_into_obstacles && path.plan.status == control::PlanStatus::kGoalInCollision) {
    path.found = true;
    path.goal = ik.joints;
    path.waypoints.clear();  // the straight path: the contact check stops it
    result.details["path"]["driven_into_obstacle"] = true;
  }
  if (!path.found) {
    result.message = path.reason;
    return result;
  }
  const control::MotionReport report =
      MoveJoints(arm, X_B_from, X_BT, path.goal, std::nullopt, path.waypoints);
  result.details["move"] = MotionJson(report);
  if (report.outcome == control::MotionOutcome::kObstructed) {
    result.message = fmt::format("the {} arm was obstructed ({})", actions::ArmName(arm),
                                 control::DescribeObstruction(report));
    return result;
  }
  result.ok = true;
  return result;
}

SkillResult SimRobot::SetGripper(actions::Arm arm, actions::Gripper state) {
  SkillResult result;
  const std::optional<control::GraspReport> grasp = Grip(arm, state);
  if (grasp) result.details["grasp"] = GraspJson(*grasp);
  result.ok = true;
  return result;
}

// --------------------------------------------------------------------- state

const RobotOptions& SimRobot::options() const { return options_; }
const world::ComposedWorld& SimRobot::world() const { return world_; }
const mjModel* SimRobot::model() const { return world_.model.get(); }
mjData* SimRobot::data() { return data_.get(); }
const mjData* SimRobot::data() const { return data_.get(); }

}  // namespace roboflow::procedures
