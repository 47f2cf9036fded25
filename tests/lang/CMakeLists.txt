roboflow_add_test(lang_test
  SOURCES parser_test.cc corpus_test.cc
  DEPS roboflow::lang
  TIMEOUT 120)
target_compile_definitions(lang_test PRIVATE
  ROBOFLOW_LANG_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
