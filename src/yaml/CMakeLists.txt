# Strict, located YAML reading shared by every file format.
roboflow_add_module(yaml
  SOURCES reader.cc
  PUBLIC_DEPS roboflow::core yaml-cpp
  PRIVATE_DEPS fmt::fmt)
