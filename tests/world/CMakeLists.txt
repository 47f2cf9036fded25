roboflow_add_test(world_test
  SOURCES builders_test.cc compose_test.cc marker_test.cc mesh_test.cc mjcf_test.cc
  DEPS roboflow::world roboflow::scenario opencv_imgproc fmt::fmt
  TIMEOUT 300)
