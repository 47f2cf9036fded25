roboflow_add_bench(control_bench
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/control_bench.cc
  DEPS roboflow::control roboflow::core)
