file(GLOB roboflow_control_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
roboflow_add_test(control_test
  SOURCES ${roboflow_control_tests}
  DEPS roboflow::control
  TIMEOUT 300)
