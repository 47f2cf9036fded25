# The run module, fast or on short horizons: what a job reads and its id,
# loading and cross-checking its inputs, the bad inputs of a run, the other
# ways a run ends (budgets, unstable physics, a missed grasp, no path), trace
# pictures that change nothing in the world they show, and the
# demonstration recorder on a few poses.
roboflow_add_test(run_test
  SOURCES job_test.cc inputs_test.cc job_inputs_test.cc outcomes_test.cc media_test.cc demo_recorder_test.cc
  DEPS roboflow::run roboflow::batch
  TIMEOUT 300)

# End to end on the real simulation: a few runs of the blocks_in_box loop and
# a recorded demonstration (tens of seconds).
roboflow_add_test(run_e2e_test
  SOURCES run_e2e_test.cc
  DEPS roboflow::run
  TIMEOUT 900)

# The pictures contract (docs/determinism.md): every scenario of the default
# suite run with --images --video, with --images and without pictures gives
# the same trace and result. 33 short runs of the built binary, one test per
# scenario; `ctest -L contract` runs it alone.
roboflow_add_cli_test(images_contract_test
  SOURCES images_contract_test.cc
  DEPS roboflow::scenario nlohmann_json::nlohmann_json
  LABELS contract
  TIMEOUT 900)
