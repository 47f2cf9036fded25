# Object and furniture MJCF builders and the composition of a scenario's world
# into one MuJoCo model (robot + floor + furniture + objects + markers).
roboflow_add_module(world
  SOURCES builders.cc changes.cc collision.cc compose.cc layout_check.cc marker.cc mesh.cc mjcf.cc placement.cc
          scene_buffers.cc world_index.cc
  PUBLIC_DEPS roboflow::core roboflow::scenario opencv_core
  PRIVATE_DEPS roboflow::render opencv_aruco opencv_imgproc assimp::assimp tinyxml2::tinyxml2 fmt::fmt)

# world::DecodeImage, for tests: through OpenCV's imgcodecs, which the
# roboflow binary does not link (marker_decode.cc says why).
roboflow_add_module(world_image_io
  SOURCES marker_decode.cc
  PUBLIC_DEPS roboflow::world opencv_core
  PRIVATE_DEPS opencv_imgcodecs)
