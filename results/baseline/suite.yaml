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
  - program: stack_cups/stack_cups.flow.yaml
    scenarios:
      - stack_cups/cup_added_mid_run.scenario.yaml
      - stack_cups/three_cups.scenario.yaml
      - stack_cups/two_cups.scenario.yaml
    seeds: [0, 1, 2]
  - program: stack_cups/stack_cups.flow.yaml
    scenarios:
      - stack_cups/four_cups.scenario.yaml
    seeds: [0, 1]
  - program: adaptive_grasp/adaptive_grasp.flow.yaml
    scenarios:
      - adaptive_grasp/out_of_reach.scenario.yaml
      - adaptive_grasp/side_blocked.scenario.yaml
      - adaptive_grasp/side_unreachable.scenario.yaml
      - adaptive_grasp/side_works.scenario.yaml
    seeds: [0, 1, 2]
  - program: cups_in_box/put_cups_in_box.flow.yaml
    scenarios:
      - cups_in_box/one_cup.scenario.yaml
      - cups_in_box/two_cups.scenario.yaml
    seeds: [0, 1]
  - program: cups_in_box/put_cups_in_box.flow.yaml
    scenarios:
      - cups_in_box/three_cups.scenario.yaml
    seeds: [0, 1, 2]
  - program: nav_retry/nav_retry.flow.yaml
    scenarios:
      - nav_retry/blocked_for_good.scenario.yaml
      - nav_retry/blocked_then_cleared.scenario.yaml
      - nav_retry/clear_path.scenario.yaml
      - nav_retry/cleared_late.scenario.yaml
    seeds: [0]
  - program: object_types/object_types.flow.yaml
    scenarios:
      - object_types/eraser.scenario.yaml
      - object_types/sponge.scenario.yaml
      - object_types/tall_block.scenario.yaml
      - object_types/wide_blocks.scenario.yaml
    seeds: [0, 1]
  - program: object_types/object_types.flow.yaml
    scenarios:
      - object_types/larger_blocks.scenario.yaml
    seeds: [0, 1, 2]
  - program: supported_grasp/supported_grasp.flow.yaml
    scenarios:
      - supported_grasp/no_push.scenario.yaml
      - supported_grasp/one_push.scenario.yaml
      - supported_grasp/out_of_reach.scenario.yaml
      - supported_grasp/two_pushes.scenario.yaml
    seeds: [0, 1]
  - program: trash_cleanup/trash_cleanup.flow.yaml
    scenarios:
      - trash_cleanup/bottle_only.scenario.yaml
      - trash_cleanup/cart_in_the_way.scenario.yaml
      - trash_cleanup/out_of_reach.scenario.yaml
    seeds: [0]
  - program: search_and_pick/search_and_pick.flow.yaml
    scenarios:
      - search_and_pick/found_ahead.scenario.yaml
      - search_and_pick/found_left.scenario.yaml
      - search_and_pick/found_right.scenario.yaml
      - search_and_pick/nowhere.scenario.yaml
      - search_and_pick/second_place.scenario.yaml
    seeds: [1]
  - program: drawer/open_drawer.flow.yaml
    scenarios:
      - drawer/closed.scenario.yaml
      - drawer/half_open.scenario.yaml
      - drawer/marker_hidden.scenario.yaml
      - drawer/robot_shifted.scenario.yaml
      - drawer/too_far.scenario.yaml
    seeds: [1]
  - program: drawer/close_drawer.flow.yaml
    scenarios:
      - drawer/close_fully_open.scenario.yaml
      - drawer/close_no_card.scenario.yaml
      - drawer/close_opened_by_event.scenario.yaml
      - drawer/close_reopened.scenario.yaml
    seeds: [1]
  - program: drawer/block_in_drawer.flow.yaml
    scenarios:
      - drawer/in_block_moved.scenario.yaml
      - drawer/in_demo.scenario.yaml
      - drawer/in_marker_hidden.scenario.yaml
      - drawer/in_no_block.scenario.yaml
    seeds: [1]
  - program: drawer/block_out_of_drawer.flow.yaml
    scenarios:
      - drawer/out_block_hidden.scenario.yaml
      - drawer/out_block_moved.scenario.yaml
      - drawer/out_demo.scenario.yaml
      - drawer/out_marker_hidden.scenario.yaml
      - drawer/out_no_block.scenario.yaml
    seeds: [1]
batch:
  suite_file: /work/main/scenarios/default.suite.yaml
  shard: 1/1
  jobs:
    - {job: "57a3137095a1", index: 0, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/big_block.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "d2f80c39c546", index: 1, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/big_block.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "e5044f5439ee", index: 2, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/big_block.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "42e23e0a3159", index: 3, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/bin_out_of_reach.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "61a09bb1e012", index: 4, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/bin_out_of_reach.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "c845aaaaa1e5", index: 5, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/bin_out_of_reach.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "f4605a4a2e5d", index: 6, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_added_mid_run.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "fe19f67236fc", index: 7, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_added_mid_run.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "cfa897f237e8", index: 8, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_added_mid_run.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "41800e7f3832", index: 9, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_out_of_view.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "284dfb11f036", index: 10, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_out_of_view.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "d9613cb92ade", index: 11, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/block_out_of_view.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "53a24a9ca389", index: 12, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/five_blocks.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "8d62f5d92425", index: 13, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/five_blocks.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "7ce24502830e", index: 14, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/five_blocks.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "9d1793157a8b", index: 15, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/one_block.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "677f581d7342", index: 16, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/one_block.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "3975618dde85", index: 17, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/one_block.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "7dbb3a44e582", index: 18, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/three_blocks.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "bcd98d7f558c", index: 19, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/three_blocks.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "e5a05d60e976", index: 20, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/three_blocks.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "4d2af139a085", index: 21, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/zero_blocks.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "34f8ac0fbba5", index: 22, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/zero_blocks.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "3dc553565837", index: 23, entry: 0, program: blocks_in_box/blocks_in_box.flow.yaml, scenario: blocks_in_box/zero_blocks.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "853e99b8c504", index: 24, entry: 1, program: blocks_in_box/blocks_in_box_similar.flow.yaml, scenario: blocks_in_box/raised_similarity/big_block.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "de5795898552", index: 25, entry: 1, program: blocks_in_box/blocks_in_box_similar.flow.yaml, scenario: blocks_in_box/raised_similarity/big_block.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "9a4402ad668f", index: 26, entry: 1, program: blocks_in_box/blocks_in_box_similar.flow.yaml, scenario: blocks_in_box/raised_similarity/big_block.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "eacc7b65220b", index: 27, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/cart_in_the_way.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "bc08c12fe26b", index: 28, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/cart_in_the_way.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "30f0c5fa49e3", index: 29, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/cart_in_the_way.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "cc292ceb5514", index: 30, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/from_afar.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "fe0a125aa127", index: 31, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/from_afar.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "034bbdf776e0", index: 32, entry: 2, program: blocks_in_box/go_and_put.flow.yaml, scenario: blocks_in_box/from_afar.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "42bf37cb33aa", index: 33, entry: 3, program: stack_cups/stack_cups.flow.yaml, scenario: stack_cups/cup_added_mid_run.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "c336c5fcbdd6", index: 34, entry: 3, program: stack_cups/stack_cups.flow.yaml, scenario: stack_cups/cup_added_mid_run.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "dd46bd4a7233", index: 35, entry: 3, program: stack_cups/stack_cups.flow.yaml, scenario: stack_cups/cup_added_mid_run.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "398c29cbd90c", index: 36, entry: 3, program: stack_cups/stack_cups.flow.yaml, scenario: stack_cups/three_cups.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "1bc369f32128", index: 37, entry: 3, program: stack_cups/stack_cups.flow.yaml, scenario: stack_cups/three_cups.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "85ab95145897", index: 38, entry: 3, program: stack_cups/stack_cups.flow.yaml, scenario: stack_cups/three_cups.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "829ee6278ee7", index: 39, entry: 3, program: stack_cups/stack_cups.flow.yaml, scenario: stack_cups/two_cups.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "a79ceaf864e6", index: 40, entry: 3, program: stack_cups/stack_cups.flow.yaml, scenario: stack_cups/two_cups.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "09bc3cbe10d6", index: 41, entry: 3, program: stack_cups/stack_cups.flow.yaml, scenario: stack_cups/two_cups.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "772cc5006e4d", index: 42, entry: 4, program: stack_cups/stack_cups.flow.yaml, scenario: stack_cups/four_cups.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "194e00e321b8", index: 43, entry: 4, program: stack_cups/stack_cups.flow.yaml, scenario: stack_cups/four_cups.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "e61901d75618", index: 44, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/out_of_reach.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "dd2ae2340f1a", index: 45, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/out_of_reach.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "b70a123cbfde", index: 46, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/out_of_reach.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "7c054a47f5a0", index: 47, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/side_blocked.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "b693806b9a9f", index: 48, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/side_blocked.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "ec0fcb7645d6", index: 49, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/side_blocked.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "b3b59841b913", index: 50, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/side_unreachable.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "0fe4a8523d3f", index: 51, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/side_unreachable.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "62d9ccfa1938", index: 52, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/side_unreachable.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "ff9baa97c382", index: 53, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/side_works.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "10ea6c60d239", index: 54, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/side_works.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "1403bd1c8293", index: 55, entry: 5, program: adaptive_grasp/adaptive_grasp.flow.yaml, scenario: adaptive_grasp/side_works.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "f033eeba543a", index: 56, entry: 6, program: cups_in_box/put_cups_in_box.flow.yaml, scenario: cups_in_box/one_cup.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "61cddb4752bd", index: 57, entry: 6, program: cups_in_box/put_cups_in_box.flow.yaml, scenario: cups_in_box/one_cup.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "50b0cfec25dd", index: 58, entry: 6, program: cups_in_box/put_cups_in_box.flow.yaml, scenario: cups_in_box/two_cups.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "e694fa23b00e", index: 59, entry: 6, program: cups_in_box/put_cups_in_box.flow.yaml, scenario: cups_in_box/two_cups.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "2e26d8ce17ea", index: 60, entry: 7, program: cups_in_box/put_cups_in_box.flow.yaml, scenario: cups_in_box/three_cups.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "81ab2127718b", index: 61, entry: 7, program: cups_in_box/put_cups_in_box.flow.yaml, scenario: cups_in_box/three_cups.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "24a8fdfbf309", index: 62, entry: 7, program: cups_in_box/put_cups_in_box.flow.yaml, scenario: cups_in_box/three_cups.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "55f647a01d78", index: 63, entry: 8, program: nav_retry/nav_retry.flow.yaml, scenario: nav_retry/blocked_for_good.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "38b3f3cfd830", index: 64, entry: 8, program: nav_retry/nav_retry.flow.yaml, scenario: nav_retry/blocked_then_cleared.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "2394e2fbe72d", index: 65, entry: 8, program: nav_retry/nav_retry.flow.yaml, scenario: nav_retry/clear_path.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "29eeb75d48ad", index: 66, entry: 8, program: nav_retry/nav_retry.flow.yaml, scenario: nav_retry/cleared_late.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "6c575e6ec2a1", index: 67, entry: 9, program: object_types/object_types.flow.yaml, scenario: object_types/eraser.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "67fa32a0e514", index: 68, entry: 9, program: object_types/object_types.flow.yaml, scenario: object_types/eraser.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "3b765c1db014", index: 69, entry: 9, program: object_types/object_types.flow.yaml, scenario: object_types/sponge.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "503c5835ec03", index: 70, entry: 9, program: object_types/object_types.flow.yaml, scenario: object_types/sponge.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "788f63ee3354", index: 71, entry: 9, program: object_types/object_types.flow.yaml, scenario: object_types/tall_block.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "ddeadbef88ad", index: 72, entry: 9, program: object_types/object_types.flow.yaml, scenario: object_types/tall_block.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "dae288757ecf", index: 73, entry: 9, program: object_types/object_types.flow.yaml, scenario: object_types/wide_blocks.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "4cea21527694", index: 74, entry: 9, program: object_types/object_types.flow.yaml, scenario: object_types/wide_blocks.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "ff96dda1deb0", index: 75, entry: 10, program: object_types/object_types.flow.yaml, scenario: object_types/larger_blocks.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "a11343ab56d0", index: 76, entry: 10, program: object_types/object_types.flow.yaml, scenario: object_types/larger_blocks.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "7ebd6abc8064", index: 77, entry: 10, program: object_types/object_types.flow.yaml, scenario: object_types/larger_blocks.scenario.yaml, seed: 2, sweep: {}, expect: true}
    - {job: "55271f8eb01e", index: 78, entry: 11, program: supported_grasp/supported_grasp.flow.yaml, scenario: supported_grasp/no_push.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "b3ca562f8b7f", index: 79, entry: 11, program: supported_grasp/supported_grasp.flow.yaml, scenario: supported_grasp/no_push.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "b9702a9636bc", index: 80, entry: 11, program: supported_grasp/supported_grasp.flow.yaml, scenario: supported_grasp/one_push.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "9005791cd688", index: 81, entry: 11, program: supported_grasp/supported_grasp.flow.yaml, scenario: supported_grasp/one_push.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "4e5eeea81841", index: 82, entry: 11, program: supported_grasp/supported_grasp.flow.yaml, scenario: supported_grasp/out_of_reach.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "c7ed2f56deff", index: 83, entry: 11, program: supported_grasp/supported_grasp.flow.yaml, scenario: supported_grasp/out_of_reach.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "7dc0640888d4", index: 84, entry: 11, program: supported_grasp/supported_grasp.flow.yaml, scenario: supported_grasp/two_pushes.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "a548d516bc10", index: 85, entry: 11, program: supported_grasp/supported_grasp.flow.yaml, scenario: supported_grasp/two_pushes.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "361fb982479f", index: 86, entry: 12, program: trash_cleanup/trash_cleanup.flow.yaml, scenario: trash_cleanup/bottle_only.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "dec3666deea0", index: 87, entry: 12, program: trash_cleanup/trash_cleanup.flow.yaml, scenario: trash_cleanup/cart_in_the_way.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "f1059a3df6ed", index: 88, entry: 12, program: trash_cleanup/trash_cleanup.flow.yaml, scenario: trash_cleanup/out_of_reach.scenario.yaml, seed: 0, sweep: {}, expect: true}
    - {job: "f9f05111fbec", index: 89, entry: 13, program: search_and_pick/search_and_pick.flow.yaml, scenario: search_and_pick/found_ahead.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "f038ea88b618", index: 90, entry: 13, program: search_and_pick/search_and_pick.flow.yaml, scenario: search_and_pick/found_left.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "8ef0fb5859e4", index: 91, entry: 13, program: search_and_pick/search_and_pick.flow.yaml, scenario: search_and_pick/found_right.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "789e5c739f44", index: 92, entry: 13, program: search_and_pick/search_and_pick.flow.yaml, scenario: search_and_pick/nowhere.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "e6a5576c0731", index: 93, entry: 13, program: search_and_pick/search_and_pick.flow.yaml, scenario: search_and_pick/second_place.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "686825c994b2", index: 94, entry: 14, program: drawer/open_drawer.flow.yaml, scenario: drawer/closed.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "bb59f91a3b2b", index: 95, entry: 14, program: drawer/open_drawer.flow.yaml, scenario: drawer/half_open.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "f53dc9edeff6", index: 96, entry: 14, program: drawer/open_drawer.flow.yaml, scenario: drawer/marker_hidden.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "7939c626ed3e", index: 97, entry: 14, program: drawer/open_drawer.flow.yaml, scenario: drawer/robot_shifted.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "1ed7e94f9e2e", index: 98, entry: 14, program: drawer/open_drawer.flow.yaml, scenario: drawer/too_far.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "22950ab0c4ed", index: 99, entry: 15, program: drawer/close_drawer.flow.yaml, scenario: drawer/close_fully_open.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "397a79b7a78a", index: 100, entry: 15, program: drawer/close_drawer.flow.yaml, scenario: drawer/close_no_card.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "359f29a0597a", index: 101, entry: 15, program: drawer/close_drawer.flow.yaml, scenario: drawer/close_opened_by_event.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "1c6d2f24561a", index: 102, entry: 15, program: drawer/close_drawer.flow.yaml, scenario: drawer/close_reopened.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "915c1630364f", index: 103, entry: 16, program: drawer/block_in_drawer.flow.yaml, scenario: drawer/in_block_moved.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "36833525c2cd", index: 104, entry: 16, program: drawer/block_in_drawer.flow.yaml, scenario: drawer/in_demo.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "bab2cf280a2b", index: 105, entry: 16, program: drawer/block_in_drawer.flow.yaml, scenario: drawer/in_marker_hidden.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "2344a01d4297", index: 106, entry: 16, program: drawer/block_in_drawer.flow.yaml, scenario: drawer/in_no_block.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "11de43bf1071", index: 107, entry: 17, program: drawer/block_out_of_drawer.flow.yaml, scenario: drawer/out_block_hidden.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "24c3a6308068", index: 108, entry: 17, program: drawer/block_out_of_drawer.flow.yaml, scenario: drawer/out_block_moved.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "9cb68a631876", index: 109, entry: 17, program: drawer/block_out_of_drawer.flow.yaml, scenario: drawer/out_demo.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "b735e0cf5afe", index: 110, entry: 17, program: drawer/block_out_of_drawer.flow.yaml, scenario: drawer/out_marker_hidden.scenario.yaml, seed: 1, sweep: {}, expect: true}
    - {job: "318c6b48049a", index: 111, entry: 17, program: drawer/block_out_of_drawer.flow.yaml, scenario: drawer/out_no_block.scenario.yaml, seed: 1, sweep: {}, expect: true}
