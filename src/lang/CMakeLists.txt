# The RoboFlow language: program model, parser and validator, interpreter,
# default programs, DOT drawing. Independent of the simulator.
file(GLOB roboflow_lang_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
roboflow_add_module(lang
  SOURCES ${roboflow_lang_sources}
  PUBLIC_DEPS roboflow::core
  PRIVATE_DEPS roboflow::yaml yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
