# Authoring RoboFlow programs: the default program of a demonstration
# (language.md §5), writing programs back to *.flow.yaml, and drawing them
# with Graphviz.
roboflow_add_module(authoring
  SOURCES default_program.cc dot.cc yaml_writer.cc
  PUBLIC_DEPS roboflow::lang
  PRIVATE_DEPS roboflow::yaml fmt::fmt PkgConfig::GRAPHVIZ)
