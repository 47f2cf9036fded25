# `roboflow run` and `roboflow demo`: one job (check the request, load the
# inputs, simulate, judge; its result record and trace), the trace's
# pictures and video, and the demonstration recorder. docs/procedures.md.
file(GLOB roboflow_run_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
roboflow_add_module(run
  SOURCES ${roboflow_run_sources}
  PUBLIC_DEPS roboflow::procedures roboflow::record roboflow::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS roboflow::authoring roboflow::traceviz fmt::fmt)
