cmake_minimum_required(VERSION 3.25)
project(roboflow_sim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ROBOFLOW_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(ROBOFLOW_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ROBOFLOW_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(ROBOFLOW_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Third-party packages, all from Debian bookworm (scripts/setup installs them).
find_package(mujoco 2.2.2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco videoio)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GRAPHVIZ REQUIRED IMPORTED_TARGET libgvc libcgraph)

include(cmake/RoboflowModules.cmake)

# One folder per module under src/, each with its own CMakeLists.txt and one
# library target roboflow::<module>. Modules are discovered, so adding one does
# not touch this file.
file(GLOB roboflow_module_lists CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/CMakeLists.txt)
foreach(module_list IN LISTS roboflow_module_lists)
  get_filename_component(module_dir ${module_list} DIRECTORY)
  add_subdirectory(${module_dir})
endforeach()

if(ROBOFLOW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB roboflow_test_lists CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*/CMakeLists.txt)
  foreach(test_list IN LISTS roboflow_test_lists)
    get_filename_component(test_dir ${test_list} DIRECTORY)
    # Fuzz targets need clang's libFuzzer: only with ROBOFLOW_FUZZ (below).
    if(NOT test_dir MATCHES "/tests/fuzz$")
      add_subdirectory(${test_dir})
    endif()
  endforeach()
endif()

if(ROBOFLOW_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(ROBOFLOW_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
