roboflow_add_test(interpreter_test
  SOURCES interpreter_test.cc trace_test.cc scripted_world_test.cc
  DEPS roboflow::interpreter)
