# Fuzz targets of every input file (docs/testing.md). Every build with tests
# gets fuzz_inputs_test, which replays the committed seeds and crash inputs
# through the targets; -DROBOFLOW_FUZZ=ON (clang, scripts/fuzz) adds one
# libFuzzer program per target. The top-level file may read this one twice.
if(TARGET roboflow_fuzz_targets)
  return()
endif()

add_library(roboflow_fuzz_targets STATIC fuzz_input.cc program_parser_fuzz.cc scenario_fuzz.cc
  action_fuzz.cc demo_fuzz.cc suite_fuzz.cc record_fuzz.cc)
target_link_libraries(roboflow_fuzz_targets PUBLIC roboflow::lang roboflow::scenario roboflow::actions
  roboflow::batch yaml-cpp PRIVATE roboflow_warnings)

if(ROBOFLOW_BUILD_TESTS)
  roboflow_add_test(fuzz_inputs_test
    SOURCES fuzz_inputs_test.cc
    DEPS roboflow_fuzz_targets
    TIMEOUT 300)
  target_compile_definitions(fuzz_inputs_test PRIVATE ROBOFLOW_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

if(NOT ROBOFLOW_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ROBOFLOW_FUZZ needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()

set(roboflow_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
# The libraries under test are instrumented too, so that coverage guides the
# fuzzer through them and the sanitizers check their code.
foreach(library roboflow_core roboflow_yaml roboflow_lang roboflow_scenario roboflow_actions
    roboflow_interpreter roboflow_authoring roboflow_batch roboflow_fuzz_targets)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined)
endforeach()

# name of the program, then the target function (targets.h)
set(roboflow_fuzz_programs
  program_parser_fuzz ProgramInput
  scenario_fuzz ScenarioInput
  action_fuzz ActionInput
  demo_fuzz DemoInput
  suite_fuzz SuiteInput
  record_fuzz RecordInput)
while(roboflow_fuzz_programs)
  list(POP_FRONT roboflow_fuzz_programs program function)
  add_executable(${program} libfuzzer_entry.cc)
  target_link_libraries(${program} PRIVATE roboflow_fuzz_targets roboflow_warnings)
  target_compile_definitions(${program} PRIVATE ROBOFLOW_FUZZ_TARGET=roboflow::fuzz::${function})
  target_compile_options(${program} PRIVATE ${roboflow_fuzz_flags})
  target_link_options(${program} PRIVATE ${roboflow_fuzz_flags})
endwhile()
