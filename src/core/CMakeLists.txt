roboflow_add_module(core
  SOURCES diagnostics.cc exit_codes.cc files.cc heap.cc mujoco.cc paths.cc pr2.cc random.cc version.cc
  PUBLIC_DEPS mujoco::mujoco
  PRIVATE_DEPS fmt::fmt)
target_compile_definitions(roboflow_core PRIVATE
  ROBOFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROBOFLOW_VERSION="${PROJECT_VERSION}")
