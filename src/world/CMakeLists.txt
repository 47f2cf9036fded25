# Object and furniture MJCF builders and the composition of a scenario's world
# into one MuJoCo model (robot + floor + furniture + objects + markers).
roboflow_add_module(world
  SOURCES builders.cc changes.cc collision.cc compose.cc layout_check.cc marker.cc mesh.cc mjcf.cc placement.cc
          scene_buffers.cc world_index.cc
  PUBLIC_DEPS roboflow::core roboflow::scenario opencv_core
  PRIVATE_DEPS roboflow::render opencv_aruco opencv_imgproc opencv_imgcodecs assimp::assimp tinyxml2::tinyxml2 fmt::fmt)
