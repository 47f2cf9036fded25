// The procedures of RoboFlow as an interpreter::World (docs/procedures.md).

#include "roboflow/procedures/sim_world.h"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "roboflow/core/mujoco.h"
#include "roboflow/procedures/look_at.h"
#include "roboflow/procedures/manipulate.h"
#include "roboflow/procedures/navigate.h"
#include "roboflow/render/render_error.h"

namespace roboflow::procedures {
namespace {

using interpreter::OperationResult;
using interpreter::RunStatus;
using nlohmann::json;

std::vector<Eigen::Vector2d> LocationsOf(const scenario::Scenario& scenario) {
  std::vector<Eigen::Vector2d> places;
  for (const scenario::Location& location : scenario.locations)
    places.emplace_back(location.pose[0], location.pose[1]);
  return places;
}

}  // namespace

SimWorld::SimWorld(const world::ComposedWorld& world, const scenario::Scenario& scenario,
                   ActionLibrary actions, SimOptions options)
    : actions_(std::move(actions)),
      options_(std::move(options)),
      robot_(world, options_.robot),
      events_(scenario, options_.main_graph, world, robot_.data()),
      navigation_(std::make_unique<Navigation>(robot_, LocationsOf(scenario))) {
  // at_time events fire in the stepping loop, before the first step at or
  // after their time.
  robot_.SetBeforeStepHook([this] { events_.FireDue(robot_.time()); });
}

SimWorld::~SimWorld() = default;

OperationResult SimWorld::Execute(const lang::Graph& graph, const lang::Node& node) {
  if (events_.pending()) return OperationResult::End(events_.pending()->status, events_.pending()->message);
  const std::string where = graph.name + "/" + node.name;
  current_ = {graph.name, node.name};
  OperationResult result = ExecuteNode(node, where);
  current_ = {};
  return result;
}

OperationResult SimWorld::ExecuteNode(const lang::Node& node, const std::string& where) {
  OperationResult result;
  switch (node.kind) {
    case lang::NodeKind::kLookAt: {
      const auto& params = std::get<lang::LookAtParams>(node.params);
      result = Guard([&](json& d) { return procedures::LookAt(robot_, params.pan, params.tilt, d); });
      break;
    }
    case lang::NodeKind::kNavigate: {
      const auto& params = std::get<lang::NavigateParams>(node.params);
      std::array<double, 3> goal{};
      if (params.location) {
        const world::LocationEntry* location = world().index.FindLocation(*params.location);
        if (location == nullptr) {
          return OperationResult::End(RunStatus::kError, fmt::format("{}: the scenario has no location '{}'",
                                                                     where, *params.location));
        }
        goal = {location->pose.x, location->pose.y, location->pose.yaw};
      } else if (params.by) {
        // Relative to where the base is now, as its odometry knows it.
        const control::Pose X_WB = robot_.BasePose();
        const Eigen::Vector3d x_W = X_WB.q * Eigen::Vector3d::UnitX();
        const double yaw = std::atan2(x_W.y(), x_W.x());
        const auto& [dx, dy, dyaw] = *params.by;
        goal = {X_WB.p.x() + std::cos(yaw) * dx - std::sin(yaw) * dy,
                X_WB.p.y() + std::sin(yaw) * dx + std::cos(yaw) * dy, yaw + dyaw};
      } else {
        goal = *params.pose;
      }
      result = Guard([&](json& d) {
        if (params.location) d["location"] = *params.location;
        if (params.by) d["by"] = *params.by;
        return navigation_->Navigate(goal[0], goal[1], goal[2], d);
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
      result = Guard([&](json& d) { return procedures::Manipulate(robot_, it->second, threshold, d); });
      break;
    }
    default:
      return OperationResult::End(RunStatus::kError, fmt::format("{} is not an operation", where));
  }
  if (result.ends_run()) result.message = fmt::format("{} (during {})", result.message, where);
  return result;
}

OperationResult SimWorld::Guard(const std::function<std::string(json&)>& body) {
  json d = json::object();
  json events = json::array();
  json* previous = events_.CollectInto(&events);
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
  events_.CollectInto(previous);
  if (!events.empty()) result.details["events"] = events;
  return result;
}

std::optional<double> SimWorld::SimTime() const { return robot_.time(); }

json SimWorld::AfterTransition(const interpreter::TraceRecord& record) {
  return events_.AfterTransition(record, robot_.time());
}
const std::optional<RunEnd>& SimWorld::pending_error() const { return events_.pending(); }

OperationResult SimWorld::LookAt(double pan, double tilt) {
  return Guard([&](json& d) { return procedures::LookAt(robot_, pan, tilt, d); });
}
OperationResult SimWorld::Navigate(double x, double y, double yaw) {
  return Guard([&](json& d) { return navigation_->Navigate(x, y, yaw, d); });
}
OperationResult SimWorld::Manipulate(const actions::Action& action, double threshold) {
  return Guard([&](json& d) { return procedures::Manipulate(robot_, action, threshold, d); });
}

SimRobot& SimWorld::robot() { return robot_; }
const SimRobot& SimWorld::robot() const { return robot_; }
const mjModel* SimWorld::model() const { return robot_.model(); }
mjData* SimWorld::data() { return robot_.data(); }
const mjData* SimWorld::data() const { return robot_.data(); }
const world::ComposedWorld& SimWorld::world() const { return robot_.world(); }
std::int64_t SimWorld::steps() const { return robot_.steps(); }
const json& SimWorld::event_log() const { return events_.log(); }
std::pair<std::string, std::string> SimWorld::current_operation() const { return current_; }

}  // namespace roboflow::procedures
