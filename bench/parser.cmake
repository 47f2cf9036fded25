roboflow_add_bench(parser_bench
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/parser_bench.cc
  DEPS roboflow::lang yaml-cpp)
