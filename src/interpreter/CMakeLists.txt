# The small-step interpreter of RoboFlow programs (language.md §4). It sees
# the robot only through interpreter::World, so it runs against a scripted
# world in tests and against the simulator in real runs.
roboflow_add_module(interpreter
  SOURCES interpreter.cc scripted_world.cc trace.cc
  PUBLIC_DEPS roboflow::lang nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt)
