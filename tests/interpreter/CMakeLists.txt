roboflow_add_test(interpreter_test
  SOURCES interpreter_test.cc trace_test.cc scripted_world_test.cc
  DEPS roboflow::interpreter)
roboflow_add_test(interpreter_property_test
  SOURCES interpreter_property_test.cc
  DEPS roboflow::interpreter roboflow::authoring roboflow::lang
  TIMEOUT 120)
