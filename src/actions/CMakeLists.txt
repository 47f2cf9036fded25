# Action files (docs/actions.md): the typed model, a strict located
# loader that the program validator and `roboflow run` call, and the writer
# `roboflow demo` records with.
roboflow_add_module(actions
  SOURCES loader.cc writer.cc
  PUBLIC_DEPS roboflow::core
  PRIVATE_DEPS roboflow::yaml yaml-cpp fmt::fmt)
