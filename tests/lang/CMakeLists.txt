roboflow_add_test(lang_test
  SOURCES file_reader_test.cc parser_test.cc analysis_test.cc corpus_test.cc
  DEPS roboflow::lang
  TIMEOUT 120)
target_compile_definitions(lang_test PRIVATE
  ROBOFLOW_LANG_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Runs the built `roboflow validate`: the binary must exist first.
roboflow_add_test(validate_cli_test
  SOURCES validate_cli_test.cc
  DEPS nlohmann_json::nlohmann_json
  TIMEOUT 120)
add_dependencies(validate_cli_test roboflow)
target_compile_definitions(validate_cli_test PRIVATE
  ROBOFLOW_BINARY="$<TARGET_FILE:roboflow>"
  ROBOFLOW_LANG_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
