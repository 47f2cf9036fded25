# The command line end to end: the built `roboflow` run as a child process
# (test_support/process.h), so exit codes, signals, stdout and stderr are the
# real ones. One executable; ctest runs its cases in parallel.
#  - dot_command_test: `roboflow dot` (stdout, files, edge coverage, errors)
#  - run_cli_test: `roboflow run` / `roboflow demo` on bad input and under the
#    batch's test faults; what every command shares (-o/--out, an unknown
#    command, errors on stderr only)
#  - reach_cli_test: `roboflow reach` (the summary, --json, the PNG, errors)
#  - validate_cli_test: `roboflow validate` on the lang corpus and on
#    scenarios composed into their world
roboflow_add_cli_test(cli_test
  SOURCES dot_command_test.cc reach_cli_test.cc run_cli_test.cc validate_cli_test.cc
  DEPS roboflow::core nlohmann_json::nlohmann_json opencv_imgcodecs opencv_core
  TIMEOUT 300)
target_compile_definitions(cli_test PRIVATE ROBOFLOW_LANG_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/lang")
