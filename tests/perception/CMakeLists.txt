# Perception tests: scenes with the PR2 (models/pr2/pr2.xml) in front of a
# table, rendered with the perception preset; ground truth from the simulator.
roboflow_add_test(perception_test
  SOURCES markers_test.cc matching_test.cc objects_test.cc perception_test.cc point_cloud_test.cc
    support_surface_test.cc scene.cc truth.cc
  DEPS roboflow::perception roboflow::render roboflow::core opencv_aruco opencv_imgcodecs fmt::fmt
  TIMEOUT 300)
