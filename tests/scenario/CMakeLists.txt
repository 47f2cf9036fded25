roboflow_add_test(scenario_test
  SOURCES scenario_test.cc scenario_parser_test.cc randomize_test.cc write_test.cc demo_test.cc suite_test.cc
  DEPS roboflow::scenario
  TIMEOUT 120)
target_compile_definitions(scenario_test PRIVATE SCENARIO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
