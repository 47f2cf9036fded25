// The scenario's events during a run (docs/procedures.md "Events").

#include "roboflow/procedures/scenario_events.h"

#include <algorithm>

#include <fmt/format.h>

#include "roboflow/procedures/trace_json.h"

namespace roboflow::procedures {
namespace {

using interpreter::RunStatus;
using nlohmann::json;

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
  if (const auto* drawer = std::get_if<scenario::SetDrawerAction>(&action)) {
    return fmt::format("set_drawer {}.{} to {} m", drawer->furniture, drawer->part, drawer->opening);
  }
  return "move " + std::get<scenario::MoveAction>(action).object;
}

std::string Where(const core::SourceLocation& location) {
  return fmt::format("{}:{}:{}", location.file, location.line, location.column);
}

}  // namespace

ScenarioEvents::ScenarioEvents(const scenario::Scenario& scenario, std::string main_graph,
                               const world::ComposedWorld& world, mjData* data)
    : world_(world), data_(data), events_(scenario.events) {
  for (size_t i = 0; i < events_.size(); ++i) {
    const scenario::Event& event = events_[i];
    if (const auto* at = std::get_if<scenario::AtTime>(&event.trigger)) {
      timed_.push_back({i, at->seconds, false});
    } else {
      const auto& after = std::get<scenario::AfterNode>(event.trigger);
      NodeEvent node_event{i, main_graph, after.node, after.count, false};
      if (const size_t slash = after.node.find('/'); slash != std::string::npos) {
        node_event.graph = after.node.substr(0, slash);
        node_event.node = after.node.substr(slash + 1);
      }
      node_events_.push_back(std::move(node_event));
    }
  }
  std::stable_sort(timed_.begin(), timed_.end(),
                   [](const TimedEvent& a, const TimedEvent& b) { return a.time < b.time; });
}

void ScenarioEvents::FireDue(double now) {
  for (TimedEvent& timed : timed_) {
    if (timed.fired || timed.time > now) continue;
    timed.fired = true;
    if (auto failure = Apply(events_[timed.event], now)) throw RunEndedError(*failure);
  }
}

json ScenarioEvents::AfterTransition(const interpreter::TraceRecord& record, double now) {
  json fired = json::array();
  if (pending_) return fired;
  const int count = ++entered_[record.graph + "/" + record.node];
  for (NodeEvent& node_event : node_events_) {
    if (node_event.fired || node_event.graph != record.graph || node_event.node != record.node) continue;
    if (count < node_event.count) continue;
    node_event.fired = true;
    json* previous = CollectInto(&fired);
    if (auto failure = Apply(events_[node_event.event], now)) pending_ = failure;
    CollectInto(previous);
    if (pending_) break;
  }
  return fired;
}

const std::optional<RunEnd>& ScenarioEvents::pending() const { return pending_; }
const json& ScenarioEvents::log() const { return log_; }

json* ScenarioEvents::CollectInto(json* events) {
  json* previous = collector_;
  collector_ = events;
  return previous;
}

std::optional<RunEnd> ScenarioEvents::Apply(const scenario::Event& event, double now) {
  const world::ChangeResult change = world::ApplyEventAction(world_, data_, event.action);
  mj_forward(world_.model.get(), data_);
  json entry = {{"event", Where(event.location)},
                {"trigger", TriggerText(event.trigger)},
                {"action", ActionText(event.action)},
                {"time", Round(now, 4)},
                {"ok", change.ok()}};
  if (!change.ok()) entry["error"] = change.message;
  log_.push_back(entry);
  if (collector_ != nullptr) collector_->push_back(entry);
  if (change.ok()) return std::nullopt;
  return RunEnd{RunStatus::kError, fmt::format("the scenario's event at {} ({}: {}) could not be applied: {}",
                                               Where(event.location), TriggerText(event.trigger),
                                               ActionText(event.action), change.message)};
}

}  // namespace roboflow::procedures
