// Loading a job's program, actions and checking them against the scenario.

#include "roboflow/run/inputs.h"

#include <fmt/format.h>

#include "roboflow/actions/action.h"
#include "roboflow/record/job_id.h"

namespace roboflow::run {

lang::LoadOptions ProgramLoadOptions() {
  lang::LoadOptions options;
  options.check_action = actions::CheckActionFile;
  return options;
}

procedures::ActionLibrary LoadProgramActions(const lang::Program& program, core::DiagnosticSink& sink) {
  procedures::ActionLibrary library;
  for (const record::ActionFileUse& use : record::ActionFiles(program)) {
    actions::ActionLoadResult loaded = actions::LoadAction(use.file);
    for (const core::Diagnostic& d : loaded.diagnostics.diagnostics()) {
      if (d.severity == core::Severity::kError) sink.Add(d);
    }
    if (loaded.action) {
      library.emplace(use.file, std::move(*loaded.action));
    } else {
      const auto& params = std::get<lang::ManipulateParams>(use.node->params);
      sink.Error("action",
                 fmt::format("manipulate node '{}/{}' names action '{}', whose "
                             "file {} is not valid",
                             use.graph->name, use.node->name, params.action, use.file.string()),
                 use.node->param_location);
    }
  }
  return library;
}

void CheckProgramAgainstScenario(const lang::Program& program, const scenario::Scenario& scenario,
                                 core::DiagnosticSink& sink) {
  std::string locations;
  for (const scenario::Location& location : scenario.locations) {
    locations += (locations.empty() ? "" : ", ") + location.name;
  }
  for (const lang::Graph& graph : program.graphs) {
    for (const lang::Node& node : graph.nodes) {
      if (node.kind != lang::NodeKind::kNavigate) continue;
      const auto& params = std::get<lang::NavigateParams>(node.params);
      if (!params.location || scenario::FindLocation(scenario, *params.location) != nullptr) continue;
      sink.Error("run",
                 fmt::format("navigate node '{}/{}' goes to location '{}', "
                             "which scenario '{}' ({}) does not have "
                             "(its locations: {})",
                             graph.name, node.name, *params.location, scenario.name, scenario.file.string(),
                             locations.empty() ? "none" : locations),
                 node.param_location);
    }
  }
  for (const scenario::Event& event : scenario.events) {
    const auto* after = std::get_if<scenario::AfterNode>(&event.trigger);
    if (after == nullptr) continue;
    std::string graph_name = program.main_graph;
    std::string node_name = after->node;
    if (const size_t slash = after->node.find('/'); slash != std::string::npos) {
      graph_name = after->node.substr(0, slash);
      node_name = after->node.substr(slash + 1);
    }
    const lang::Graph* graph = program.FindGraph(graph_name);
    if (graph == nullptr || graph->FindNode(node_name) == nullptr) {
      sink.Error("run",
                 fmt::format("after_node event names node '{}', which program "
                             "'{}' ({}) does not have",
                             after->node, program.name, program.file.string()),
                 event.location);
    }
  }
}

}  // namespace roboflow::run
