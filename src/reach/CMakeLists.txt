# Where a scenario's robot can reach on its surfaces, with a top and a side
# grasp, through the manipulate step's own IK check; and that map drawn over
# a rendered plan view of the world (`roboflow reach`, docs/cli.md).
roboflow_add_module(reach
  SOURCES reach.cc
  PUBLIC_DEPS roboflow::control roboflow::world roboflow::render roboflow::core Eigen3::Eigen
  PRIVATE_DEPS fmt::fmt opencv_imgproc)
