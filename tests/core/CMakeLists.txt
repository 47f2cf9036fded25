roboflow_add_test(core_test
  SOURCES diagnostics_test.cc files_test.cc heap_test.cc mujoco_test.cc pr2_test.cc random_test.cc
  DEPS roboflow::core)
