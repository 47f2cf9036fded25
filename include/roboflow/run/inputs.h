#pragma once

#include "roboflow/core/diagnostics.h"
#include "roboflow/lang/parser.h"
#include "roboflow/lang/program.h"
#include "roboflow/procedures/sim_world.h"
#include "roboflow/scenario/scenario.h"

// Loading what a job runs, and checking a program against the scenario it
// runs on, before any simulation: `roboflow run` and the demonstration
// recorder load programs this way.
namespace roboflow::run {

// lang::LoadOptions whose action checker is the full action-file check
// (actions::CheckActionFile), so that rule `action` covers an action's
// contents, not only its first key.
lang::LoadOptions ProgramLoadOptions();

// Every action the program's manipulate nodes name (record::ActionFiles),
// loaded and checked (diagnostics of the action files, rule `action`).
procedures::ActionLibrary LoadProgramActions(const lang::Program& program, core::DiagnosticSink& sink);

// Checks that a program can run on a scenario: every navigate location is
// one of the scenario's, every after_node event names a node of the program.
// Rule `run`, located at the offending program node or scenario event.
void CheckProgramAgainstScenario(const lang::Program& program, const scenario::Scenario& scenario,
                                 core::DiagnosticSink& sink);

}  // namespace roboflow::run
