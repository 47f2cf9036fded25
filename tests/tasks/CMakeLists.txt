# The paper's tabletop and drawer tasks end to end (scenarios/stack_cups,
# scenarios/adaptive_grasp): a few runs on the real simulation whose
# outcomes and reasons are checked against the goal's ground truth.
roboflow_add_test(tasks_e2e_test
  SOURCES tasks_e2e_test.cc
  DEPS roboflow::run
  TIMEOUT 600)

# The paper's Fig. 7(a) trash clean-up (scenarios/trash_cleanup): three runs,
# about a minute of simulation, checked against the goal's ground truth.
roboflow_add_test(trash_cleanup_e2e_test
  SOURCES trash_cleanup_e2e_test.cc
  DEPS roboflow::run
  TIMEOUT 600)

# The user study's search and pick (scenarios/search_and_pick): found to the
# left, at the second place, nowhere.
roboflow_add_test(search_and_pick_e2e_test
  SOURCES search_and_pick_e2e_test.cc
  DEPS roboflow::run
  TIMEOUT 600)

# The paper's Fig. 8(c) supported grasp (scenarios/supported_grasp): no push,
# one push, two pushes, out of both arms' reach.
roboflow_add_test(supported_grasp_e2e_test
  SOURCES supported_grasp_e2e_test.cc
  DEPS roboflow::run
  TIMEOUT 600)

# The paper's Fig. 6 block into a drawer (scenarios/drawer, block_in_drawer):
# as taught, no block (the drawer shut again before the failure), and the
# near miss with the drawer's marker hidden.
roboflow_add_test(block_drawer_e2e_test
  SOURCES block_drawer_e2e_test.cc
  DEPS roboflow::run
  TIMEOUT 600)

# The paper's Fig. 6 block out of a drawer (scenarios/drawer,
# block_out_of_drawer): as taught, no block (the drawer shut again before the
# failure), and the near miss with the drawer's marker hidden.
roboflow_add_test(block_out_drawer_e2e_test
  SOURCES block_out_drawer_e2e_test.cc
  DEPS roboflow::run
  TIMEOUT 600)
