#pragma once

#include "roboflow/core/diagnostics.h"
#include "roboflow/lang/program.h"

namespace roboflow::lang {

// Rule ids of the warnings of language.md §3 (reported, not fatal).
inline constexpr const char* kUnusedGraphRule = "unused-graph";  // a graph main never calls
inline constexpr const char* kNoSuccessRule = "no-success";      // a graph that can never succeed
inline constexpr const char* kIdleCycleRule = "idle-cycle";      // a cycle without manipulate/navigate
inline constexpr const char* kRecursionRule = "recursion";       // graphs that call each other

// Adds the warnings of a valid program to `sink`. Graphs of the root file are
// always judged; an imported graph only when main can call it (a library file
// may hold graphs this program does not use).
void AddProgramWarnings(const Program& program, core::DiagnosticSink& sink);

}  // namespace roboflow::lang
