#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "roboflow/actions/action.h"
#include "roboflow/control/arm_motion.h"
#include "roboflow/control/arm_planner.h"
#include "roboflow/control/controller.h"
#include "roboflow/control/gripper.h"
#include "roboflow/control/head.h"
#include "roboflow/control/ik.h"
#include "roboflow/control/pose.h"
#include "roboflow/control/robot.h"
#include "roboflow/control/stepper.h"
#include "roboflow/core/mujoco.h"
#include "roboflow/interpreter/world.h"
#include "roboflow/perception/perception.h"
#include "roboflow/perception/sensor_noise.h"
#include "roboflow/render/offscreen_renderer.h"
#include "roboflow/world/compose.h"

// The simulated PR2 the procedures drive (docs/procedures.md "The world"):
// its own mjData over a composed world, one stepping loop with an arm and a
// gripper controller per arm and the head controller, IK per arm, and the
// head camera's perception. These are the robot's skills; look_at, navigate
// and manipulate are made of them, and the demonstration recorder uses them
// directly. Every outcome comes from the robot's own sensing: the arm's
// encoders, the gripper's encoders and pad contacts, rendered pixels.
namespace roboflow::procedures {

struct RobotOptions {
  // The scenario's simulated-time budget, s: when spent, Advance ends the run
  // as `timeout`.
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
  // The Kinect model's magnitudes times this (perception::ScaledNoise; a
  // `sensor_noise` sweep value): 1 the model as it is, 0 no noise.
  double sensor_noise_scale = 1.0;
  // Leave the robot's own body out of the perceived cloud (see
  // docs/procedures.md: the robot knows its geometry and joint angles).
  bool self_filter = true;
};

// Why the world stops a run in the middle of a procedure.
struct RunEnd {
  interpreter::RunStatus status = interpreter::RunStatus::kOk;
  std::string message;
};

// Thrown by the skills (and the procedures made of them) when the world
// cannot go on; SimWorld turns it into OperationResult::End.
class RunEndedError : public std::runtime_error {
 public:
  explicit RunEndedError(RunEnd end) : std::runtime_error(end.message), end_(std::move(end)) {}
  const RunEnd& end() const { return end_; }

 private:
  RunEnd end_;
};

// What one perception gave, with its trace record.
struct PerceptionResult {
  perception::Perception perception;
  render::RgbdFrame frame;
  control::Pose X_WB;      // the base pose the cloud was expressed with (odometry)
  nlohmann::json details;  // status, objects, markers
};

// The outcome of an arm or gripper skill.
struct SkillResult {
  bool ok = false;
  std::string message;  // why not, when !ok
  nlohmann::json details = nlohmann::json::object();
};

// A collision-checked way for an arm to a step's goal (SimRobot::PlanArmMove).
struct ArmMovePlan {
  bool found = false;
  control::ArmJoints goal{};  // the IK solution driven to (another one when the first collides)
  // After the start, the goal last: the joint path the arm drives.
  std::vector<control::ArmJoints> waypoints;
  control::ArmPlan plan;
  // For the move's trace entry: empty when the straight path was free.
  nlohmann::json details = nlohmann::json::object();
  std::string reason;  // why not, when !found
};

// Holds the base where it stands while the arms work: a position loop
// around the base's velocity servos on odometry (the base joints), so the
// reaction of a swinging arm or a brush against furniture does not turn or
// shove it (docs/procedures.md "manipulate"). A navigator registered later
// overrides it while it drives.
class BaseHold : public control::Controller {
 public:
  BaseHold(const mjModel* model, const control::RobotLayout& robot);
  // Starts holding the base pose in `data`; Release stops (velocity 0).
  void Hold(const mjData* data);
  void Release(mjData* data);
  void Update(const mjModel* model, mjData* data) override;

 private:
  struct Axis {
    int qpos = -1;
    int actuator = -1;
    double ctrl_min = -1.0, ctrl_max = 1.0;
    bool angle = false;
  };
  std::vector<Axis> axes_;
  std::vector<double> hold_;
  bool active_ = false;
};

class SimRobot {
 public:
  // The world's model must outlive this object; the state starts at the
  // composed initial state. Throws std::runtime_error when the model lacks
  // the PR2 parts it drives (RobotModelError), render::RenderError (on first
  // perception) when no GL context can be made.
  explicit SimRobot(const world::ComposedWorld& world, RobotOptions options = {});
  ~SimRobot();
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  // --- Stepping -----------------------------------------------------------
  // Steps until `done` holds (checked before every step) or `timeout` s of
  // simulated time passed (false then). Throws RunEndedError when the
  // simulated-time budget is spent or the physics became unstable, and lets
  // through what the before-step hook throws.
  bool Advance(const std::function<bool()>& done, double timeout);
  // Called before every step Advance takes, e.g. to fire the scenario's
  // at_time events; it may change the state and throw RunEndedError.
  void SetBeforeStepHook(std::function<void()> hook);
  // Calls `hook` whenever another `interval` s of simulated time has passed
  // (after the step that crosses it), e.g. to record video frames. The hook
  // may render but must not change the state. An empty hook removes it.
  void SetFrameHook(double interval, std::function<void()> hook);
  // Controllers beyond the robot's own (the navigator); not owned.
  void AddController(control::Controller* controller);
  void RemoveController(control::Controller* controller);
  double time() const;         // simulated s
  std::int64_t steps() const;  // physics steps so far

  // --- Perception ---------------------------------------------------------
  // One RGB-D frame of the head camera from its current pose, perceived in
  // the base frame (odometry), the robot's own pixels left out when
  // RobotOptions::self_filter.
  PerceptionResult Perceive();
  // The latest perception, how many there have been, and per perceived
  // object the landmark it was matched to ("" for none): for trace pictures.
  const std::optional<PerceptionResult>& last_perception() const;
  const std::vector<std::string>& last_perception_labels() const;
  int perception_count() const;
  // Tags object `index` of the latest perception with the landmark it was
  // matched to (ignored when there is no such object).
  void LabelPerceivedObject(size_t index, const std::string& landmark);

  // --- Arms, grippers, head -----------------------------------------------
  // One move of `arm` to joints `goal`, timed for the tool going from
  // X_B_from to X_B_to (docs/procedures.md "manipulate", step 3); the report
  // of the arm's own sensing. The move is judged against the tool target
  // X_WB * X_B_to in world, X_WB the base pose the robot believed when it
  // planned (odometry; the current one when not given): a base shoved
  // during the move leaves the tool off its target.
  // Throws RunEndedError (status error) when its controller never finishes.
  // With `path` (from PlanArmMove: the waypoints after the start, `goal`
  // last) the arm drives it segment by segment instead of straight.
  control::MotionReport MoveJoints(actions::Arm arm, const control::Pose& X_B_from,
                                   const control::Pose& X_B_to, const control::ArmJoints& goal,
                                   const std::optional<control::Pose>& X_WB = std::nullopt,
                                   std::span<const control::ArmJoints> path = {});
  // Before a move (docs/procedures.md "manipulate", step 3): checks the
  // straight joint path from the arm's joints to `goal` (an IK solution for
  // the tool pose X_BT, base frame) against the furniture and the robot's
  // own body (control::ArmPlanner, docs/control.md "Planned moves"). A goal
  // that collides is replaced by another IK solution of X_BT that does not
  // (up to kGoalAlternatives: IK seeded with the goal's upper-arm roll
  // turned by ±kSwivelStep, ±2 kSwivelStep, ...); a straight path that
  // collides is planned around. Not found: no collision-free goal or path.
  // With `avoid_perceived_objects`, also the boxes of the last perception
  // other than the ones matched to the current action's landmarks (what the
  // steps handle).
  ArmMovePlan PlanArmMove(actions::Arm arm, const control::Pose& X_BT, const control::ArmJoints& goal,
                          bool avoid_perceived_objects = true);
  static constexpr int kGoalAlternatives = 8;
  static constexpr double kSwivelStep = 0.15;  // rad
  control::ArmPlanner& Planner(actions::Arm arm);
  // Opens or closes the gripper and waits until it settles; for a close, the
  // grasp report.
  std::optional<control::GraspReport> Grip(actions::Arm arm, actions::Gripper state);
  // IK for the tool pose X_BT (base frame) seeded with `seed` (else the arm's
  // joints), then MoveJoints there along a collision-checked path.
  // `drive_into_obstacles`: when the goal itself collides (a teacher's pose
  // inside the table, kept with allow_offset), drive the straight path
  // anyway, so the arm stops where the obstacle stops it, as a teacher's arm
  // would, instead of refusing before any motion.
  SkillResult MoveArm(actions::Arm arm, const control::Pose& X_BT,
                      const std::optional<control::ArmJoints>& seed, bool drive_into_obstacles = false);
  // Grip, as a SkillResult with the grasp in its details.
  SkillResult SetGripper(actions::Arm arm, actions::Gripper state);
  // What the gripper was last set to (at the start: open when its gap is
  // more than half the maximum).
  actions::Gripper gripper_state(actions::Arm arm) const;
  control::Pose ToolPoseInBase(actions::Arm arm) const;  // X_BT from the arm's joints
  control::ArmJoints ArmJoints(actions::Arm arm) const;
  control::Pose BasePose() const;  // X_WB from the base joints (odometry)
  // The parts themselves; throw std::runtime_error when the robot lacks them.
  control::IkSolver& Solver(actions::Arm arm) const;
  control::ArmController& ArmOf(actions::Arm arm) const;
  control::GripperController& GripperOf(actions::Arm arm) const;
  // The arm's controller, nullptr when the robot has no such arm.
  control::ArmController* FindArm(actions::Arm arm) const;
  control::HeadController& head() const;
  // The generator every randomised skill (IK restarts) draws from.
  std::mt19937_64& rng();

  // --- State --------------------------------------------------------------
  const RobotOptions& options() const;
  const world::ComposedWorld& world() const;
  const mjModel* model() const;
  mjData* data();
  const mjData* data() const;

 private:
  // The renderer perception uses (perception preset), made on first use;
  // perception's own: pictures draw with renderers of theirs
  // (docs/determinism.md).
  render::OffscreenRenderer& perception_renderer();

  const world::ComposedWorld& world_;
  RobotOptions options_;
  std::mt19937_64 rng_;
  std::optional<perception::KinectNoise> sensor_noise_;  // none with the ideal sensor
  core::DataPtr data_;
  control::RobotLayout robot_;
  std::unique_ptr<control::Stepper> stepper_;
  std::array<std::unique_ptr<control::ArmController>, 2> arms_;
  std::array<std::unique_ptr<control::GripperController>, 2> grippers_;
  std::array<std::unique_ptr<control::IkSolver>, 2> ik_;
  std::array<std::unique_ptr<control::ArmPlanner>, 2> planners_;  // made on first use
  std::array<actions::Gripper, 2> gripper_state_ = {actions::Gripper::kOpen, actions::Gripper::kOpen};
  std::unique_ptr<control::HeadController> head_;
  std::unique_ptr<BaseHold> base_hold_;  // null for a fixed base
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  std::vector<bool> robot_geom_;  // per geom: part of the robot's body tree (the self-filter)

  std::optional<PerceptionResult> last_perception_;
  std::vector<std::string> last_labels_;
  int perception_count_ = 0;

  std::function<void()> before_step_;
  std::function<void()> frame_hook_;
  double frame_interval_ = 0.0;
  double next_frame_ = 0.0;
};

}  // namespace roboflow::procedures
