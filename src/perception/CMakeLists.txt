# Perception from one RGB-D frame (support surface, objects, ArUco markers in
# the robot base frame) and landmark matching; docs/perception.md.
roboflow_add_module(perception
  SOURCES markers.cc matching.cc objects.cc perception.cc point_cloud.cc sensor_noise.cc support_surface.cc
  PUBLIC_DEPS roboflow::render Eigen3::Eigen opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_calib3d opencv_aruco fmt::fmt)
