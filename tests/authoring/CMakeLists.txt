roboflow_add_test(authoring_test
  SOURCES default_program_test.cc dot_test.cc yaml_writer_test.cc
  DEPS roboflow::authoring roboflow::interpreter roboflow::lang PkgConfig::GRAPHVIZ)
