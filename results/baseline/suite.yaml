# Written by roboflow batch: the suite as run, with its resolved job list.

roboflow_suite: 1
name: default
entries:
  - program: blocks_in_box/blocks_in_box.flow.yaml
    scenarios:
      - blocks_in_box/big_block.scenario.yaml
      - blocks_in_box/bin_out_of_reach.scenario.yaml
      - blocks_in_box/block_added_mid_run.scenario.yaml
      - blocks_in_box/block_out_of_view.scenario.yaml
      - blocks_in_box/five_blocks.scenario.yaml
      - blocks_in_box/one_block.scenario.yaml
      - blocks_in_box/three_blocks.scenario.yaml
      - blocks_in_box/zero_blocks.scenario.yaml
    seeds: [0, 1, 2]
  - program: blocks_in_box/blocks_in_box_similar.flow.yaml
    scenarios:
      - blocks_in_box/raised_similarity/big_block.scenario.yaml
    seeds: [0, 1, 2]
  - program: blocks_in_box/go_and_put.flow.yaml
    scenarios:
      - blocks_in_box/cart_in_the_way.scenario.yaml
      - blocks_in_box/from_afar.scenario.yaml
    seeds: [0, 1, 2]
batch:
  suite_file: /work/wt-plan/scenarios/default.suite.yaml
  shard: 1/1
  jobs:
    - {job: "2639df70312c", index: 0, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/big_block.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "45ebde0cbd32", index: 1, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/big_block.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "5dcc67d572c2", index: 2, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/big_block.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "ee2290255a4c", index: 3, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/bin_out_of_reach.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "208872f1efe1", index: 4, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/bin_out_of_reach.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "cfd1f419fb27", index: 5, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/bin_out_of_reach.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "ac68a2aba9d0", index: 6, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_added_mid_run.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "3195e9a75016", index: 7, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_added_mid_run.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "41abccb1532c", index: 8, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_added_mid_run.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "07c7befea3d1", index: 9, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_out_of_view.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "552361e95f9c", index: 10, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_out_of_view.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "f16e1b488aef", index: 11, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_out_of_view.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "17d20265c799", index: 12, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/five_blocks.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "6f3bab246220", index: 13, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/five_blocks.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "cfdd6a8cd748", index: 14, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/five_blocks.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "16bd4b9c04f0", index: 15, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/one_block.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "414bd7154c68", index: 16, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/one_block.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "9df111928eae", index: 17, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/one_block.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "581b27f19672", index: 18, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/three_blocks.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "aa7bc60f5c13", index: 19, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/three_blocks.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "19b0997db29f", index: 20, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/three_blocks.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "0d15129831f8", index: 21, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/zero_blocks.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "33f81887b884", index: 22, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/zero_blocks.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "5fb40d7344f1", index: 23, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/zero_blocks.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "49842454f411", index: 24, entry: 1, program: blocks_in_box/blocks_in_box_similar.flow.yaml, scenario: blocks_in_box/raised_similarity/big_block.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "c0ed5ca27dbb", index: 25, entry: 1, program: blocks_in_box/blocks_in_box_similar.flow.yaml, scenario: blocks_in_box/raised_similarity/big_block.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "005b2e52d241", index: 26, entry: 1, program: blocks_in_box/blocks_in_box_similar.flow.yaml, scenario: blocks_in_box/raised_similarity/big_block.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "c4355dc5d7d1", index: 27, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/cart_in_the_way.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "e36b9424f085", index: 28, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/cart_in_the_way.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "fe95e36df818", index: 29, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/cart_in_the_way.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "ea2d36178239", index: 30, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/from_afar.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "c5f80aff3b6f", index: 31, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/from_afar.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "a597d61596e8", index: 32, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/from_afar.scenario.yaml, seed: 2, sweep: {}, expect: true}
