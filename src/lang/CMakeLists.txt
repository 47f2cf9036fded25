# The RoboFlow language: the program model, the program file reader, the
# parser and the validator (analysis). Independent of the simulator; running a
# program is the interpreter module's, drawing and default programs are
# authoring's.
file(GLOB roboflow_lang_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
roboflow_add_module(lang
  SOURCES ${roboflow_lang_sources}
  PUBLIC_DEPS roboflow::core
  PRIVATE_DEPS roboflow::yaml yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
