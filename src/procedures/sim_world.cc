// The procedures of RoboFlow on the simulated PR2 (docs/procedures.md).

#include "roboflow/procedures/sim_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "roboflow/control/arm_motion.h"
#include "roboflow/control/gripper.h"
#include "roboflow/control/head.h"
#include "roboflow/control/ik.h"
#include "roboflow/control/stepper.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/nav/navigator.h"
#include "roboflow/nav/robot_base.h"
#include "roboflow/nav/static_map.h"
#include "roboflow/perception/matching.h"
#include "roboflow/render/render_error.h"

namespace roboflow::procedures {
namespace {

using interpreter::OperationResult;
using interpreter::RunStatus;
using nlohmann::json;

constexpr const char* kHeadCamera = "head_camera";
// Slack on top of what a command's own controller needs before it reports;
// reaching it means the controller never finished, which is a bug, not an
// outcome (it is reported as an error naming the command).
constexpr double kCommandSlack = 5.0;    // s
constexpr double kGripperTimeout = 4.0;  // s; the gripper settles or gives up within 2 s
// Each stage of untucking after a drive, like the navigator's tucking
// (stretched by the arm controller when a joint cannot go that fast).
constexpr double kUntuckDuration = 2.0;  // s

int ArmIndex(actions::Arm arm) { return arm == actions::Arm::kRight ? 0 : 1; }

Eigen::Isometry3d ToIsometry(const control::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = pose.q.normalized().toRotationMatrix();
  X.translation() = pose.p;
  return X;
}

control::Pose ToPose(const Eigen::Isometry3d& X) {
  control::Pose pose;
  pose.p = X.translation();
  pose.q = Eigen::Quaterniond(X.linear()).normalized();
  return pose;
}

control::Pose StepPose(const actions::Step& step) {
  control::Pose pose;
  pose.p = Eigen::Vector3d(step.position[0], step.position[1], step.position[2]);
  pose.q =
      Eigen::Quaterniond(step.orientation[0], step.orientation[1], step.orientation[2], step.orientation[3])
          .normalized();
  return pose;
}

template <typename Vector>
json Rounded(const Vector& v, int digits = 6) {
  json list = json::array();
  for (int i = 0; i < static_cast<int>(v.size()); ++i) list.push_back(Round(v[i], digits));
  return list;
}

double YawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

json ObjectsJson(const std::vector<perception::PerceivedObject>& objects) {
  json list = json::array();
  for (size_t i = 0; i < objects.size(); ++i) {
    const perception::PerceivedObject& o = objects[i];
    list.push_back({{"index", i},
                    {"dims", Rounded(o.dims, 4)},
                    {"position", Rounded(o.X_BL.translation(), 4)},
                    {"yaw", Round(YawOf(o.X_BL.linear()), 4)},
                    {"symmetric", o.symmetric},
                    {"complete", o.complete()},
                    {"on_support", o.on_support},
                    {"color", Rounded(o.mean_rgb, 3)},
                    {"pixels", o.pixel_count}});
  }
  return list;
}

json MarkersJson(const std::vector<perception::PerceivedMarker>& markers) {
  json list = json::array();
  for (size_t i = 0; i < markers.size(); ++i) {
    const perception::PerceivedMarker& m = markers[i];
    list.push_back({{"index", i},
                    {"id", m.id},
                    {"position", Rounded(m.X_BM.translation(), 4)},
                    {"distance", Round(m.distance, 4)}});
  }
  return list;
}

json IkJson(const control::IkResult& ik) {
  return {{"reachable", ik.success},
          {"position_error", Round(ik.position_error, 6)},
          {"orientation_error", Round(ik.orientation_error, 6)},
          {"within_limits", ik.within_limits},
          {"attempts", ik.attempts},
          {"iterations", ik.iterations},
          {"joints", Rounded(ik.joints, 5)}};
}

json MotionJson(const control::MotionReport& report) {
  return {{"outcome", report.outcome == control::MotionOutcome::kReached ? "reached" : "obstructed"},
          {"requested_duration", Round(report.requested_duration, 4)},
          {"planned_duration", Round(report.planned_duration, 4)},
          {"time_taken", Round(report.time_taken, 4)},
          {"worst_joint", report.worst_joint_name},
          {"worst_error", Round(report.worst_error, 5)}};
}

json GraspJson(const control::GraspReport& grasp) {
  return {{"outcome", grasp.outcome == control::GraspOutcome::kObject ? "object" : "empty"},
          {"gap", Round(grasp.gap, 5)},
          {"stopped_early", grasp.stopped_early},
          {"pads_touching", {grasp.contacts.touching[0], grasp.contacts.touching[1]}},
          {"time_taken", Round(grasp.time_taken, 4)},
          {"timed_out", grasp.timed_out}};
}

std::string TriggerText(const scenario::Trigger& trigger) {
  if (const auto* at = std::get_if<scenario::AtTime>(&trigger)) return fmt::format("at_time {}", at->seconds);
  const auto& after = std::get<scenario::AfterNode>(trigger);
  return fmt::format("after_node {} x{}", after.node, after.count);
}

std::string ActionText(const scenario::EventAction& action) {
  if (const auto* place = std::get_if<scenario::PlaceAction>(&action)) {
    const std::string& name =
        std::visit([](const auto& item) -> const std::string& { return item.name; }, place->item);
    return "place " + name;
  }
  return "move " + std::get<scenario::MoveAction>(action).object;
}

std::string Where(const core::SourceLocation& location) {
  return fmt::format("{}:{}:{}", location.file, location.line, location.column);
}

}  // namespace

double Round(double value, int digits) {
  if (!std::isfinite(value)) return value;
  const double scale = std::pow(10.0, digits);
  const double rounded = std::round(value * scale) / scale;
  return rounded == 0.0 ? 0.0 : rounded;  // no -0 in traces
}

json PoseJson(const control::Pose& pose) {
  const Eigen::Quaterniond q = pose.q.normalized();
  return {{"position", Rounded(pose.p)},
          {"orientation", json::array({Round(q.w()), Round(q.x()), Round(q.y()), Round(q.z())})}};
}

// The perceived object that `i` sits inside, if any: a larger object whose
// footprint holds i's centre and whose top is above i's centre (a block in an
// open box). An object resting on top of another is not inside it.
std::optional<size_t> ContainerOf(const std::vector<perception::PerceivedObject>& objects, size_t i) {
  const perception::PerceivedObject& inner = objects[i];
  const Eigen::Vector3d p_B = inner.X_BL.translation();
  for (size_t j = 0; j < objects.size(); ++j) {
    const perception::PerceivedObject& outer = objects[j];
    if (j == i || outer.dims[1] <= inner.dims[1]) continue;
    // The landmark frame has x along the longer side (actions.md §2).
    const Eigen::Vector3d local = outer.X_BL.inverse() * p_B;
    // A symmetric object's frame has the base's yaw, not its sides': only the
    // inscribed square is known to be inside.
    const double half_x = outer.symmetric ? outer.dims[0] / 2 : outer.dims[1] / 2;
    const bool over = std::abs(local.x()) <= half_x && std::abs(local.y()) <= outer.dims[0] / 2;
    if (over && local.z() < outer.dims[2] / 2) return j;
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------

class SimWorld::Impl {
 public:
  Impl(const world::ComposedWorld& world, const scenario::Scenario& scenario, ActionLibrary actions,
       SimOptions options)
      : world_(world),
        scenario_(scenario),
        actions_(std::move(actions)),
        options_(std::move(options)),
        rng_(options_.seed) {
    if (options_.sensor == perception::SensorModel::kKinect) sensor_noise_.emplace(options_.seed);
    const mjModel* m = world_.model.get();
    data_ = core::MakeData(m);
    world::ResetToInitialState(world_, data_.get());
    robot_ = control::ResolveRobot(m);
    if (!robot_.head)
      throw std::runtime_error("the robot model has no head (head_pan_joint, head_tilt_joint)");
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
        gripper_state_[i] = grippers_[i]->Gap(data_.get()) > 0.5 * gripper->max_gap
                                ? actions::Gripper::kOpen
                                : actions::Gripper::kClosed;
      }
    }
    head_ = std::make_unique<control::HeadController>(m, *robot_.head);
    stepper_->AddController(head_.get());

    // The robot's own geoms, for the self-filter: bodies of the robot's tree.
    const int root = m->body_rootid[robot_.base_body];
    robot_geom_.assign(static_cast<size_t>(m->ngeom), false);
    for (int g = 0; g < m->ngeom; ++g) robot_geom_[g] = m->body_rootid[m->geom_bodyid[g]] == root;

    for (const scenario::Event& event : scenario_.events) {
      if (const auto* at = std::get_if<scenario::AtTime>(&event.trigger)) {
        timed_.push_back({&event, at->seconds, false});
      } else {
        const auto& after = std::get<scenario::AfterNode>(event.trigger);
        NodeEvent node_event{&event, options_.main_graph, after.node, after.count, false};
        if (const size_t slash = after.node.find('/'); slash != std::string::npos) {
          node_event.graph = after.node.substr(0, slash);
          node_event.node = after.node.substr(slash + 1);
        }
        node_events_.push_back(std::move(node_event));
      }
    }
    std::stable_sort(timed_.begin(), timed_.end(),
                     [](const TimedEvent& a, const TimedEvent& b) { return a.time < b.time; });
    mj_forward(m, data_.get());
  }

  ~Impl() {
    // Controllers are not owned by the stepper; detach before they go.
    if (navigator_) stepper_->RemoveController(navigator_.get());
  }

  // ------------------------------------------------------------ stepping

  // Steps until `done` holds or `timeout` s passed (false then). Fires due
  // at_time events before each step. Throws RunEndedError when the budget is
  // spent, the physics is unstable or an event cannot be applied.
  bool Advance(const std::function<bool()>& done, double timeout) {
    const double start = stepper_->time();
    while (!done()) {
      if (stepper_->time() - start >= timeout) return false;
      if (stepper_->time() >= options_.sim_time_limit) {
        throw RunEndedError({RunStatus::kTimeout,
                             fmt::format("simulated-time budget of {} s spent", options_.sim_time_limit)});
      }
      FireTimedEvents();
      if (stepper_->Step() != control::SimStatus::kOk)
        throw RunEndedError({RunStatus::kSimError, stepper_->failure()});
      if (frame_hook_ && stepper_->time() >= next_frame_) {
        next_frame_ += frame_interval_;
        frame_hook_();
      }
    }
    return true;
  }

  void FireTimedEvents() {
    for (TimedEvent& timed : timed_) {
      if (timed.fired || timed.time > stepper_->time()) continue;
      timed.fired = true;
      if (auto failure = Apply(*timed.event)) throw RunEndedError(*failure);
    }
  }

  std::optional<RunEnd> Apply(const scenario::Event& event) {
    const world::ChangeResult change = world::ApplyEventAction(world_, data_.get(), event.action);
    mj_forward(world_.model.get(), data_.get());
    json entry = {{"event", Where(event.location)},
                  {"trigger", TriggerText(event.trigger)},
                  {"action", ActionText(event.action)},
                  {"time", Round(stepper_->time(), 4)},
                  {"ok", change.ok()}};
    if (!change.ok()) entry["error"] = change.message;
    event_log_.push_back(entry);
    if (current_events_ != nullptr) current_events_->push_back(entry);
    if (change.ok()) return std::nullopt;
    return RunEnd{
        RunStatus::kError,
        fmt::format("the scenario's event at {} ({}: {}) could not be applied: {}", Where(event.location),
                    TriggerText(event.trigger), ActionText(event.action), change.message)};
  }

  json AfterTransition(const interpreter::TraceRecord& record) {
    json fired = json::array();
    if (pending_) return fired;
    const int count = ++entered_[record.graph + "/" + record.node];
    for (NodeEvent& node_event : node_events_) {
      if (node_event.fired || node_event.graph != record.graph || node_event.node != record.node) continue;
      if (count < node_event.count) continue;
      node_event.fired = true;
      json* previous = current_events_;
      current_events_ = &fired;
      if (auto failure = Apply(*node_event.event)) pending_ = failure;
      current_events_ = previous;
      if (pending_) break;
    }
    return fired;
  }

  // ------------------------------------------------------------ perception

  render::OffscreenRenderer& Renderer() {
    if (!renderer_)
      renderer_ =
          std::make_unique<render::OffscreenRenderer>(*world_.model, render::RenderPreset::kPerception);
    return *renderer_;
  }

  control::Pose BasePose() {
    const control::IkSolver* solver = ik_[0] ? ik_[0].get() : ik_[1].get();
    if (solver != nullptr) return const_cast<control::IkSolver*>(solver)->BasePose(data_.get());
    return control::BodyPose(data_.get(), robot_.base_body);
  }

  PerceptionResult Perceive() {
    const mjModel* m = world_.model.get();
    mj_forward(m, data_.get());
    PerceptionResult result;
    render::OffscreenRenderer& renderer = Renderer();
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
        perception::Perceive(result.frame, ToIsometry(result.X_WB), options_.perception, mask);
    const perception::Perception& p = result.perception;
    result.details = {{"status", perception::ToString(p.status)},
                      {"objects", ObjectsJson(p.objects)},
                      {"markers", MarkersJson(p.markers)}};
    if (!p.message.empty()) result.details["message"] = p.message;
    if (p.surface) result.details["support_height"] = Round(p.surface->height, 4);
    last_perception_ = result;
    last_labels_.assign(p.objects.size(), "");
    ++perception_count_;
    return result;
  }

  // ------------------------------------------------------------ skills

  control::Pose ToolPoseInBase(actions::Arm arm) {
    control::IkSolver& solver = Solver(arm);
    const control::Pose X_WT =
        solver.ForwardKinematics(data_.get(), control::ReadArmJoints(data_.get(), solver.arm()));
    return solver.BasePose(data_.get()).Inverse() * X_WT;
  }

  control::IkSolver& Solver(actions::Arm arm) {
    auto& solver = ik_[ArmIndex(arm)];
    if (!solver) throw std::runtime_error(fmt::format("the robot has no {} arm", actions::ArmName(arm)));
    return *solver;
  }
  control::ArmController& ArmOf(actions::Arm arm) {
    auto& controller = arms_[ArmIndex(arm)];
    if (!controller) throw std::runtime_error(fmt::format("the robot has no {} arm", actions::ArmName(arm)));
    return *controller;
  }
  control::GripperController& GripperOf(actions::Arm arm) {
    auto& controller = grippers_[ArmIndex(arm)];
    if (!controller)
      throw std::runtime_error(fmt::format("the robot has no {} gripper", actions::ArmName(arm)));
    return *controller;
  }

  // One move with the actions.md §3 timing; the report of the arm's encoders.
  control::MotionReport MoveJoints(actions::Arm arm, const control::Pose& X_B_from,
                                   const control::Pose& X_B_to, const control::ArmJoints& goal) {
    control::ArmController& controller = ArmOf(arm);
    const double duration = control::MoveDuration(X_B_from, X_B_to);
    const double planned = controller.MoveTo(data_.get(), goal, duration);
    if (!Advance([&] { return !controller.moving(); }, planned + 1.0 + kCommandSlack)) {
      throw RunEndedError(
          {RunStatus::kError, fmt::format("the {} arm's controller did not finish a {:.2f} s move",
                                          actions::ArmName(arm), planned)});
    }
    return *controller.report();
  }

  // Sets the gripper; for a close, the grasp report.
  std::optional<control::GraspReport> Grip(actions::Arm arm, actions::Gripper state) {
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

  SkillResult MoveArm(actions::Arm arm, const control::Pose& X_BT,
                      const std::optional<control::ArmJoints>& seed) {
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
    const control::MotionReport report = MoveJoints(arm, X_B_from, X_BT, ik.joints);
    result.details["move"] = MotionJson(report);
    if (report.outcome == control::MotionOutcome::kObstructed) {
      result.message = fmt::format("the {} arm was obstructed ({} off by {:.3f} rad)", actions::ArmName(arm),
                                   report.worst_joint_name, report.worst_error);
      return result;
    }
    result.ok = true;
    return result;
  }

  SkillResult SetGripper(actions::Arm arm, actions::Gripper state) {
    SkillResult result;
    const std::optional<control::GraspReport> grasp = Grip(arm, state);
    if (grasp) result.details["grasp"] = GraspJson(*grasp);
    result.ok = true;
    return result;
  }

  // ------------------------------------------------------------ procedures

  std::string LookAt(double pan, double tilt, json& d) {
    const control::HeadCommand command = head_->LookAt(data_.get(), pan, tilt);
    d["commanded"] = {Round(command.pan), Round(command.tilt)};
    d["clamped"] = command.clamped;
    d["duration"] = Round(command.duration, 4);
    const bool settled = Advance([&] { return head_->Settled(data_.get()); }, command.duration + 2.0);
    // look_at has no failure output: a head that did not settle still looks
    // about there; the trace says so.
    d["settled"] = settled;
    return "done";
  }

  std::string Navigate(double x, double y, double yaw, json& d) {
    const mjModel* m = world_.model.get();
    mj_forward(m, data_.get());
    if (!base_) base_ = nav::ResolveBase(m, data_.get());
    // The map covers the furniture, the robot and every place the program
    // may drive to: the scenario's locations and this goal (a pose goal out
    // in the open rebuilds it), each padded by the map's margin, so that a
    // goal away from all furniture is not off the map.
    const Eigen::Vector2d goal_xy(x, y);
    if (!map_ || !map_->grid.spec().Contains(map_->grid.spec().CellOf(goal_xy))) {
      nav::StaticMapOptions map_options;
      for (const scenario::Location& location : scenario_.locations)
        map_options.cover.emplace_back(location.pose[0], location.pose[1]);
      map_goals_.push_back(goal_xy);
      map_options.cover.insert(map_options.cover.end(), map_goals_.begin(), map_goals_.end());
      map_ = nav::BuildStaticMap(m, data_.get(), base_->robot_body, map_options);
    }
    if (navigator_) stepper_->RemoveController(navigator_.get());
    std::vector<control::ArmController*> arms;
    std::array<std::optional<control::ArmJoints>, 2> before;  // the arms as they were before tucking
    for (int i = 0; i < 2; ++i) {
      if (!arms_[i]) continue;
      arms.push_back(arms_[i].get());
      before[i] = control::ReadArmJoints(data_.get(), arms_[i]->arm());
    }
    navigator_ = std::make_unique<nav::Navigator>(m, *map_, *base_, nav::Pose2d{x, y, yaw},
                                                  nav::NavigatorOptions{}, arms);
    // It stays registered after it is done and holds the base there until
    // the next navigation replaces it.
    stepper_->AddController(navigator_.get());
    d["goal"] = {Round(x), Round(y), Round(yaw)};
    const bool done = Advance([&] { return navigator_->done(); }, std::numeric_limits<double>::infinity());
    (void)done;
    const nav::NavReport& report = navigator_->report();
    d["navigation"] = nav::ToJson(report);
    d["path_length"] = Round(report.planned_length, 4);
    // The arms are tucked only for driving: once the base stands, they go
    // back to where they were, so that the next manipulation starts from the
    // pose the robot had (a tucked arm swung up to a table hits its edge).
    json untuck = json::array();
    std::optional<std::string> obstructed;
    // The reverse of the navigator's tuck plan (pr2_tuck_arms, fact table S8,
    // as src/nav/navigator.cc stages it): the tucked arms cross in front of
    // the body, so the right arm comes out through its approach and clear
    // poses and is lifted, the left arm goes to its clear pose, and only then
    // both go back to where they were. Straight joint paths between tucked
    // and untucked poses jam the arms into each other.
    if (report.arms_tucked && arms_[0] && arms_[1] && before[0] && before[1]) {
      const std::vector<nav::TuckStage> stages =
          nav::ReverseTuck(nav::PlanTuck(true, true, *before[0], *before[1]), *before[0], *before[1]);
      for (const nav::TuckStage& stage : stages) {
        const int i = stage.arm == control::Arm::kRight ? 0 : 1;
        control::ArmController& arm = *arms_[i];
        const double planned = arm.MoveTo(data_.get(), stage.goal, kUntuckDuration);
        if (!Advance([&] { return !arm.moving(); }, planned + 1.0 + kCommandSlack)) {
          throw RunEndedError({RunStatus::kError, "an arm's controller did not finish untucking"});
        }
        const control::MotionReport& moved = *arm.report();
        json entry = MotionJson(moved);
        entry["arm"] = i == 0 ? "right" : "left";
        untuck.push_back(entry);
        if (moved.outcome == control::MotionOutcome::kObstructed) {
          obstructed = fmt::format("the {} arm was obstructed untucking ({} off by {:.3f} rad)",
                                   i == 0 ? "right" : "left", moved.worst_joint_name, moved.worst_error);
          break;
        }
      }
    }
    d["untuck"] = untuck;
    if (report.outcome == nav::NavOutcome::kSuccess && !obstructed) return "success";
    if (report.outcome == nav::NavOutcome::kSuccess) {
      d["failed_check"] = "untuck";
      d["reason"] = *obstructed;
      return "failure";
    }
    d["failed_check"] = std::string(nav::ToString(report.outcome));
    d["reason"] = report.message;
    return "failure";
  }

  std::string Manipulate(const actions::Action& action, double threshold, json& d) {
    d["action"] = action.name;
    d["threshold"] = threshold;
    d["failed_check"] = nullptr;

    // 1. Landmarks present: one fresh frame from the current head pose.
    const PerceptionResult seen = Perceive();
    d["perception"] = seen.details;
    const perception::Perception& p = seen.perception;
    if (p.status == perception::PerceptionStatus::kInvalidInput ||
        p.status == perception::PerceptionStatus::kRenderFailed) {
      throw RunEndedError({RunStatus::kError, "perception failed: " + p.message});
    }
    std::vector<perception::Landmark> landmarks;
    for (const actions::Landmark& landmark : action.landmarks) {
      perception::Landmark l;
      l.name = landmark.name;
      if (landmark.marker) {
        l.kind = perception::MarkerId{*landmark.marker};
      } else {
        l.kind = perception::ObjectDims{*landmark.dims};
      }
      landmarks.push_back(std::move(l));
    }
    // Objects inside another perceived object (a block in the box) are that
    // object's contents, not free objects on the table: they are no
    // candidates for a landmark. Decided from the perceived boxes alone.
    std::vector<perception::PerceivedObject> candidates;
    std::vector<int> candidate_index;  // into p.objects
    json contained = json::array();
    for (size_t i = 0; i < p.objects.size(); ++i) {
      if (const std::optional<size_t> container = ContainerOf(p.objects, i)) {
        contained.push_back({{"object", i}, {"inside", *container}});
        continue;
      }
      candidates.push_back(p.objects[i]);
      candidate_index.push_back(static_cast<int>(i));
    }
    d["contained"] = contained;
    // A container seen from above borders its contents, which are nearer to
    // the camera: perception flags it occluded, though its walls, and so its
    // box, are all in view. Occluded only by what it contains, it is whole.
    json whole = json::array();
    for (size_t k = 0; k < candidates.size(); ++k) {
      perception::PerceivedObject& object = candidates[k];
      if (!object.occluded || object.cut_by_border) continue;
      if (OccludedOnlyByContents(p, seen.frame.depth, static_cast<size_t>(candidate_index[k]))) {
        object.occluded = false;
        whole.push_back(candidate_index[k]);
      }
    }
    d["occluded_by_contents_only"] = whole;
    perception::MatchOptions match_options;
    match_options.threshold = threshold;
    perception::LandmarkAssignment assignment =
        perception::MatchLandmarks(landmarks, candidates, p.markers, match_options);
    for (perception::LandmarkMatch& match : assignment.matches) {
      if (match.matched() && !match.is_marker) match.index = candidate_index[match.index];
    }
    if (assignment.status == perception::MatchStatus::kInvalidInput) {
      throw RunEndedError({RunStatus::kError, "landmark matching refused its input: " + assignment.error});
    }
    json matches = json::array();
    std::map<std::string, Eigen::Isometry3d> X_BL;
    for (const perception::LandmarkMatch& match : assignment.matches) {
      json entry = {{"landmark", match.landmark}, {"matched", match.matched()}};
      if (match.matched()) {
        entry[match.is_marker ? "marker" : "object"] = match.index;
        if (!match.is_marker) entry["dissimilarity"] = Round(match.dissimilarity, 5);
        X_BL[match.landmark] = match.is_marker ? p.markers[match.index].X_BM : p.objects[match.index].X_BL;
        if (!match.is_marker && match.index < static_cast<int>(last_labels_.size())) {
          last_labels_[match.index] = match.landmark;
        }
      } else {
        entry["reason"] = match.reason;
      }
      matches.push_back(entry);
    }
    d["assignment"] = matches;
    d["total_dissimilarity"] = Round(assignment.total_dissimilarity, 5);
    if (assignment.status == perception::MatchStatus::kNotFound) {
      d["failed_check"] = "landmarks_present";
      return "not_found";
    }

    // 2. Reachable: every target, solved before any motion.
    const size_t n = action.steps.size();
    std::vector<control::Pose> X_BT(n);
    for (size_t i = 0; i < n; ++i) {
      const actions::Step& step = action.steps[i];
      const Eigen::Isometry3d X_BLi =
          step.frame == actions::kBaseFrame ? Eigen::Isometry3d::Identity() : X_BL.at(step.frame);
      X_BT[i] = ToPose(X_BLi) * StepPose(step);
    }
    std::vector<control::IkResult> solutions(n);
    bool all_reachable = true;
    for (actions::Arm arm : {actions::Arm::kRight, actions::Arm::kLeft}) {
      std::vector<size_t> indices;
      std::vector<control::ReachTarget> targets;
      for (size_t i = 0; i < n; ++i) {
        if (action.steps[i].arm != arm) continue;
        indices.push_back(i);
        std::optional<control::ArmJoints> seed;
        if (action.steps[i].joints) seed = *action.steps[i].joints;
        targets.push_back({X_BT[i], seed});
      }
      if (targets.empty()) continue;
      const control::ReachabilityReport reach =
          control::CheckReachability(Solver(arm), data_.get(), targets, rng_);
      all_reachable = all_reachable && reach.all_reachable;
      for (size_t k = 0; k < indices.size(); ++k) solutions[indices[k]] = reach.steps[k];
    }
    json ik = json::array();
    std::optional<size_t> first_unreachable;
    for (size_t i = 0; i < n; ++i) {
      json entry = IkJson(solutions[i]);
      entry["step"] = i + 1;
      entry["frame"] = action.steps[i].frame;
      entry["arm"] = actions::ArmName(action.steps[i].arm);
      entry["target"] = PoseJson(X_BT[i]);
      ik.push_back(entry);
      if (!solutions[i].success && !first_unreachable) first_unreachable = i;
    }
    d["ik"] = ik;
    if (!all_reachable) {
      d["failed_check"] = "reachable";
      d["first_unreachable_step"] = *first_unreachable + 1;
      const control::IkResult& worst = solutions[*first_unreachable];
      const Eigen::Vector3d& p_BT = X_BT[*first_unreachable].p;
      d["reason"] = fmt::format(
          "step {} (relative to {}) is out of the {} arm's reach: the target at [{:.3f}, {:.3f}, {:.3f}] in "
          "the "
          "base frame was missed by {:.3f} m / {:.3f} rad{}",
          *first_unreachable + 1, action.steps[*first_unreachable].frame,
          actions::ArmName(action.steps[*first_unreachable].arm), p_BT.x(), p_BT.y(), p_BT.z(),
          worst.position_error, worst.orientation_error,
          worst.within_limits ? "" : ", outside the joint limits");
      return "unreachable";
    }

    // 3. Operation, with 4. the postcondition checked as it goes.
    json moves = json::array();
    std::array<bool, 2> holding = {false, false};
    std::array<std::optional<control::Pose>, 2> last_target;
    auto fail = [&](std::string check, std::string message) {
      d["moves"] = moves;
      d["failed_check"] = std::move(check);
      d["reason"] = std::move(message);
      return std::string("failure");
    };
    for (size_t i = 0; i < n; ++i) {
      const actions::Step& step = action.steps[i];
      const int a = ArmIndex(step.arm);
      const control::Pose X_B_from = last_target[a] ? *last_target[a] : ToolPoseInBase(step.arm);
      const control::MotionReport report = MoveJoints(step.arm, X_B_from, X_BT[i], solutions[i].joints);
      last_target[a] = X_BT[i];
      json entry = MotionJson(report);
      entry["step"] = i + 1;
      if (report.outcome == control::MotionOutcome::kObstructed) {
        moves.push_back(entry);
        return fail("obstructed",
                    fmt::format("step {}: the {} arm was obstructed ({} off by {:.3f} rad)", i + 1,
                                actions::ArmName(step.arm), report.worst_joint_name, report.worst_error));
      }
      control::GripperController& gripper = GripperOf(step.arm);
      if (holding[a] && gripper.slip()) {
        entry["slip"] = std::string(control::SlipReasonName(gripper.slip()->reason));
        moves.push_back(entry);
        return fail("slip",
                    fmt::format("step {}: the grasped object slipped ({}, at t={:.3f} s)", i + 1,
                                control::SlipReasonName(gripper.slip()->reason), gripper.slip()->time));
      }
      if (step.gripper != gripper_state_[a]) {
        const bool grasping = step.gripper == actions::Gripper::kClosed;
        const std::optional<control::GraspReport> grasp = Grip(step.arm, step.gripper);
        entry["gripper"] = actions::GripperName(step.gripper);
        if (grasping) {
          entry["grasp"] = GraspJson(*grasp);
          if (grasp->outcome != control::GraspOutcome::kObject) {
            moves.push_back(entry);
            return fail("grasp", fmt::format("step {}: the gripper closed on nothing (gap {:.4f} m)", i + 1,
                                             grasp->gap));
          }
          holding[a] = true;
        } else {
          holding[a] = false;
        }
      }
      moves.push_back(entry);
    }
    d["moves"] = moves;
    return "success";
  }

  // Whether every pixel that hides part of object `index` belongs to an
  // object inside it (the perception module's occlusion rule, with the
  // contents left out of the occluders).
  bool OccludedOnlyByContents(const perception::Perception& p, const render::DepthImage& depth,
                              size_t index) const {
    std::vector<bool> content(p.objects.size(), false);
    bool has_contents = false;
    for (size_t i = 0; i < p.objects.size(); ++i) {
      if (i != index && ContainerOf(p.objects, i) == index) content[i] = has_contents = true;
    }
    if (!has_contents || p.object_labels.size() != depth.metres.size()) return false;
    const perception::ObjectParams& params = options_.perception.objects;
    const int w = depth.width, h = depth.height;
    const int label = static_cast<int>(index);
    int foreign = 0;
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const size_t at = static_cast<size_t>(v) * w + u;
        if (p.object_labels[at] != label) continue;
        const float z = depth.metres[at];
        const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int nu = u + du[k], nv = v + dv[k];
          if (nu < 0 || nv < 0 || nu >= w || nv >= h) continue;
          const size_t n = static_cast<size_t>(nv) * w + nu;
          const int other = p.object_labels[n];
          if (other == label) continue;
          const float zn = depth.metres[n];
          if (zn == render::DepthImage::kNoSurface || zn >= z - params.occlusion_depth_step) continue;
          if (other >= 0 && content[static_cast<size_t>(other)]) continue;
          ++foreign;
        }
      }
    }
    return foreign < params.occlusion_min_pixels;
  }

  // Runs `body` with the details it fills; a world that cannot go on ends the
  // run with those details kept.
  OperationResult Guard(const std::function<std::string(json&)>& body) {
    json d = json::object();
    json events = json::array();
    json* previous = current_events_;
    current_events_ = &events;
    OperationResult result;
    try {
      // Not Output(body(d), d): the details must be copied after body ran.
      std::string output = body(d);
      result = OperationResult::Output(std::move(output), d);
    } catch (const RunEndedError& ended) {
      result = OperationResult::End(ended.end().status, ended.end().message, d);
    } catch (const render::RenderError& error) {
      result = OperationResult::End(RunStatus::kError, std::string("rendering failed: ") + error.what(), d);
    } catch (const core::MujocoError& error) {
      result = OperationResult::End(RunStatus::kSimError, std::string("MuJoCo error: ") + error.what(), d);
    } catch (const std::exception& error) {
      result = OperationResult::End(RunStatus::kError, error.what(), d);
    }
    current_events_ = previous;
    if (!events.empty()) result.details["events"] = events;
    return result;
  }

  OperationResult Execute(const lang::Graph& graph, const lang::Node& node) {
    if (pending_) return OperationResult::End(pending_->status, pending_->message);
    const std::string where = graph.name + "/" + node.name;
    current_ = {graph.name, node.name};
    OperationResult result = ExecuteNode(node, where);
    current_ = {};
    return result;
  }

  OperationResult ExecuteNode(const lang::Node& node, const std::string& where) {
    OperationResult result;
    switch (node.kind) {
      case lang::NodeKind::kLookAt: {
        const auto& params = std::get<lang::LookAtParams>(node.params);
        result = Guard([&](json& d) { return LookAt(params.pan, params.tilt, d); });
        break;
      }
      case lang::NodeKind::kNavigate: {
        const auto& params = std::get<lang::NavigateParams>(node.params);
        std::array<double, 3> goal{};
        if (params.location) {
          const world::LocationEntry* location = world_.index.FindLocation(*params.location);
          if (location == nullptr) {
            return OperationResult::End(
                RunStatus::kError,
                fmt::format("{}: the scenario has no location '{}'", where, *params.location));
          }
          goal = {location->pose.x, location->pose.y, location->pose.yaw};
        } else {
          goal = *params.pose;
        }
        result = Guard([&](json& d) {
          if (params.location) d["location"] = *params.location;
          return Navigate(goal[0], goal[1], goal[2], d);
        });
        break;
      }
      case lang::NodeKind::kManipulate: {
        const auto& params = std::get<lang::ManipulateParams>(node.params);
        auto it = actions_.find(params.action_file);
        if (it == actions_.end()) {
          return OperationResult::End(RunStatus::kError,
                                      fmt::format("{}: action '{}' ({}) was not loaded", where, params.action,
                                                  params.action_file.string()));
        }
        const double threshold =
            options_.similarity_override.value_or(params.similarity.value_or(it->second.similarity));
        result = Guard([&](json& d) { return Manipulate(it->second, threshold, d); });
        break;
      }
      default:
        return OperationResult::End(RunStatus::kError, fmt::format("{} is not an operation", where));
    }
    if (result.ends_run()) result.message = fmt::format("{} (during {})", result.message, where);
    return result;
  }

  const world::ComposedWorld& world_;
  scenario::Scenario scenario_;
  ActionLibrary actions_;
  SimOptions options_;
  std::mt19937_64 rng_;
  std::optional<perception::KinectNoise> sensor_noise_;  // none with the ideal sensor
  core::DataPtr data_;
  control::RobotLayout robot_;
  std::unique_ptr<control::Stepper> stepper_;
  std::array<std::unique_ptr<control::ArmController>, 2> arms_;
  std::array<std::unique_ptr<control::GripperController>, 2> grippers_;
  std::array<std::unique_ptr<control::IkSolver>, 2> ik_;
  std::array<actions::Gripper, 2> gripper_state_ = {actions::Gripper::kOpen, actions::Gripper::kOpen};
  std::unique_ptr<control::HeadController> head_;
  std::optional<nav::BaseLayout> base_;
  std::optional<nav::StaticMap> map_;
  std::vector<Eigen::Vector2d> map_goals_;  // pose goals the map was rebuilt to cover
  std::unique_ptr<nav::Navigator> navigator_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  std::vector<bool> robot_geom_;

  struct TimedEvent {
    const scenario::Event* event = nullptr;
    double time = 0.0;
    bool fired = false;
  };
  struct NodeEvent {
    const scenario::Event* event = nullptr;
    std::string graph;
    std::string node;
    int count = 1;
    bool fired = false;
  };
  std::vector<TimedEvent> timed_;
  std::vector<NodeEvent> node_events_;
  std::map<std::string, int> entered_;
  json event_log_ = json::array();
  json* current_events_ = nullptr;
  std::optional<RunEnd> pending_;
  std::optional<PerceptionResult> last_perception_;
  std::vector<std::string> last_labels_;
  int perception_count_ = 0;
  std::pair<std::string, std::string> current_;
  std::function<void()> frame_hook_;
  double frame_interval_ = 0.0;
  double next_frame_ = 0.0;
};

// ---------------------------------------------------------------------------

SimWorld::SimWorld(const world::ComposedWorld& world, const scenario::Scenario& scenario,
                   ActionLibrary actions, SimOptions options)
    : impl_(std::make_unique<Impl>(world, scenario, std::move(actions), std::move(options))) {}
SimWorld::~SimWorld() = default;

OperationResult SimWorld::Execute(const lang::Graph& graph, const lang::Node& node) {
  return impl_->Execute(graph, node);
}
std::optional<double> SimWorld::SimTime() const { return impl_->stepper_->time(); }

json SimWorld::AfterTransition(const interpreter::TraceRecord& record) {
  return impl_->AfterTransition(record);
}
const std::optional<RunEnd>& SimWorld::pending_error() const { return impl_->pending_; }

OperationResult SimWorld::LookAt(double pan, double tilt) {
  return impl_->Guard([&](json& d) { return impl_->LookAt(pan, tilt, d); });
}
OperationResult SimWorld::Navigate(double x, double y, double yaw) {
  return impl_->Guard([&](json& d) { return impl_->Navigate(x, y, yaw, d); });
}
OperationResult SimWorld::Manipulate(const actions::Action& action, double threshold) {
  return impl_->Guard([&](json& d) { return impl_->Manipulate(action, threshold, d); });
}

PerceptionResult SimWorld::Perceive() { return impl_->Perceive(); }
SkillResult SimWorld::MoveArm(actions::Arm arm, const control::Pose& X_BT,
                              const std::optional<control::ArmJoints>& seed) {
  return impl_->MoveArm(arm, X_BT, seed);
}
SkillResult SimWorld::SetGripper(actions::Arm arm, actions::Gripper state) {
  return impl_->SetGripper(arm, state);
}
control::Pose SimWorld::ToolPoseInBase(actions::Arm arm) const { return impl_->ToolPoseInBase(arm); }
control::ArmJoints SimWorld::ArmJoints(actions::Arm arm) const {
  return control::ReadArmJoints(impl_->data_.get(), impl_->Solver(arm).arm());
}
control::Pose SimWorld::BasePose() const { return impl_->BasePose(); }

const mjModel* SimWorld::model() const { return impl_->world_.model.get(); }
mjData* SimWorld::data() { return impl_->data_.get(); }
const mjData* SimWorld::data() const { return impl_->data_.get(); }
const world::ComposedWorld& SimWorld::world() const { return impl_->world_; }
std::int64_t SimWorld::steps() const { return impl_->stepper_->steps(); }
const json& SimWorld::event_log() const { return impl_->event_log_; }
render::OffscreenRenderer& SimWorld::perception_renderer() { return impl_->Renderer(); }
const std::optional<PerceptionResult>& SimWorld::last_perception() const { return impl_->last_perception_; }
const std::vector<std::string>& SimWorld::last_perception_labels() const { return impl_->last_labels_; }
int SimWorld::perception_count() const { return impl_->perception_count_; }
std::pair<std::string, std::string> SimWorld::current_operation() const { return impl_->current_; }
void SimWorld::SetFrameHook(double interval, std::function<void()> hook) {
  impl_->frame_hook_ = std::move(hook);
  impl_->frame_interval_ = interval > 0.0 ? interval : impl_->world_.model->opt.timestep;
  impl_->next_frame_ = impl_->stepper_->time() + impl_->frame_interval_;
}

}  // namespace roboflow::procedures
