roboflow_add_bench(reach_bench
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/reach_bench.cc
  DEPS roboflow::reach roboflow::world roboflow::scenario roboflow::core)
