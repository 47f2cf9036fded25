# Perception tests: scenes with the PR2 (models/pr2/pr2.xml) in front of a
# table, rendered with the perception preset; ground truth from the simulator.
roboflow_add_test(perception_test
  SOURCES markers_test.cc matching_test.cc objects_test.cc perception_test.cc point_cloud_test.cc sensor_noise_test.cc
    support_surface_test.cc scene.cc truth.cc
  DEPS roboflow::perception roboflow::render roboflow::core opencv_aruco opencv_imgcodecs fmt::fmt
  TIMEOUT 300)

# The same on worlds composed from the project's scenario files, when the
# world and scenario modules are part of the build.
if(TARGET roboflow_world AND TARGET roboflow_scenario)
  roboflow_add_test(perception_world_test
    SOURCES world_test.cc scene.cc
    DEPS roboflow::perception roboflow::world roboflow::scenario roboflow::render roboflow::core opencv_aruco
      opencv_imgcodecs fmt::fmt
    TIMEOUT 120)
endif()
