// Recording a demonstration (docs/procedures.md "The demonstration recorder").

#include "roboflow/run/demo_recorder.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "roboflow/authoring/default_program.h"
#include "roboflow/authoring/yaml_writer.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/interpreter/interpreter.h"
#include "roboflow/lang/parser.h"
#include "roboflow/procedures/manipulate.h"
#include "roboflow/procedures/sim_world.h"
#include "roboflow/procedures/trace_json.h"
#include "roboflow/run/inputs.h"
#include "roboflow/run/media.h"
#include "roboflow/scenario/demo.h"
#include "roboflow/world/compose.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using procedures::Round;

// A demonstration step that could not be carried out: the teacher's guidance
// is the bad input.
struct DemoError {
  std::string message;
  core::SourceLocation location;
};

// R = Rz(yaw) Ry(pitch) Rx(roll): fixed-axis roll-pitch-yaw (REP-103).
Eigen::Quaterniond FromRpy(const std::array<double, 3>& rpy) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()));
}

std::array<double, 3> Rounded3(const Eigen::Vector3d& v, int digits) {
  return {Round(v.x(), digits), Round(v.y(), digits), Round(v.z(), digits)};
}

// A push's effect: what moved with the hand moved more than this between
// the action's start and its end (perception scatters by millimetres); a
// target landmark must have stayed within kStayedM.
constexpr double kPushedM = 0.02;
constexpr double kStayedM = 0.005;

// A perceived landmark the recorder can put poses relative to.
struct Candidate {
  bool is_marker = false;
  int index = 0;
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  std::array<double, 3> dims{};
  int marker_id = 0;
  std::string name;  // chosen when first used
};

class Recorder {
 public:
  Recorder(const scenario::Demo& demo, const fs::path& out, bool images, DemoReport& report)
      : demo_(demo), out_(out), images_(images), report_(report) {}

  void Run() {
    scenario::ScenarioLoadResult loaded = scenario::LoadScenario(demo_.scenario_path);
    if (!loaded.scenario)
      throw DemoError{"the demonstration's scenario is not valid", {demo_.file.string(), 1, 1}};
    scenario_ = std::move(*loaded.scenario);
    world::ComposeResult composed = world::ComposeWorld(scenario_);
    report_.diagnostics.Append(composed.diagnostics);
    if (!composed.world)
      throw DemoError{"the demonstration's world cannot be built", {demo_.file.string(), 1, 1}};
    world_ = std::move(composed.world);
    procedures::SimOptions options;
    options.robot.sim_time_limit = scenario_.limits.sim_time;
    options.robot.seed = scenario_.seed;
    sim_ = std::make_unique<procedures::SimWorld>(*world_, scenario_, procedures::ActionLibrary{}, options);
    if (images_) StartPictures();

    for (const scenario::DemoStep& step : demo_.steps) {
      authoring::ProcedureInstance instance;
      instance.name = step.node;
      instance.location = step.location;
      const double sim_start = sim_->SimTime().value_or(0.0);
      const size_t log_size = report_.log.size();
      try {
        std::visit([&](const auto& spec) { Do(spec, step, instance); }, step.spec);
      } catch (const DemoError& error) {
        // The step the demonstration is refused at is the one to look at.
        if (images_) {
          Picture(instance, sim_start, log_size, error.message);
          media_->Finish();  // the contact sheet, up to here
        }
        throw;
      }
      if (images_) Picture(instance, sim_start, log_size);
      steps_.push_back(std::move(instance));
    }
    if (media_) media_->Finish();
    report_.sim_time = sim_->SimTime().value_or(0.0);
    WriteOutputs();
  }

 private:
  // `--images`: the trace and pictures of `roboflow run --images`, one
  // transition per step, named as the recorded program's nodes will be.
  void StartPictures() {
    fs::create_directories(out_);
    const fs::path file = out_ / "trace.jsonl";
    trace_.emplace(file, std::ios::binary | std::ios::trunc);
    if (!*trace_) throw std::runtime_error(fmt::format("cannot write {}", file.string()));
    report_.trace = file;
    MediaOptions options;
    options.images = true;
    options.program = demo_.name;
    media_.emplace(*sim_, out_, options);
    media_->Start();
  }

  void Picture(const authoring::ProcedureInstance& instance, double sim_start, size_t log_size,
               const std::optional<std::string>& error = std::nullopt) {
    interpreter::TraceRecord record;
    record.step = static_cast<int>(steps_.size()) + 1;
    record.graph = "main";
    // The default program's rule (authoring/default_program.h).
    record.node = instance.name.empty() ? fmt::format("step_{}", record.step) : instance.name;
    record.kind = instance.kind;
    if (instance.kind != lang::NodeKind::kCall && !error) record.output = "success";
    record.depth = record.next_depth = 1;
    record.sim_start = sim_start;
    record.sim_end = sim_->SimTime().value_or(0.0);
    // What the step did, as the report's log has it.
    record.details = report_.log.size() > log_size ? report_.log.back() : json::object();
    if (error) record.details["error"] = *error;
    json line = interpreter::ToJson(record);
    line["images"] = media_->Transition(record);
    *trace_ << line.dump() << '\n';
    trace_->flush();
  }

  void Check(const interpreter::OperationResult& result, const core::SourceLocation& where,
             std::string_view what) {
    if (result.ends_run())
      throw DemoError{fmt::format("{} could not be carried out: {}", what, result.message), where};
  }

  void Do(const scenario::DemoLookAt& look, const scenario::DemoStep& step,
          authoring::ProcedureInstance& instance) {
    const interpreter::OperationResult result = sim_->LookAt(look.pan, look.tilt);
    Check(result, step.location, "look_at");
    report_.log.push_back({{"step", "look_at"}, {"details", result.details}});
    instance.kind = lang::NodeKind::kLookAt;
    instance.params = lang::LookAtParams{look.pan, look.tilt};
  }

  void Do(const scenario::DemoNavigate& go, const scenario::DemoStep& step,
          authoring::ProcedureInstance& instance) {
    std::array<double, 3> pose{};
    lang::NavigateParams params;
    if (go.to) {
      const world::LocationEntry* location = world_->index.FindLocation(*go.to);
      if (location == nullptr)
        throw DemoError{fmt::format("no location '{}' in the scenario", *go.to), step.location};
      pose = {location->pose.x, location->pose.y, location->pose.yaw};
      params.location = *go.to;
    } else {
      pose = *go.pose;
      params.pose = *go.pose;
    }
    const interpreter::OperationResult result = sim_->Navigate(pose[0], pose[1], pose[2]);
    Check(result, step.location, "navigate");
    if (result.output != "success") {
      throw DemoError{
          fmt::format("navigate did not reach its goal: {}", result.details.value("reason", std::string())),
          step.location};
    }
    report_.log.push_back({{"step", "navigate"}, {"details", result.details}});
    instance.kind = lang::NodeKind::kNavigate;
    instance.params = params;
  }

  void Do(const scenario::DemoCall& call, const scenario::DemoStep& step,
          authoring::ProcedureInstance& instance) {
    lang::LoadResult loaded = lang::LoadProgram(call.program_path, ProgramLoadOptions());
    report_.diagnostics.Append(loaded.diagnostics);
    if (!loaded.program)
      throw DemoError{fmt::format("called program '{}' is not valid", call.program), step.location};
    core::DiagnosticSink sink;
    procedures::ActionLibrary library = LoadProgramActions(*loaded.program, sink);
    report_.diagnostics.Append(sink);
    if (sink.has_errors())
      throw DemoError{fmt::format("called program '{}' has invalid actions", call.program), step.location};
    // The callee runs in the demonstration's world, so whatever it changes is
    // there for the steps after it. It needs its own actions: a world for it
    // over the same simulation would need a second copy of the state, so the
    // called program runs through this recorder's world directly.
    CalledWorld world(*sim_, std::move(library));
    interpreter::RunOptions options;
    options.keep_trace = false;
    const interpreter::RunOutcome outcome = interpreter::Interpreter(*loaded.program).Run(world, options);
    if (outcome.status != interpreter::RunStatus::kOk) {
      throw DemoError{fmt::format("called program '{}' ended with {}: {}", call.program,
                                  interpreter::RunStatusName(outcome.status), outcome.error),
                      step.location};
    }
    report_.log.push_back({{"step", "call"},
                           {"program", call.program},
                           {"result", std::string(interpreter::RunResultName(outcome.result))}});
    authoring::ProgramImport import;
    import.path = fs::relative(call.program_path, out_).generic_string();
    import.program = std::move(*loaded.program);
    instance.kind = lang::NodeKind::kCall;
    lang::CallParams params;
    params.target = import.program.name;
    instance.params = params;
    // A program called twice (open the drawer, then open it further) is
    // imported once; both calls name it.
    const bool imported =
        std::any_of(imports_.begin(), imports_.end(),
                    [&](const authoring::ProgramImport& other) { return other.path == import.path; });
    if (!imported) imports_.push_back(std::move(import));
  }

  // Runs a called program's operations on the recorder's simulation with the
  // callee's own actions.
  class CalledWorld : public interpreter::World {
   public:
    CalledWorld(procedures::SimWorld& sim, procedures::ActionLibrary actions)
        : sim_(sim), actions_(std::move(actions)) {}
    interpreter::OperationResult Execute(const lang::Graph& graph, const lang::Node& node) override {
      if (node.kind == lang::NodeKind::kManipulate) {
        const auto& params = std::get<lang::ManipulateParams>(node.params);
        const actions::Action& action = actions_.at(params.action_file);
        return sim_.Manipulate(action, params.similarity.value_or(action.similarity));
      }
      return sim_.Execute(graph, node);
    }
    std::optional<double> SimTime() const override { return sim_.SimTime(); }

   private:
    procedures::SimWorld& sim_;
    procedures::ActionLibrary actions_;
  };

  void Do(const scenario::DemoDemonstrate& show, const scenario::DemoStep& /*step*/,
          authoring::ProcedureInstance& instance) {
    RememberInitialPositions();
    // What the robot sees before the teacher moves its arm: the landmarks.
    const procedures::PerceptionResult seen = sim_->robot().Perceive();
    std::vector<Candidate> candidates;
    for (size_t i = 0; i < seen.perception.objects.size(); ++i) {
      const perception::PerceivedObject& object = seen.perception.objects[i];
      candidates.push_back({false, static_cast<int>(i), object.X_BL, object.dims, 0, ""});
    }
    for (size_t i = 0; i < seen.perception.markers.size(); ++i) {
      const perception::PerceivedMarker& marker = seen.perception.markers[i];
      candidates.push_back({true, static_cast<int>(i), marker.X_BM, {}, marker.id, ""});
    }
    json log = {{"step", "demonstrate"},
                {"action", show.action},
                {"perception", seen.details},
                {"poses", json::array()}};

    actions::Action action;
    action.name = show.action;
    action.arm = show.arm;               // one Arm type (core/pr2.h)
    std::vector<int> used;               // candidate indices, in order of first use
    std::vector<control::Pose> reached;  // per pose: X_BT as measured
    std::vector<std::string> comments;   // per pose: the landmark it is stored against and why
    const control::Pose X_WB = sim_->robot().BasePose();
    for (const scenario::DemoPose& pose : show.poses) {
      // The teacher's pose is relative to its anchor where the anchor was
      // when the demonstration began: a pose relative to a block the hand
      // has since picked up means where the block was.
      const control::Pose X_WA = AnchorFrame(pose, X_WB);
      // The landmark a marker or furniture pose is stored against, and the
      // check that an object pose's object is in view: chosen before the arm
      // moves, from what the robot perceived.
      const std::optional<int> named = NamedLandmark(pose, candidates, show.action);
      control::Pose X_OT;
      X_OT.p = Eigen::Vector3d(pose.position[0], pose.position[1], pose.position[2]);
      X_OT.q = FromRpy(pose.rpy);
      const control::Pose X_BT_goal = X_WB.Inverse() * X_WA * X_OT;

      const procedures::SkillResult moved = sim_->robot().MoveArm(action.arm, X_BT_goal, std::nullopt,
                                                                  /*drive_into_obstacles=*/pose.allow_offset);
      json entry = {{"relative_to", pose.relative_to}, {"move", moved.details}};
      // An arm that moved but stalled on the way (obstructed) has an IK
      // solution and a move report: with allow_offset, where it stopped is
      // what the teacher shows. No IK solution is never recordable.
      const bool stalled = !moved.ok && moved.details.contains("move");
      if (!moved.ok && !(stalled && pose.allow_offset)) {
        throw DemoError{fmt::format("the teacher's pose relative to '{}' cannot be reached: {}",
                                    pose.relative_to, moved.message),
                        pose.location};
      }
      // The pose as the robot measured it: forward kinematics of its joints.
      const control::ArmJoints joints = sim_->robot().ArmJoints(action.arm);
      const control::Pose X_BT = sim_->robot().ToolPoseInBase(action.arm);
      // Recorded is what the arm reached; it must be what the teacher showed.
      const double offset_m = (X_BT.p - X_BT_goal.p).norm();
      const double offset_rad = X_BT.q.angularDistance(X_BT_goal.q);
      entry["offset"] = {{"position", Round(offset_m, 4)}, {"orientation", Round(offset_rad, 4)}};
      if (pose.allow_offset) entry["allow_offset"] = true;
      if (!pose.allow_offset) {
        if (std::optional<std::string> why = TeacherPoseOffset(X_BT_goal, X_BT, pose.relative_to))
          throw DemoError{*why, pose.location};
      }
      const actions::Gripper gripper = pose.gripper;
      // A close is a step from open to closed; what it did (object or
      // nothing) goes into the action, for the replay to check against.
      const bool closes = gripper == actions::Gripper::kClosed &&
                          sim_->robot().gripper_state(action.arm) == actions::Gripper::kOpen;
      const std::optional<control::GraspReport> grasp = sim_->robot().Grip(action.arm, gripper);
      if (grasp) entry["grasp"] = procedures::GraspJson(*grasp);
      if (closes && grasp && !pose.allow_offset) {
        const bool on_object = grasp->outcome == control::GraspOutcome::kObject;
        if (!on_object && !pose.empty_close) {
          throw DemoError{fmt::format("the close at the teacher's pose relative to '{}' grasped nothing (gap "
                                      "{:.4f} m); say grasp: none for a close on nothing on purpose (a "
                                      "closed hand to push with)",
                                      pose.relative_to, grasp->gap),
                          pose.location};
        }
        if (on_object && pose.empty_close) {
          throw DemoError{
              fmt::format("the close at the teacher's pose relative to '{}' grasped an object (gap "
                          "{:.4f} m), but the pose says grasp: none",
                          pose.relative_to, grasp->gap),
              pose.location};
        }
      }

      const Storage storage = ChooseLandmark(pose, named, candidates, X_BT);
      actions::Step recorded;
      recorded.gripper = gripper;
      if (closes && grasp) {
        recorded.grasp = grasp->outcome == control::GraspOutcome::kObject ? actions::Grasp::kObject
                                                                          : actions::Grasp::kNone;
      }
      recorded.arm = action.arm;
      recorded.location = pose.location;
      std::array<double, 7> seed{};
      for (int k = 0; k < 7; ++k) seed[k] = Round(joints[k], 6);
      recorded.joints = seed;
      Eigen::Isometry3d X_LT = control::ToIsometry(X_BT);
      if (storage.candidate >= 0) {
        Candidate& landmark = candidates[storage.candidate];
        if (landmark.name.empty()) {
          landmark.name = NameFor(landmark, seen.X_WB);
          used.push_back(storage.candidate);
        }
        recorded.frame = landmark.name;
        X_LT = landmark.X_BL.inverse() * X_LT;
        entry["landmark"] = landmark.name;
        entry["distance"] = Round(storage.distance, 4);
      } else {
        recorded.frame = std::string(actions::kBaseFrame);
      }
      // Which landmark and why: in the log, the action file's comment over
      // the step and the recorder's output; a warning where it is not the
      // anchor the pose names.
      const std::string said =
          fmt::format("pose {} stored against {}: {}", action.steps.size() + 1,
                      recorded.frame == actions::kBaseFrame ? std::string("the base")
                                                            : fmt::format("landmark '{}'", recorded.frame),
                      storage.why);
      entry["stored_against"] = {{"frame", recorded.frame}, {"why", storage.why}};
      comments.push_back(said);
      report_.storage.push_back(fmt::format("{} {}", action.name, said));
      if (storage.not_the_named_one)
        report_.diagnostics.Warning("demo", fmt::format("action '{}': {}", action.name, said), pose.location);
      recorded.position = Rounded3(X_LT.translation(), 6);
      Eigen::Quaterniond q(X_LT.linear());
      q.normalize();
      if (q.w() < 0) q.coeffs() *= -1.0;  // one of the two equal quaternions, w >= 0
      recorded.orientation = {Round(q.w(), 6), Round(q.x(), 6), Round(q.y(), 6), Round(q.z(), 6)};
      entry["frame"] = recorded.frame;
      log["poses"].push_back(entry);
      action.steps.push_back(std::move(recorded));
      reached.push_back(X_BT);
    }
    for (int c : used) {
      const Candidate& candidate = candidates[c];
      actions::Landmark landmark;
      landmark.name = candidate.name;
      if (candidate.is_marker) {
        landmark.marker = candidate.marker_id;
      } else {
        landmark.dims = std::array<double, 3>{Round(candidate.dims[0], 4), Round(candidate.dims[1], 4),
                                              Round(candidate.dims[2], 4)};
      }
      action.landmarks.push_back(landmark);
    }
    RecordEffect(action, candidates, reached, show, log);
    report_.log.push_back(log);
    instance.kind = lang::NodeKind::kManipulate;
    lang::ManipulateParams params;
    params.action = action.name;
    instance.params = params;
    report_.actions.push_back(std::move(action));
    step_comments_.push_back(std::move(comments));
  }

  // Where a pose's anchor was when the demonstration began, in W (the base:
  // where it stands now; it does not move during a demonstrate step).
  control::Pose AnchorFrame(const scenario::DemoPose& pose, const control::Pose& X_WB) const {
    switch (pose.anchor) {
      case scenario::DemoAnchor::kBase:
        return X_WB;
      case scenario::DemoAnchor::kMarker: {
        auto it = initial_markers_.find(*pose.marker_id);
        if (it == initial_markers_.end()) {
          std::string ids;
          for (const auto& [id, frame] : initial_markers_)
            ids += fmt::format("{}{}", ids.empty() ? "" : ", ", id);
          throw DemoError{fmt::format("relative_to names {}, but the scenario has no marker with id {} (its "
                                      "markers: {})",
                                      pose.relative_to, *pose.marker_id, ids.empty() ? "none" : ids),
                          pose.location};
        }
        return control::ToPose(it->second);
      }
      case scenario::DemoAnchor::kFurniture: {
        auto it = initial_furniture_.find(pose.relative_to);
        if (it == initial_furniture_.end())
          throw DemoError{fmt::format("'{}' is not in the world (yet)", pose.relative_to), pose.location};
        return control::ToPose(it->second);
      }
      case scenario::DemoAnchor::kObject:
        break;
    }
    auto start = initial_poses_.find(pose.relative_to);
    if (start == initial_poses_.end())
      throw DemoError{fmt::format("no object '{}' in the scenario", pose.relative_to), pose.location};
    const world::ObjectPose& object = start->second;
    control::Pose X_WO;
    X_WO.p = Eigen::Vector3d(object.p_W[0], object.p_W[1], object.p_W[2]);
    X_WO.q = Eigen::Quaterniond(object.q_W[0], object.q_W[1], object.q_W[2], object.q_W[3]).normalized();
    return X_WO;
  }

  // The scenario object a perceived object stands for: the one nearest to
  // where it was perceived, where the objects were when the demonstration
  // began ("" when there is none).
  std::string ObjectSeenAs(const Candidate& candidate, const control::Pose& X_WB) const {
    const Eigen::Vector3d p_W = X_WB.p + X_WB.q * candidate.X_BL.translation();
    std::string name;
    double nearest = std::numeric_limits<double>::infinity();
    for (const world::ObjectEntry& object : world_->index.objects) {
      if (object.reserved && world::IsOffStage(*world_, sim_->data(), object.name)) continue;
      auto start = initial_poses_.find(object.name);
      if (start == initial_poses_.end()) continue;
      const std::array<double, 3>& p = start->second.p_W;
      const double distance = (Eigen::Vector3d(p[0], p[1], p[2]) - p_W).norm();
      if (distance < nearest) {
        nearest = distance;
        name = object.name;
      }
    }
    return name;
  }

  // How the recorder speaks of a perceived landmark: "marker 7", or the
  // scenario object it stands for.
  std::string LabelOf(const Candidate& candidate, const control::Pose& X_WB) const {
    return candidate.is_marker ? fmt::format("marker {}", candidate.marker_id)
                               : ObjectSeenAs(candidate, X_WB);
  }

  // The ids of the markers a furniture anchor is seen through: those
  // attached to the drawer it names, or for a whole furniture item the
  // marker cards resting on it (a drawer's marker moves with the drawer, not
  // with the cabinet).
  std::vector<int> MarkersOf(const std::string& furniture) const {
    std::vector<int> ids;
    for (const world::MarkerEntry& marker : world_->index.markers) {
      if (!marker.attached_to.empty()) {
        if (marker.attached_to == furniture) ids.push_back(marker.id);
        continue;
      }
      const scenario::Object* object = scenario::FindObject(scenario_, marker.name);
      const auto* on = object ? std::get_if<scenario::OnSurface>(&object->placement) : nullptr;
      if (on && on->surface == furniture) ids.push_back(marker.id);
    }
    return ids;
  }

  // Before the arm moves: the perceived landmark a marker or furniture pose
  // is stored against (nullopt for the base and objects), and for an object
  // pose the check that the object is in view. Refused (DemoError at the
  // pose) when the named landmark is not perceived.
  std::optional<int> NamedLandmark(const scenario::DemoPose& pose, const std::vector<Candidate>& candidates,
                                   const std::string& action) const {
    const control::Pose X_WB = sim_->robot().BasePose();
    // What the robot does perceive, for the refusal only.
    const auto refuse = [&](const std::string& what) {
      std::string seen;
      for (const Candidate& candidate : candidates)
        seen += fmt::format("{}{}", seen.empty() ? "" : ", ", LabelOf(candidate, X_WB));
      if (seen.empty()) seen = "nothing";
      return DemoError{fmt::format("{}, which the robot does not perceive at the start of action '{}' (it "
                                   "perceives: {}); point the head at it first (look_at)",
                                   what, action, seen),
                       pose.location};
    };
    switch (pose.anchor) {
      case scenario::DemoAnchor::kBase:
        return std::nullopt;
      case scenario::DemoAnchor::kObject:
        for (const Candidate& candidate : candidates) {
          if (!candidate.is_marker && ObjectSeenAs(candidate, X_WB) == pose.relative_to) return std::nullopt;
        }
        throw refuse(fmt::format("relative_to names '{}'", pose.relative_to));
      case scenario::DemoAnchor::kMarker:
        for (size_t c = 0; c < candidates.size(); ++c) {
          if (candidates[c].is_marker && candidates[c].marker_id == *pose.marker_id)
            return static_cast<int>(c);
        }
        throw refuse(fmt::format("relative_to names marker {}", *pose.marker_id));
      case scenario::DemoAnchor::kFurniture:
        break;
    }
    const std::vector<int> ids = MarkersOf(pose.relative_to);
    if (ids.empty()) {
      throw DemoError{fmt::format("relative_to names '{}': the robot perceives furniture only through the "
                                  "markers fixed to it, and none is (attach one to a drawer, or put a marker "
                                  "card on its top)",
                                  pose.relative_to),
                      pose.location};
    }
    // The nearest of its markers in view: any of them gives the frame.
    std::optional<int> best;
    for (size_t c = 0; c < candidates.size(); ++c) {
      if (!candidates[c].is_marker || std::find(ids.begin(), ids.end(), candidates[c].marker_id) == ids.end())
        continue;
      if (!best || candidates[c].X_BL.translation().norm() < candidates[*best].X_BL.translation().norm())
        best = static_cast<int>(c);
    }
    if (best) return best;
    std::string list;
    for (int id : ids) list += fmt::format("{}{}", list.empty() ? "" : ", ", id);
    throw refuse(fmt::format("relative_to names '{}', seen through marker{} {}", pose.relative_to,
                             ids.size() == 1 ? "" : "s", list));
  }

  struct Storage {
    int candidate = -1;  // -1: the base
    double distance = 0.0;
    std::string why;
    bool not_the_named_one = false;  // stored against something else than the pose's anchor
  };

  // The frame a measured pose is stored in (docs/procedures.md "The
  // demonstration recorder").
  Storage ChooseLandmark(const scenario::DemoPose& pose, std::optional<int> named,
                         const std::vector<Candidate>& candidates, const control::Pose& X_BT) const {
    const auto xy_distance = [&](int c) {
      return (candidates[c].X_BL.translation().head<2>() - X_BT.p.head<2>()).norm();
    };
    switch (pose.anchor) {
      case scenario::DemoAnchor::kBase:
        return {-1, 0.0, "relative_to: base", false};
      case scenario::DemoAnchor::kMarker:
        return {*named, xy_distance(*named), fmt::format("relative_to names marker {}", *pose.marker_id),
                false};
      case scenario::DemoAnchor::kFurniture:
        return {*named, xy_distance(*named),
                fmt::format("relative_to names '{}', perceived through its marker {}", pose.relative_to,
                            candidates[*named].marker_id),
                false};
      case scenario::DemoAnchor::kObject:
        break;
    }
    // An object pose: the nearest perceived landmark by x-y distance from
    // the tool frame, within kLandmarkRadius, else the base.
    int best = -1;
    double best_distance = kLandmarkRadius;
    for (size_t c = 0; c < candidates.size(); ++c) {
      const double distance = xy_distance(static_cast<int>(c));
      if (distance <= best_distance) {
        best = static_cast<int>(c);
        best_distance = distance;
      }
    }
    const control::Pose X_WB = sim_->robot().BasePose();
    if (best < 0) {
      return {
          -1, 0.0,
          fmt::format("no perceived landmark within {} m of the tool (x-y), although relative_to names '{}'",
                      kLandmarkRadius, pose.relative_to),
          true};
    }
    const Candidate& chosen = candidates[best];
    const std::string label = LabelOf(chosen, X_WB);
    if (label == pose.relative_to) {
      return {
          best, best_distance,
          fmt::format("the nearest perceived landmark to the tool ({:.3f} m x-y), the one relative_to names",
                      best_distance),
          false};
    }
    return {best, best_distance,
            fmt::format("the nearest perceived landmark to the tool ({:.3f} m x-y), {}, although relative_to "
                        "names '{}'",
                        best_distance, label, pose.relative_to),
            true};
  }

  // The demonstration's end relation (docs/actions.md `effect`), for a
  // pick and place: the object of the first close that grasped, the target
  // the landmark of the first open step after it (the release). Measured as
  // the replay's check will see it: one fresh frame after the last pose, the
  // target found again near where it was perceived at the start, the moved
  // object the one of its dims nearest to where the hand let go.
  void RecordEffect(actions::Action& action, const std::vector<Candidate>& candidates,
                    const std::vector<control::Pose>& reached, const scenario::DemoDemonstrate& show,
                    json& log) {
    std::optional<size_t> grasp_step, release_step;
    for (size_t i = 0; i < action.steps.size(); ++i) {
      const actions::Step& step = action.steps[i];
      if (!grasp_step && step.grasp == actions::Grasp::kObject) grasp_step = i;
      if (grasp_step && !release_step && i > *grasp_step && step.gripper == actions::Gripper::kOpen)
        release_step = i;
    }
    // A push, or a pull by a handle (a grasp on a marker landmark): what
    // moved with the hand.
    const actions::Landmark* grasped =
        grasp_step ? action.FindLandmark(action.steps[*grasp_step].frame) : nullptr;
    if (!grasp_step || (grasped != nullptr && grasped->is_marker())) {
      RecordMovedEffect(action, candidates, reached.back().p, show, log);
      return;
    }
    if (!release_step) return;  // picked and held: no end relation to record
    actions::Effect effect;
    effect.object = action.steps[*grasp_step].frame;
    effect.relative_to = action.steps[*release_step].frame;
    const actions::Landmark* object = action.FindLandmark(effect.object);
    const actions::Landmark* target = action.FindLandmark(effect.relative_to);
    const core::SourceLocation& where = show.poses[*release_step].location;
    auto warn = [&](const std::string& why) { WarnNoEffect(action, why, where); };
    if (object == nullptr || !object->dims || target == nullptr || effect.object == effect.relative_to) {
      warn(
          fmt::format("the grasp is relative to '{}' and the release to '{}': both must be landmarks, the "
                      "grasped one a perceived object",
                      effect.object, effect.relative_to));
      return;
    }
    Eigen::Isometry3d X_BL_start = Eigen::Isometry3d::Identity();
    for (const Candidate& candidate : candidates) {
      if (candidate.name == effect.relative_to) X_BL_start = candidate.X_BL;
    }
    const procedures::PerceptionResult after = sim_->robot().Perceive();
    const procedures::EffectSighting seen = procedures::SightEffect(
        after.perception, action, effect, action.similarity, X_BL_start, reached[*release_step].p);
    json entry = {{"perception", after.details}};
    StoreEffect(action, effect, seen, where, std::move(entry), log);
  }

  // Stores what SightEffect measured after the last pose as the action's
  // effect, with the log's entry; or, when the target or the moved object
  // was not seen again, no effect and a warning that says which.
  void StoreEffect(actions::Action& action, actions::Effect effect, const procedures::EffectSighting& seen,
                   const core::SourceLocation& where, json entry, json& log) {
    entry["object"] = effect.object_marker ? json{{"marker", *effect.object_marker}} : json(effect.object);
    entry["relative_to"] = effect.relative_to;
    if (!seen.target_found || !seen.object) {
      log["effect"] = entry;
      const std::string why =
          !seen.target_found ? fmt::format("after the last pose '{}' is not in view", effect.relative_to)
          : effect.object_marker
              ? fmt::format("after the last pose {} is not in view", effect.ObjectLabel())
              : fmt::format("after the last pose no perceived object is like '{}'", effect.object);
      WarnNoEffect(action, why, where);
      return;
    }
    effect.position = Rounded3(seen.p_LO, 4);
    effect.location = where;
    entry["position"] = effect.position;
    log["effect"] = entry;
    action.effect = effect;
  }

  void WarnNoEffect(const actions::Action& action, const std::string& why,
                    const core::SourceLocation& where) {
    report_.diagnostics.Warning(
        "demo",
        fmt::format("no effect recorded for action '{}' (verify cannot be used with it): {}", action.name,
                    why),
        where);
  }

  // The end relation of an action whose closes grasped nothing (a push, a
  // hand moved out of the way) or held a marker (a drawer's handle, pulled
  // by the marker on its front): the thing that moved with the hand, found
  // in one fresh frame after the last pose against the frame the action
  // began with. The object is a landmark of the action that moved (the
  // furthest), else a marker that moved or came into view (a drawer's front
  // after a push); the target a landmark that stayed, else the object itself
  // where it stood at the start. Nothing moved: no effect, and a warning.
  void RecordMovedEffect(actions::Action& action, const std::vector<Candidate>& candidates,
                         const Eigen::Vector3d& hand_B, const scenario::DemoDemonstrate& show, json& log) {
    const core::SourceLocation& where = show.poses.back().location;
    const procedures::PerceptionResult after = sim_->robot().Perceive();
    const perception::Perception& p = after.perception;
    auto marker_near = [&p](int id, const Eigen::Vector3d& p_B) -> std::optional<Eigen::Vector3d> {
      std::optional<Eigen::Vector3d> best;
      for (const perception::PerceivedMarker& marker : p.markers) {
        if (marker.id != id) continue;
        if (!best || (marker.X_BM.translation() - p_B).norm() < (*best - p_B).norm())
          best = marker.X_BM.translation();
      }
      return best;
    };
    // Where a start candidate is now: a marker by its id, an object as the
    // alike one nearest to where it was.
    auto now_of = [&](const Candidate& c) -> std::optional<Eigen::Vector3d> {
      if (c.is_marker) return marker_near(c.marker_id, c.X_BL.translation());
      const std::optional<size_t> found =
          procedures::NearestAlike(p.objects, c.dims, action.similarity, c.X_BL.translation());
      if (!found) return std::nullopt;
      return p.objects[*found].X_BL.translation();
    };
    const Candidate* moved = nullptr;
    double moved_m = kPushedM;
    std::vector<const Candidate*> stayed;
    for (const actions::Landmark& landmark : action.landmarks) {
      for (const Candidate& c : candidates) {
        if (c.name != landmark.name) continue;
        const std::optional<Eigen::Vector3d> now = now_of(c);
        if (!now) continue;
        const double distance = (*now - c.X_BL.translation()).norm();
        if (distance > moved_m) {
          moved = &c;
          moved_m = distance;
        } else if (distance < kStayedM) {
          stayed.push_back(&c);
        }
      }
    }
    actions::Effect effect;
    json entry = {{"perception", after.details}};
    std::optional<Eigen::Vector3d> near_B;
    if (moved != nullptr) {
      effect.object = moved->name;
      near_B = now_of(*moved);
    } else {
      // A marker no step is relative to: the one that moved furthest from
      // where it was perceived at the start; failing that, one that came
      // into view (out of view before a push), the nearest to where the hand
      // ended.
      double best = kPushedM;
      std::optional<int> appeared;
      double appeared_m = 0.0;
      for (const perception::PerceivedMarker& marker : p.markers) {
        bool is_landmark = false;
        for (const actions::Landmark& landmark : action.landmarks)
          is_landmark = is_landmark || landmark.marker == marker.id;
        if (is_landmark) continue;
        std::optional<double> distance;  // from where it was at the start
        for (const Candidate& c : candidates) {
          if (!c.is_marker || c.marker_id != marker.id) continue;
          const double d = (marker.X_BM.translation() - c.X_BL.translation()).norm();
          if (!distance || d < *distance) distance = d;
        }
        if (distance && *distance > best) {
          best = *distance;
          effect.object_marker = marker.id;
          near_B = marker.X_BM.translation();
        }
        const double from_hand = (marker.X_BM.translation() - hand_B).norm();
        if (!distance && (!appeared || from_hand < appeared_m)) {
          appeared = marker.id;
          appeared_m = from_hand;
        }
      }
      if (!effect.object_marker && appeared) {
        effect.object_marker = appeared;
        near_B = marker_near(*appeared, hand_B);
      }
    }
    auto warn = [&](const std::string& why) {
      log["effect"] = entry;
      WarnNoEffect(action, why, where);
    };
    if (moved == nullptr && !effect.object_marker) {
      // Nothing moved: a hand moved or held out of the way, not a push of
      // anything the robot perceives. The log says so; the action has no
      // effect to verify.
      entry["none"] = fmt::format("nothing it perceives moved more than {} m", kPushedM);
      log["effect"] = entry;
      return;
    }
    Eigen::Isometry3d X_BL_start = moved != nullptr ? moved->X_BL : Eigen::Isometry3d::Identity();
    if (!stayed.empty()) {
      effect.relative_to = stayed.front()->name;
      X_BL_start = stayed.front()->X_BL;
    } else if (moved != nullptr) {
      effect.relative_to = moved->name;  // where it stood when the action began
    } else {
      warn(fmt::format("{} moved, but no landmark of the action stayed where it was to say where to",
                       effect.ObjectLabel()));
      return;
    }
    const procedures::EffectSighting seen =
        procedures::SightEffect(p, action, effect, action.similarity, X_BL_start, near_B);
    StoreEffect(action, effect, seen, where, std::move(entry), log);
  }

  // The teacher's name for a landmark: the scenario item (object or marker)
  // nearest to where the robot perceived it, made unique.
  std::string NameFor(const Candidate& landmark, const control::Pose& X_WB) {
    std::string name = landmark.is_marker ? fmt::format("marker_{}", landmark.marker_id) : "object";
    if (landmark.is_marker) {
      for (const world::MarkerEntry& marker : world_->index.markers) {
        if (marker.id == landmark.marker_id && marker.name.find('.') == std::string::npos) name = marker.name;
      }
    } else if (std::string seen_as = ObjectSeenAs(landmark, X_WB); !seen_as.empty()) {
      // Landmarks were perceived at the start of the demonstration: named
      // after where the objects were then (the teacher may have moved them).
      name = seen_as;
    }
    std::string unique = name;
    for (int suffix = 2; names_.count(unique) > 0; ++suffix) unique = fmt::format("{}_{}", name, suffix);
    names_.insert(unique);
    return unique;
  }

  void WriteOutputs() {
    fs::create_directories(out_ / "actions");
    for (const actions::Action& action : report_.actions) {
      const fs::path file = out_ / "actions" / (action.name + ".action.yaml");
      WriteFile(file, actions::WriteActionYaml(action, step_comments_.at(&action - report_.actions.data())));
      // What was written must load back as written.
      actions::ActionLoadResult check = actions::LoadAction(file);
      if (!check.action)
        throw std::runtime_error("the recorded action does not load back:\n" + check.diagnostics.FormatAll());
    }
    authoring::DemoProgram demo_program;
    demo_program.name = demo_.name;
    demo_program.description =
        fmt::format("Recorded from {} by roboflow demo.", demo_.file.filename().string());
    demo_program.file = out_ / (demo_.name + ".flow.yaml");
    demo_program.steps = steps_;
    demo_program.imports = std::move(imports_);
    demo_program.location = {demo_.file.string(), 1, 1};
    authoring::DefaultProgramResult built = authoring::BuildDefaultProgram(demo_program);
    report_.diagnostics.Append(built.diagnostics);
    if (!built.program) throw DemoError{"the default program cannot be built", {demo_.file.string(), 1, 1}};
    const authoring::WrittenProgram written = authoring::WriteProgramYaml(*built.program);
    if (!written.ok()) throw std::runtime_error("the default program cannot be written: " + written.error);
    WriteFile(demo_program.file, written.text);
    report_.program_file = demo_program.file;
    lang::LoadResult check = lang::LoadProgram(demo_program.file, ProgramLoadOptions());
    if (!check.program)
      throw std::runtime_error("the written program does not validate:\n" + check.diagnostics.FormatAll());
  }

  void WriteFile(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", file.string()));
    report_.written.push_back(file);
  }

 public:
  void RememberInitialPositions() {
    for (const world::ObjectEntry& object : world_->index.objects) {
      if (auto pose = world::GetObjectPose(*world_, sim_->data(), object.name))
        initial_poses_[object.name] = *pose;
    }
    const mjModel* m = world_->model.get();
    const mjData* d = sim_->data();
    for (const world::MarkerEntry& marker : world_->index.markers) {
      if (marker.geom_id < 0) continue;
      // The marker frame perception reports: the centre of the geom's +z
      // face (the printed side), x right and y up in the marker image.
      const int g = marker.geom_id;
      Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
      for (int r = 0; r < 3; ++r) {
        X_WG.translation()(r) = d->geom_xpos[3 * g + r];
        for (int c = 0; c < 3; ++c) X_WG.linear()(r, c) = d->geom_xmat[9 * g + 3 * r + c];
      }
      initial_markers_[marker.id] = X_WG * Eigen::Translation3d(0, 0, m->geom_size[3 * g + 2]);
    }
    const auto body_frame = [&](int body) {
      Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
      X_WF.translation() = Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
      X_WF.linear() = Eigen::Quaterniond(d->xquat[4 * body], d->xquat[4 * body + 1], d->xquat[4 * body + 2],
                                         d->xquat[4 * body + 3])
                          .toRotationMatrix();
      return X_WF;
    };
    for (const world::FurnitureEntry& furniture : world_->index.furniture) {
      if (furniture.body_id >= 0 && !furniture.reserved)
        initial_furniture_[furniture.name] = body_frame(furniture.body_id);
    }
    for (const world::DrawerEntry& drawer : world_->index.drawers) {
      if (drawer.body_id >= 0) initial_furniture_[drawer.name] = body_frame(drawer.body_id);
    }
  }

 private:
  const scenario::Demo& demo_;
  fs::path out_;
  bool images_ = false;
  DemoReport& report_;
  scenario::Scenario scenario_;
  std::optional<world::ComposedWorld> world_;
  std::unique_ptr<procedures::SimWorld> sim_;
  std::vector<authoring::ProcedureInstance> steps_;
  std::vector<authoring::ProgramImport> imports_;
  std::set<std::string> names_;
  std::map<std::string, world::ObjectPose> initial_poses_;
  // The other anchors where they were when the demonstration began, in W:
  // markers by id, furniture and drawers by name.
  std::map<int, Eigen::Isometry3d> initial_markers_;
  std::map<std::string, Eigen::Isometry3d> initial_furniture_;
  std::vector<std::vector<std::string>> step_comments_;  // per recorded action, per step
  // Last: the pictures refer to the simulation.
  std::optional<std::ofstream> trace_;
  std::optional<TraceMedia> media_;
};

}  // namespace

std::optional<std::string> TeacherPoseOffset(const control::Pose& X_BT_asked,
                                             const control::Pose& X_BT_reached,
                                             std::string_view relative_to) {
  const double offset_m = (X_BT_reached.p - X_BT_asked.p).norm();
  const double offset_rad = X_BT_reached.q.angularDistance(X_BT_asked.q);
  if (offset_m <= kTeacherPositionTolerance && offset_rad <= kTeacherOrientationTolerance)
    return std::nullopt;
  return fmt::format(
      "the arm reached the teacher's pose relative to '{}' only to within {:.3f} m / {:.3f} rad (at most {} "
      "m "
      "/ {} rad): the recorded pose would not be the one shown (did the arm stall?); move the pose, or say "
      "allow_offset: true to record where the arm got to",
      relative_to, offset_m, offset_rad, kTeacherPositionTolerance, kTeacherOrientationTolerance);
}

DemoReport RecordDemo(const DemoRequest& request) {
  DemoReport report;
  scenario::DemoLoadResult loaded = scenario::LoadDemo(request.demo);
  report.diagnostics.Append(loaded.diagnostics);
  if (!loaded.demo) {
    report.exit_code = core::kExitBadInput;
    return report;
  }
  try {
    fs::path folder = request.out.value_or(loaded.demo->file.parent_path());
    if (folder.empty()) folder = ".";  // a demonstration file named without a folder
    const fs::path out = fs::absolute(folder).lexically_normal();
    Recorder recorder(*loaded.demo, out, request.images, report);
    recorder.Run();
  } catch (const DemoError& error) {
    report.diagnostics.Error("demo", error.message, error.location);
    report.exit_code = core::kExitBadInput;
  } catch (const std::exception& error) {
    report.diagnostics.Error("demo", fmt::format("internal error: {}", error.what()),
                             {request.demo.string(), 0, 0});
    report.exit_code = core::kExitInternalError;
  }
  return report;
}

}  // namespace roboflow::run
