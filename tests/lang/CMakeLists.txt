roboflow_add_test(lang_test
  SOURCES file_reader_test.cc parser_test.cc analysis_test.cc corpus_test.cc
  DEPS roboflow::lang
  TIMEOUT 120)
target_compile_definitions(lang_test PRIVATE
  ROBOFLOW_LANG_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
