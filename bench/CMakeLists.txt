# Benchmarks: one executable per file bench/<name>_bench.cc that registers
# itself in bench/<module>.cmake fragments, discovered like the modules.
file(GLOB roboflow_bench_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
function(roboflow_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark roboflow_warnings)
  target_compile_definitions(${name} PRIVATE ROBOFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
foreach(fragment IN LISTS roboflow_bench_fragments)
  include(${fragment})
endforeach()
