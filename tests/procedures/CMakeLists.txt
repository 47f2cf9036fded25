# The procedures' parts, each on its own: trace details, output names,
# scenario events and goal checks on robot-less worlds (fast); the robot's
# skills, look_at, navigate, manipulate's phases and the world adapter on
# small PR2 scenes with short horizons. Plus, until they move with the run
# module, the bad inputs and other endings of a run.
roboflow_add_test(procedures_test
  SOURCES goal_test.cc trace_json_test.cc outputs_test.cc scenario_events_test.cc sim_robot_test.cc
          look_at_test.cc navigate_test.cc manipulate_test.cc sim_world_test.cc job_inputs_test.cc outcomes_test.cc
  DEPS roboflow::procedures
  TIMEOUT 300)

# End to end on the real simulation: a few runs of the blocks_in_box loop and
# a recorded demonstration (tens of seconds).
roboflow_add_test(procedures_e2e_test
  SOURCES run_e2e_test.cc
  DEPS roboflow::procedures
  TIMEOUT 900)

# The `roboflow run` / `roboflow demo` commands: exit codes and messages.
roboflow_add_test(run_cli_test
  SOURCES run_cli_test.cc
  DEPS roboflow::core
  TIMEOUT 300)
add_dependencies(run_cli_test roboflow)
target_compile_definitions(run_cli_test PRIVATE ROBOFLOW_BINARY="$<TARGET_FILE:roboflow>")
