roboflow_add_bench(render_bench
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/render_bench.cc
  DEPS roboflow::render roboflow::core fmt::fmt)
