roboflow_suite: 1
name: trash_cleanup
# The task's five scenarios with seeds 0-3: the table in
# scenarios/trash_cleanup/README.md and docs/paper_tasks.md was measured with
# `roboflow batch scenarios/trash_cleanup/trash_cleanup.suite.yaml`.
entries:
  - program: trash_cleanup.flow.yaml
    scenarios:
      - both_tables.scenario.yaml
      - one_table.scenario.yaml
      - bottle_only.scenario.yaml
      - out_of_reach.scenario.yaml
      - cart_in_the_way.scenario.yaml
    seeds: 4
