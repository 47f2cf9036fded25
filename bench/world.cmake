roboflow_add_bench(world_bench
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/world_bench.cc
  DEPS roboflow::world roboflow::scenario roboflow::core fmt::fmt)
