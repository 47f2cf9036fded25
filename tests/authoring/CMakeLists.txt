roboflow_add_test(authoring_test
  SOURCES default_program_test.cc dot_test.cc yaml_writer_test.cc
  DEPS roboflow::authoring roboflow::interpreter roboflow::lang PkgConfig::GRAPHVIZ)

# `roboflow dot` run as a process, so exit codes and streams are the real ones.
roboflow_add_test(dot_command_test SOURCES dot_command_test.cc DEPS roboflow::core)
add_dependencies(dot_command_test roboflow)
target_compile_definitions(dot_command_test PRIVATE ROBOFLOW_BIN="$<TARGET_FILE:roboflow>")
