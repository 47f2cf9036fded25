roboflow_add_bench(nav_bench
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/nav_bench.cc
  DEPS roboflow::nav roboflow::world roboflow::scenario roboflow::control roboflow::core fmt::fmt)
