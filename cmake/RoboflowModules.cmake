# Helpers that keep every module, test and benchmark built the same way.

add_library(roboflow_warnings INTERFACE)
target_compile_options(roboflow_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${ROBOFLOW_WERROR}>:-Werror>)

# roboflow_add_module(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Defines library roboflow_<NAME> with alias roboflow::<NAME>; public headers
# live in include/roboflow/<NAME>/.
function(roboflow_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(roboflow_${name} STATIC ${ARG_SOURCES})
  add_library(roboflow::${name} ALIAS roboflow_${name})
  target_include_directories(roboflow_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(roboflow_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} roboflow_warnings)
  set_target_properties(roboflow_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# roboflow_add_test(NAME SOURCES ... DEPS ... [TIMEOUT seconds] [LABELS ...])
# A GoogleTest executable whose main fails any test during which MuJoCo warned.
function(roboflow_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} roboflow::test_support roboflow_warnings)
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
  set_property(GLOBAL APPEND PROPERTY ROBOFLOW_TEST_TARGETS ${name})
endfunction()

# A test that runs the built `roboflow` binary as a child process
# (test_support/process.h): it links the process runner and builds after the
# binary. Such tests are not unit tests (roboflow_unit_tests leaves them out).
function(roboflow_add_cli_test name)
  roboflow_add_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE roboflow::test_process)
  add_dependencies(${name} roboflow)
endfunction()
