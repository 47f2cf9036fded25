#pragma once

#include <string_view>

// The fuzz targets: each takes one input (fuzz_input.h for the format), runs
// what `roboflow` does with that kind of file and throws fuzz::Violation when
// an invariant does not hold. libfuzzer_entry.cc makes one libFuzzer program
// of each; fuzz_inputs_test.cc replays the committed seeds and crash inputs
// through them in the normal test suite.
namespace roboflow::fuzz {

void ProgramInput(std::string_view input);   // *.flow.yaml with imports and action files
void ScenarioInput(std::string_view input);  // *.scenario.yaml (and the meshes it names)
void ActionInput(std::string_view input);    // *.action.yaml
void DemoInput(std::string_view input);      // *.demo.yaml with its scenario and programs
void SuiteInput(std::string_view input);     // *.suite.yaml with its programs and scenarios
void RecordInput(std::string_view input);    // a batch folder: suite.yaml, results.jsonl, result.json

}  // namespace roboflow::fuzz
