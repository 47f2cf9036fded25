# Scenario, demonstration and suite files: typed models, strict loaders,
# seeded randomization and full write-back.
file(GLOB roboflow_scenario_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
roboflow_add_module(scenario
  SOURCES ${roboflow_scenario_sources}
  PUBLIC_DEPS roboflow::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS roboflow::yaml yaml-cpp fmt::fmt assimp::assimp)
