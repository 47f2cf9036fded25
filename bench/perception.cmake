# One perception frame (render + read-back + processing) against the bare
# render + read-back at the same settings; processing stages alone. The scene
# is the perception tests' (PR2 in front of a table, tests/perception/scene.cc);
# the further supports' cost also on a cabinet with an open drawer (composed).
roboflow_add_bench(perception_bench
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/perception_bench.cc ${PROJECT_SOURCE_DIR}/tests/perception/scene.cc
  DEPS roboflow::perception roboflow::world roboflow::scenario roboflow::render roboflow::core opencv_aruco
    opencv_imgcodecs fmt::fmt)
target_include_directories(perception_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/perception)
