# Fast tests: goal checks on robot-less worlds, bad inputs of a run.
roboflow_add_test(procedures_test
  SOURCES goal_test.cc job_inputs_test.cc
  DEPS roboflow::procedures
  TIMEOUT 120)
