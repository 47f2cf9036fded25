# Navigation: static map from the compiled model, configuration space, A*
# planner, base laser, holonomic path follower and the navigator that ties
# them together as a control::Controller.
file(GLOB roboflow_nav_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
roboflow_add_module(nav
  SOURCES ${roboflow_nav_sources}
  PUBLIC_DEPS roboflow::core roboflow::control mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt opencv_core opencv_imgproc)
