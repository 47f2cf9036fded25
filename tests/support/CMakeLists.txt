# Shared GoogleTest main: any MuJoCo warning inside a test fails that test.
add_library(roboflow_test_support STATIC test_main.cc)
add_library(roboflow::test_support ALIAS roboflow_test_support)
target_include_directories(roboflow_test_support PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(roboflow_test_support PUBLIC roboflow::core GTest::gtest GTest::gmock
  PRIVATE roboflow_warnings)
target_compile_definitions(roboflow_test_support PUBLIC
  ROBOFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The one process runner of the tests that run the built `roboflow` binary
# (roboflow_add_cli_test links it).
add_library(roboflow_test_process STATIC process.cc)
add_library(roboflow::test_process ALIAS roboflow_test_process)
target_link_libraries(roboflow_test_process PUBLIC roboflow_test_support PRIVATE roboflow_warnings)
if(TARGET roboflow)
  target_compile_definitions(roboflow_test_process PRIVATE ROBOFLOW_BINARY="$<TARGET_FILE:roboflow>")
endif()
