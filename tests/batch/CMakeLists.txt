# A stand-in for `roboflow run` that the batch tests run as their worker
# (ROBOFLOW_BATCH_WORKER): same arguments, spec-shaped result.json,
# faults on request.
add_executable(batch_test_worker test_worker.cc)
target_link_libraries(batch_test_worker PRIVATE roboflow::core roboflow::lang roboflow::interpreter yaml-cpp
  nlohmann_json::nlohmann_json roboflow_warnings)

# The library's parts, in process.
roboflow_add_test(batch_test
  SOURCES job_test.cc slurm_test.cc record_test.cc report_test.cc process_test.cc output_test.cc compare_test.cc merge_test.cc
    report_images_test.cc peak_memory_test.cc
  DEPS roboflow::batch roboflow::core nlohmann_json::nlohmann_json opencv_imgcodecs opencv_core
  TIMEOUT 120)
# report_images_test.cc tests the report's internal thumbnail function.
target_include_directories(batch_test PRIVATE ${PROJECT_SOURCE_DIR}/src/batch)

# `roboflow batch`, `merge` and `compare` run as processes, with the test
# worker, so exit codes, signals, kills and streams are the real ones.
roboflow_add_test(batch_command_test
  SOURCES batch_test.cc
  DEPS roboflow::batch roboflow::core nlohmann_json::nlohmann_json
  TIMEOUT 300)
add_dependencies(batch_command_test roboflow batch_test_worker)
target_compile_definitions(batch_command_test PRIVATE
  ROBOFLOW_BIN="$<TARGET_FILE:roboflow>"
  TEST_WORKER_BIN="$<TARGET_FILE:batch_test_worker>")

# `roboflow batch` with real `roboflow run` workers on four short jobs: --jobs
# 1, --jobs 2 and two merged shards record the same (docs/determinism.md).
roboflow_add_cli_test(batch_determinism_test
  SOURCES batch_determinism_test.cc
  DEPS nlohmann_json::nlohmann_json
  LABELS contract
  TIMEOUT 600)

# report.html and a replay page in a real browser (chromium-headless-shell)
# and through tidy (scripts/setup installs both; a missing one fails the test,
# saying so, rather than skipping it).
roboflow_add_test(batch_browser_test
  SOURCES report_browser_test.cc
  DEPS roboflow::core nlohmann_json::nlohmann_json opencv_imgcodecs opencv_core
  TIMEOUT 120)
add_dependencies(batch_browser_test roboflow batch_test_worker)
target_compile_definitions(batch_browser_test PRIVATE
  ROBOFLOW_BIN="$<TARGET_FILE:roboflow>"
  TEST_WORKER_BIN="$<TARGET_FILE:batch_test_worker>")
