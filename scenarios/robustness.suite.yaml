roboflow_suite: 1
name: robustness
# How the paper's Fig. 8(a) loop on three blocks holds up when the world is
# not the one it was written for (docs/batch.md "Sweeps"): one quantity per
# entry, the others at the scenario's own values, the same seeds for each
# value. Run: roboflow batch scenarios/robustness.suite.yaml -o results/robustness
entries:
  # Every object's friction coefficients times the value (blocks and the box;
  # the table's and the gripper pads' stay).
  - program: blocks_in_box/blocks_in_box.flow.yaml
    scenarios: [blocks_in_box/three_blocks.scenario.yaml]
    seeds: 5
    sweep: {friction: [0.05, 0.3, 0.6, 1, 1.5]}
  # Every object's mass times the value: a block weighs 75 g at 1, 750 g at 10.
  - program: blocks_in_box/blocks_in_box.flow.yaml
    scenarios: [blocks_in_box/three_blocks.scenario.yaml]
    seeds: 5
    sweep: {mass: [0.5, 1, 2, 4, 10]}
  # The Kinect noise model's magnitudes times the value: 0 the rendered
  # frames exactly, 1 the model, 2 twice its noise and dropout.
  - program: blocks_in_box/blocks_in_box.flow.yaml
    scenarios: [blocks_in_box/three_blocks.scenario.yaml]
    seeds: 5
    sweep: {sensor_noise: [0, 0.5, 1, 2, 4]}
