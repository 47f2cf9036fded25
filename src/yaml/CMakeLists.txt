# Strict, located YAML reading shared by every file format, and the scalar
# rule of the writers.
roboflow_add_module(yaml
  SOURCES reader.cc writer.cc
  PUBLIC_DEPS roboflow::core yaml-cpp
  PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json)
