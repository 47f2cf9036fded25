file(GLOB roboflow_nav_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
roboflow_add_test(nav_test
  SOURCES ${roboflow_nav_tests}
  DEPS roboflow::nav roboflow::control roboflow::world roboflow::scenario fmt::fmt
  TIMEOUT 600)
