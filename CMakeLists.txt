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
option(ROBOFLOW_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/test --sanitize)" OFF)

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
# OMPL (libompl-dev, 1.5.x): the arm's joint-space planner (src/control,
# docs/control.md). Its CMake package gives variables only; one imported
# target keeps the modules' link lines alike. Only libompl itself is linked:
# the package also lists Boost's development links and ODE, which Debian's
# libompl-dev does not pull in (libompl.so brings its Boost runtime along).
find_package(ompl 1.5 REQUIRED)
list(GET OMPL_LIBRARIES 0 roboflow_ompl_library)
add_library(roboflow_ompl INTERFACE)
target_include_directories(roboflow_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(roboflow_ompl INTERFACE ${roboflow_ompl_library})
add_library(ompl::ompl ALIAS roboflow_ompl)

include(cmake/RoboflowModules.cmake)

if(ROBOFLOW_SANITIZE)
  # docs/testing.md: every target of the tree is instrumented; the Debian
  # libraries (MuJoCo, OpenCV, Graphviz, ...) are not.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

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
    add_subdirectory(${test_dir})
  endforeach()

  # roboflow_unit_tests: every test executable that does not run the
  # `roboflow` binary (those are the command-line end-to-end tests), which is
  # what scripts/test --sanitize builds and runs.
  add_custom_target(roboflow_unit_tests)
  get_property(roboflow_test_targets GLOBAL PROPERTY ROBOFLOW_TEST_TARGETS)
  foreach(test_target IN LISTS roboflow_test_targets)
    get_target_property(test_dependencies ${test_target} MANUALLY_ADDED_DEPENDENCIES)
    if(NOT "roboflow" IN_LIST test_dependencies)
      add_dependencies(roboflow_unit_tests ${test_target})
    endif()
  endforeach()
endif()

if(ROBOFLOW_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# The libFuzzer programs (clang only); with tests on, the loop above has
# read tests/fuzz already.
if(ROBOFLOW_FUZZ AND NOT ROBOFLOW_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()
