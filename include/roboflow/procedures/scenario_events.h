#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "roboflow/interpreter/trace.h"
#include "roboflow/procedures/sim_robot.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

// The scenario's events during a run (docs/procedures.md "Events"): an
// `at_time` event fires before the first physics step at or after its time,
// an `after_node` event once its node has been entered `count` times. Each
// applies its action to the world (world::ApplyEventAction, then mj_forward)
// and is logged: in the run's event log, and in the list of whatever
// collects events at that moment (an operation's `details.events`, a
// transition's `events_after`).
namespace roboflow::procedures {

class ScenarioEvents {
 public:
  // `main_graph`: the graph of after_node events that name a node without a
  // graph. `world` must outlive this object; `data` is the run's state.
  ScenarioEvents(const scenario::Scenario& scenario, std::string main_graph,
                 const world::ComposedWorld& world, mjData* data);

  // Fires every at_time event due at simulated time `now` (in time order,
  // each once). Throws RunEndedError (status error) when one cannot be
  // applied.
  void FireDue(double now);

  // Fires the after_node events this transition completes (its node has now
  // been entered that many times) and returns what fired (a JSON list, empty
  // when nothing did). An event that cannot be applied is remembered as
  // pending(); no event fires after it.
  nlohmann::json AfterTransition(const interpreter::TraceRecord& record, double now);
  const std::optional<RunEnd>& pending() const;

  // Every event that fired, in order: {event (file:line:col), trigger,
  // action, time, ok[, error]}.
  const nlohmann::json& log() const;

  // Fired events are also appended to `events` (a JSON list) until the next
  // call; nullptr stops that. Returns the list collected into before.
  nlohmann::json* CollectInto(nlohmann::json* events);

 private:
  std::optional<RunEnd> Apply(const scenario::Event& event, double now);

  struct TimedEvent {
    size_t event = 0;  // into events_
    double time = 0.0;
    bool fired = false;
  };
  struct NodeEvent {
    size_t event = 0;
    std::string graph;
    std::string node;
    int count = 1;
    bool fired = false;
  };

  const world::ComposedWorld& world_;
  mjData* data_;
  std::vector<scenario::Event> events_;
  std::vector<TimedEvent> timed_;  // by time, stable
  std::vector<NodeEvent> node_events_;
  std::map<std::string, int> entered_;  // "graph/node" -> times entered
  nlohmann::json log_ = nlohmann::json::array();
  nlohmann::json* collector_ = nullptr;
  std::optional<RunEnd> pending_;
};

}  // namespace roboflow::procedures
