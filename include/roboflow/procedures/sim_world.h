#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "roboflow/actions/action.h"
#include "roboflow/interpreter/trace.h"
#include "roboflow/interpreter/world.h"
#include "roboflow/procedures/scenario_events.h"
#include "roboflow/procedures/sim_robot.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

// The procedures of RoboFlow (look_at, navigate, manipulate) on the
// simulated PR2, as the interpreter::World a program runs in
// (docs/semantics.md) over a composed MuJoCo world. This class only
// dispatches a program's nodes
// to the procedures (look_at.h, navigate.h, manipulate.h) on its SimRobot,
// fires the scenario's events (scenario_events.h) and turns a world that
// cannot go on into the end of the run. docs/procedures.md describes each
// procedure, its details in the trace, and the run limits.
namespace roboflow::procedures {

class Navigation;

// Actions by the resolved file a manipulate node names
// (lang::ManipulateParams::action_file).
using ActionLibrary = std::map<std::filesystem::path, actions::Action>;

struct SimOptions {
  // Overrides every manipulate node's threshold (and the action's): a
  // `--similarity` sweep value, m.
  std::optional<double> similarity_override;
  // The robot: time budget, IK seed, perception.
  RobotOptions robot;
  // The program's main graph (qualified name): `after_node` events that name
  // a node without a graph mean a node of this graph.
  std::string main_graph = "main";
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

  // --- State for harnesses, images and goal checks -----------------------
  // The robot and its skills (the demonstration recorder moves its arm
  // directly; trace pictures render from it).
  SimRobot& robot();
  const SimRobot& robot() const;
  const mjModel* model() const;
  mjData* data();
  const mjData* data() const;
  const world::ComposedWorld& world() const;
  std::int64_t steps() const;  // physics steps so far
  // Every event that fired, in order.
  const nlohmann::json& event_log() const;
  // The operation running now ("graph", "node"), empty between operations.
  std::pair<std::string, std::string> current_operation() const;

 private:
  // Runs `body` with the details it fills and the events that fire meanwhile;
  // a world that cannot go on ends the run with those details kept.
  interpreter::OperationResult Guard(const std::function<std::string(nlohmann::json&)>& body);
  interpreter::OperationResult ExecuteNode(const lang::Node& node, const std::string& where);

  ActionLibrary actions_;
  SimOptions options_;
  SimRobot robot_;
  ScenarioEvents events_;
  std::unique_ptr<Navigation> navigation_;
  std::pair<std::string, std::string> current_;
};

}  // namespace roboflow::procedures
