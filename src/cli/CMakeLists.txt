# The `roboflow` executable: one file per subcommand.
file(GLOB roboflow_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(roboflow ${roboflow_cli_sources})
target_link_libraries(roboflow PRIVATE roboflow::core roboflow::lang roboflow::authoring roboflow::yaml roboflow::world roboflow::scenario roboflow::render roboflow::run roboflow::actions roboflow::batch roboflow::reach nlohmann_json::nlohmann_json CLI11::CLI11 fmt::fmt roboflow_warnings)
set_target_properties(roboflow PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
