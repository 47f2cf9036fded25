# Jobs per minute of `roboflow batch` with 1 and 2 workers: on the test
# worker of tests/batch (only built with the tests), and on the real default
# suite: this build against a baseline binary (ROBOFLOW_BENCH_BASELINE_BIN)
# or against fork + exec workers (ROBOFLOW_BATCH_EXEC=1), in the same run.
if(TARGET batch_test_worker)
  roboflow_add_bench(batch_bench
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/batch_bench.cc
    DEPS roboflow::batch nlohmann_json::nlohmann_json)
  add_dependencies(batch_bench batch_test_worker roboflow)
  target_compile_definitions(batch_bench PRIVATE TEST_WORKER_BIN="$<TARGET_FILE:batch_test_worker>"
    ROBOFLOW_BIN="$<TARGET_FILE:roboflow>")
endif()
