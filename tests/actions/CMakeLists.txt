roboflow_add_test(actions_test
  SOURCES loader_test.cc writer_test.cc
  DEPS roboflow::actions
  TIMEOUT 60)
