roboflow_suite: 1
name: block_in_drawer
# The measurement of README.md's block_in_drawer table: the four scenarios,
# seeds 0-5 (the default suite runs seed 1 of each).
entries:
  - program: block_in_drawer.flow.yaml
    scenarios:
      - in_demo.scenario.yaml
      - in_block_moved.scenario.yaml
      - in_no_block.scenario.yaml
      - in_marker_hidden.scenario.yaml
    seeds: 6
