# The procedures' parts, each on its own: trace details, output names,
# scenario events and goal checks on robot-less worlds (fast); the robot's
# skills, look_at, navigate, manipulate's phases and the world adapter on
# small PR2 scenes with short horizons.
roboflow_add_test(procedures_test
  SOURCES goal_test.cc trace_json_test.cc outputs_test.cc scenario_events_test.cc sim_robot_test.cc
          look_at_test.cc navigate_test.cc manipulate_test.cc effect_test.cc sim_world_test.cc
  DEPS roboflow::procedures
  TIMEOUT 300)

