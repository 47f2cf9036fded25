roboflow_suite: 1
name: block_out_of_drawer
# The measurement of README.md's block_out_of_drawer table: the five
# scenarios, seeds 0-5 (the default suite runs seed 1 of each).
entries:
  - program: block_out_of_drawer.flow.yaml
    scenarios:
      - out_demo.scenario.yaml
      - out_block_moved.scenario.yaml
      - out_no_block.scenario.yaml
      - out_block_hidden.scenario.yaml
      - out_marker_hidden.scenario.yaml
    seeds: 6
