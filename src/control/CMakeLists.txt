# Robot skills on the simulated PR2: IK, arm motion, gripper, head, and the
# stepping loop every per-step controller runs in.
file(GLOB roboflow_control_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
roboflow_add_module(control
  SOURCES ${roboflow_control_sources}
  PUBLIC_DEPS roboflow::core Eigen3::Eigen mujoco::mujoco
  PRIVATE_DEPS fmt::fmt ompl::ompl)
