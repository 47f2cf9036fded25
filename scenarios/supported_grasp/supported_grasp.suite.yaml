roboflow_suite: 1
name: supported_grasp
# The task's four scenarios at seeds 0-3 (scenarios/supported_grasp/README.md
# has the outcome of every job); the default suite runs fewer.
entries:
  - program: supported_grasp.flow.yaml
    scenarios:
      - no_push.scenario.yaml
      - one_push.scenario.yaml
      - two_pushes.scenario.yaml
      - out_of_reach.scenario.yaml
    seeds: 4
