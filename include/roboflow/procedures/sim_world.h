#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "roboflow/actions/action.h"
#include "roboflow/control/pose.h"
#include "roboflow/control/robot.h"
#include "roboflow/interpreter/trace.h"
#include "roboflow/interpreter/world.h"
#include "roboflow/perception/perception.h"
#include "roboflow/perception/sensor_noise.h"
#include "roboflow/render/offscreen_renderer.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

// The procedures of RoboFlow (look_at, navigate, manipulate) as the
// denotations of language.md §4 on the simulated PR2: an interpreter::World
// over a composed MuJoCo world. Every outcome is earned by the simulation:
// landmarks come from one rendered RGB-D frame of the head camera, reachability
// from IK, obstruction from the arm's joint tracking, grasps and slip from the
// gripper's encoders and pad contacts (actions.md §3, §5). docs/procedures.md
// describes each denotation, its details in the trace, and the run limits.
namespace roboflow::procedures {

// Actions by the resolved file a manipulate node names
// (lang::ManipulateParams::action_file).
using ActionLibrary = std::map<std::filesystem::path, actions::Action>;

struct SimOptions {
  // Overrides every manipulate node's threshold (and the action's): a
  // `--similarity` sweep value, m.
  std::optional<double> similarity_override;
  // The scenario's simulated-time budget, s: when spent, the world ends the
  // run as `timeout`.
  double sim_time_limit = 600.0;
  // Seeds the generator IK restarts draw from (the job's seed added to the
  // scenario's), so a run is deterministic.
  std::uint64_t seed = 0;
  // The head camera frame perception works on (Kinect resolution).
  render::ImageSize perception_size{640, 480};
  perception::PerceptionParams perception;
  // What the head camera frame goes through before perception: the Kinect
  // noise model (its own stream of `seed`) or the renderer's exact images.
  perception::SensorModel sensor = perception::SensorModel::kKinect;
  // Leave the robot's own body out of the perceived cloud (see
  // docs/procedures.md: the robot knows its geometry and joint angles).
  bool self_filter = true;
  // The program's main graph (qualified name): `after_node` events that name
  // a node without a graph mean a node of this graph.
  std::string main_graph = "main";
};

// Why the world stops a run in the middle of a procedure.
struct RunEnd {
  interpreter::RunStatus status = interpreter::RunStatus::kOk;
  std::string message;
};

// What one perception gave, with its trace record.
struct PerceptionResult {
  perception::Perception perception;
  render::RgbdFrame frame;
  control::Pose X_WB;      // the base pose the cloud was expressed with (odometry)
  nlohmann::json details;  // status, objects, markers
};

// The outcome of a primitive arm or gripper command.
struct SkillResult {
  bool ok = false;
  std::string message;  // why not, when !ok
  nlohmann::json details = nlohmann::json::object();
};

class SimWorld : public interpreter::World {
 public:
  // The world's model must outlive this object; the world state starts at
  // the composed initial state. `scenario` provides events and locations
  // (with randomization applied); `actions` every action the program can
  // run. Throws std::runtime_error when the model lacks the PR2 parts it
  // drives (RobotModelError, NavConfigError), render::RenderError when no GL
  // context can be made.
  SimWorld(const world::ComposedWorld& world, const scenario::Scenario& scenario, ActionLibrary actions,
           SimOptions options = {});
  ~SimWorld() override;
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  // --- interpreter::World -------------------------------------------------
  interpreter::OperationResult Execute(const lang::Graph& graph, const lang::Node& node) override;
  std::optional<double> SimTime() const override;

  // Fires the `after_node` events this transition completes (the node has
  // now been entered `count` times). Call it from RunOptions::observer.
  // Returns what fired (JSON list, empty when nothing). An event that cannot
  // be applied is remembered: the next Execute ends the run with `error`, and
  // pending_error() says why.
  nlohmann::json AfterTransition(const interpreter::TraceRecord& record);
  const std::optional<RunEnd>& pending_error() const;

  // --- The procedures, callable directly (the demo recorder uses them) ----
  // Each returns the output and its details, or ends the run.
  interpreter::OperationResult LookAt(double pan, double tilt);
  interpreter::OperationResult Navigate(double x, double y, double yaw);
  interpreter::OperationResult Manipulate(const actions::Action& action, double threshold);

  // --- Primitive skills for the demonstration recorder ---------------------
  // These throw RunEndedError when the time budget is spent or the physics
  // became unstable.
  PerceptionResult Perceive();
  // IK for the tool pose X_BT (base frame) seeded with `seed` (else the arm's
  // joints), then a move there with the actions.md §3 timing.
  SkillResult MoveArm(actions::Arm arm, const control::Pose& X_BT,
                      const std::optional<control::ArmJoints>& seed);
  SkillResult SetGripper(actions::Arm arm, actions::Gripper state);
  control::Pose ToolPoseInBase(actions::Arm arm) const;
  control::ArmJoints ArmJoints(actions::Arm arm) const;
  control::Pose BasePose() const;  // X_WB from the base joints (odometry)

  // --- State for harnesses, images and goal checks -----------------------
  const mjModel* model() const;
  mjData* data();
  const mjData* data() const;
  const world::ComposedWorld& world() const;
  std::int64_t steps() const;  // physics steps so far
  // Every event that fired, in order.
  const nlohmann::json& event_log() const;
  // The renderer perception uses (perception preset), made on first use.
  render::OffscreenRenderer& perception_renderer();
  // The latest perception (manipulate's step 1, or Perceive), how many there
  // have been, and per perceived object the landmark it was matched to ("" for
  // none): for trace pictures.
  const std::optional<PerceptionResult>& last_perception() const;
  const std::vector<std::string>& last_perception_labels() const;
  int perception_count() const;
  // The operation running now ("graph", "node"), empty between operations.
  std::pair<std::string, std::string> current_operation() const;
  // Calls `hook` whenever another `interval` s of simulated time has passed
  // (after the step that crosses it), e.g. to record video frames. The hook
  // may render but must not change the state. An empty hook removes it.
  void SetFrameHook(double interval, std::function<void()> hook);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// Thrown by the primitive skills (and inside procedures, where Execute turns
// it into OperationResult::End) when the world cannot go on.
class RunEndedError : public std::runtime_error {
 public:
  explicit RunEndedError(RunEnd end) : std::runtime_error(end.message), end_(std::move(end)) {}
  const RunEnd& end() const { return end_; }

 private:
  RunEnd end_;
};

// A pose as [x, y, z] and quaternion [w, x, y, z] JSON, rounded to 1e-6 so
// traces read well (rounding is deterministic).
nlohmann::json PoseJson(const control::Pose& pose);
// Rounds to `digits` decimals.
double Round(double value, int digits = 6);

}  // namespace roboflow::procedures
