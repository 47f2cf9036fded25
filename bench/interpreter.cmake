roboflow_add_bench(interpreter_bench
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/interpreter_bench.cc
  DEPS roboflow::interpreter)
